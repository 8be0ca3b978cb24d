# The study's sweep (scone-h1922-3d-verification, sections 2.4 and 3), reduced to what two
# cores do in about two hours (docs/study.md): the four single criteria, CoT + each added
# criterion at all five weights, the two- and three-criterion forms at the study's optimal
# weights (Table 1) and at weight 1, and ExpTrack: 28 runs of 10 s walks on the default model.
# This rerun (issue 36) starts every run from the shipped knee gait
# (results/h1922_predictive_knee: the double-support controller with the knee gate, the 5 deg
# knee limit and the vasti's slack fibre), as h1922_predictive_knee.yaml does, with 1 seed x
# 100 generations (lambda 17: 1,700 evaluations; the study: 30 seeds x up to 2,000 generations).
#   gaitopt sweep weights --config scenarios/sweep_study_knee.yaml --out results/sweep_study_knee
scenario: h1922_predictive_knee.yaml   # the shipped knee gait (results/h1922_predictive_knee), sigma 0.03
criteria: [MusAct, HeadStab, FGImpact]
weights: [0.1, 0.25, 1, 1.5, 5]
grid_up_to: 1                     # the whole grid for CoT + one criterion
weightings:                       # the larger forms: the study's optimum (Table 1) and weight 1
  - {MusAct: 1.5, HeadStab: 1.5}
  - {MusAct: 1.5, FGImpact: 1}
  - {HeadStab: 1.5, FGImpact: 1}
  - {MusAct: 1.5, HeadStab: 1.5, FGImpact: 1}
  - {MusAct: 1, HeadStab: 1}
  - {MusAct: 1, FGImpact: 1}
  - {HeadStab: 1, FGImpact: 1}
  - {MusAct: 1, HeadStab: 1, FGImpact: 1}
single_criteria: true
exptrack: true
max_parallel_runs: 4
set:
  optimizer.seeds: 1
  optimizer.generations: 100
  optimizer.checkpoint_every: 5
