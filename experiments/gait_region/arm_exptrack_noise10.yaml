# Arm "exptrack, noise within the horizon" (issue 36): does a flexed-knee gait learn to walk
# its 10 s under 1 % motor noise when given longer? From exptrack_noise's gait after its
# 0.7 % stage, 100 generations of 10 s walks, 2 new draws of 1 % motor noise each, the final
# choice on 10 fresh draws (the robust gait's walk10s stage, scenarios/h1922_gait_robust.yaml,
# ran 400). Not the protocol's budget: 100 generations x 17 candidates x 2 draws.
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: ../../results/gait_region/exptrack_noise/02_noise07/best.par   # from this file
  generations: 100
  stop_window: 1000   # a reseeded best is the luckiest generation's
objective:
  draws: 2
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
