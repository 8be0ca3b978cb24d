# Arm "baseline" (issue 36): the common protocol with no change, so that every other arm
# is compared with a gait re-optimised at the same budget from the same start
# (experiments/gait_region/README.md).
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1                # the protocol's budget: 1 x 100 generations x lambda 17
  generations: 100
