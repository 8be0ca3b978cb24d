# Arm "exptrack, 20 s under noise" (issue 36): the next stage of the robust gait's
# (scenarios/h1922_gait_robust.yaml, long20) from the flexed-knee gait that learned to walk its
# 10 s under 1 % motor noise (exptrack_noise10: the chosen mean walks 7 of 10 fresh draws):
# 40 generations of 20 s walks, 2 new draws of 1 % motor noise each, the speed judged on the
# last 5 s, the final choice on 10 fresh draws. Not the protocol's budget.
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: ../../results/gait_region/exptrack_noise10/best.par   # from this file
  generations: 40
  stop_window: 1000   # a reseeded best is the luckiest generation's
simulation: {duration: 20.0}
objective:
  draws: 2
  speed_window: 5.0
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
