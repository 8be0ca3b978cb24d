# Quickstart (README's main command): a short optimisation of the study's best physiological
# objective on the default model (compliant tendons, Hunt-Crossley-fitted contact), 4 seeds x
# 4 generations of 10 s simulations, starting from the shipped robust gait
# (results/h1922_gait_robust, the result of scenarios/h1922_gait_robust.yaml).
# About 1 minute on 2 cores; results in runs/quickstart/<date.time>/ (git-ignored).
include: h1922.yaml
optimizer:
  sigma: 0.03               # small steps: the walking optimum is sharp (at 0.1 most candidates fall)
  seeds: 4
  generations: 4
  init_file: ../results/h1922_gait_robust/best.par
  init_use_best: true
  checkpoint_every: 1
