# Arm "double support, 20 s under noise, continued" (issue 36): double_support_long20's
# stage continued from its choice to the robust gait's full 400 generations of 20 s walks
# (scenarios/h1922_gait_robust.yaml's long20): 350 generations more, the noise from another
# seed so that no draw repeats the first 50 generations'. Not the protocol's budget: 350
# generations x 17 candidates x 2 draws of 20 s.
include: arm_double_support_long20.yaml
optimizer:
  init_file: ../../results/gait_region/double_support_long20/best.par   # from this file
  generations: 350
objective:
  noise: {motor: 0.01, seed: 1, reseed: generation, validate: 10}
