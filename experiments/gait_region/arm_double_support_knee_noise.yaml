# Arm "double support and trailing knee, under noise" (issue 36): double_support_noise's
# stage from double_support_knee's optimum (its laws and Liftoff constants), which has the
# best overall r of the arms and walks 20 s in 5 of 20 noisy draws: 100 generations of 10 s
# walks, 2 new draws of 1 % motor noise each, the final choice on 10 fresh draws. Not the
# protocol's budget: 100 generations x 17 candidates x 2 draws.
include: arm_double_support_knee.yaml
optimizer:
  init_file: ../../results/gait_region/double_support_knee/best.par   # from this file
  generations: 100
  stop_window: 1000   # a reseeded best is the luckiest generation's
objective:
  draws: 2
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
