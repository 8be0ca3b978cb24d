# Arm "exptrack, robust" (issue 36): can a flexed-knee gait pass the noise bar? From
# exptrack_balance's gait (both knee bars met: 5.4 deg at 25-45 %, a loading peak of
# 21.6 deg at 10 %; 0 of 20 draws of 1 % motor noise walk 20 s), the robust stage of
# results/h1922_predictive (01_robust30) shortened to the bar's 20 s: 2 new draws of 1 %
# motor noise per generation, the speed judged on the last 5 s, the final choice on 10
# fresh draws. 30 generations x 17 candidates x 2 draws of 20 s: not the protocol's budget
# (it is the shipping step, which the stiff-knee gait passed: 20 of 20).
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: ../../results/gait_region/exptrack_balance/02_wide/best.par   # from this file
  generations: 30
  stop_window: 1000   # a reseeded best is the luckiest generation's
simulation: {duration: 20.0}
objective:
  draws: 2
  speed_window: 5.0
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
