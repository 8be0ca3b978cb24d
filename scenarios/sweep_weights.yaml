# The study's objective-function search (scone-h1922-3d-verification, sections 2.4, 3.1-3.2):
# the four single criteria, every "CoT + additional criteria" form with each added weight
# from the set below (3 x 5 + 3 x 25 + 125 = 215 CoT-based runs), and ExpTrack: 220 runs,
# 30 seeds x up to 2,000 generations each, from the default model's robust walking gait (as
# h1922_predictive.yaml; the study started from a gait that walks in its engine), with the
# seeds raced 30 -> 15 -> 8 -> 4 over the first 30 generations (docs/budget-scaling.md).
# About 2,200 CPU-hours raced, 15,600 unraced (docs/study.md, "The full protocol"):
#   gaitopt sweep weights --config scenarios/sweep_weights.yaml --out runs/sweep_weights \
#       --executor dask --scheduler tcp://HOST:8786 --security tls.yaml
scenario: h1922_predictive.yaml   # relative to this file; a SCENARIO argument replaces it
base: CoT                         # in every combination, at base_weight
base_weight: 1.0
criteria: [MusAct, HeadStab, FGImpact]   # added to the base
weights: [0.1, 0.25, 1, 1.5, 5]   # the weight set of each added criterion
single_criteria: true             # CoT, MusAct, HeadStab, FGImpact alone (weight 1)
exptrack: true                    # ExpTrack alone: the tracking upper bound
max_parallel_runs: 1              # one run (30 x 17 = 510 worlds) per Dask task
set:                              # dotted scenario overrides for every run (paths: this file)
  optimizer.seeds: 30
  optimizer.generations: 2000
  optimizer.racing: {at: [10, 20, 30], keep: 0.5}
