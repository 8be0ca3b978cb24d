# The study's optimum as a predictive gait (issue 29's budget study and its shipped gait):
# CoT 1 + MusAct 1.5 + HeadStab 1.5 + FGImpact 1 (the paper's Table 1) with its penalties,
# 10 s walks on the default model, from the default model's robust walking gait
# (results/h1922_gait_robust, made by scenarios/h1922_gait_robust.yaml): the study also
# started from a gait that walks in its engine. The budget arms set seeds, generations and
# optimizer.racing on the command line (docs/budget-scaling.md).
include: h1922.yaml
optimizer:
  sigma: 0.03               # small steps: the walking optimum is sharp (at 0.1 most candidates fall)
  init_file: ../results/h1922_gait_robust/best.par
  init_use_best: true
  checkpoint_every: 5
