# Arm "double support, 20 s under noise" (issue 36): double_support_noise's gait walks 20 s
# without noise and in 17 of 20 fresh draws of 1 % motor noise (noise.py; the bar: 18). The
# robust gait's long20 stage from it (scenarios/h1922_gait_robust.yaml ran 400 generations):
# 50 generations of 20 s walks, 2 new draws of 1 % motor noise each, the speed judged on
# the last 5 s, the final choice on 10 fresh draws. Not the protocol's budget: 50
# generations x 17 candidates x 2 draws of 20 s.
include: arm_double_support_noise.yaml
optimizer:
  init_file: ../../results/gait_region/double_support_noise/best.par   # from this file
  generations: 50
simulation: {duration: 20.0}
objective: {speed_window: 5.0}
