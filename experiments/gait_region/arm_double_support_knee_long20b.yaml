# Arm "double support and trailing knee, 20 s under noise, continued" (issue 36):
# double_support_knee_long20's stage continued from its choice: 100 generations more of 20 s
# walks, the noise from another seed so that no draw repeats the first 50 generations'. Not
# the protocol's budget: 100 generations x 17 candidates x 2 draws of 20 s.
include: arm_double_support_knee_long20.yaml
optimizer:
  init_file: ../../results/gait_region/double_support_knee_long20/best.par   # from this file
  generations: 100
objective:
  noise: {motor: 0.01, seed: 1, reseed: generation, validate: 10}
