# Arm "double support and trailing knee, 20 s under noise" (issue 36): double_support_long20's
# stage from double_support_knee_noise's gait: 50 generations of 20 s walks, 2 new draws of
# 1 % motor noise each, the speed judged on the last 5 s, the final choice on 10 fresh
# draws. Not the protocol's budget: 50 generations x 17 candidates x 2 draws of 20 s.
include: arm_double_support_knee_noise.yaml
optimizer:
  init_file: ../../results/gait_region/double_support_knee_noise/best.par   # from this file
  generations: 50
simulation: {duration: 20.0}
objective: {speed_window: 5.0}
