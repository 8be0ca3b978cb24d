# Arm "slant, then lumbar, under noise" (issue 36): slant_lumbar_pelvis's optimum walks 1 of
# 20 draws of 1 % motor noise for 20 s, where its start's start, hip_slant_forced, walked
# all 20. exptrack_noise10's stage from it: 100 generations of 10 s walks, 2 new draws of
# 1 % motor noise each, the final choice on 10 fresh draws, both laws held (the included
# arm's controller; its curriculum dropped: the objective is the study's optimum). Not the
# protocol's budget: 100 generations x 17 candidates x 2 draws.
include: arm_slant_lumbar_pelvis.yaml
optimizer:
  init_file: ../../results/gait_region/slant_lumbar_pelvis/02_optimum/best.par   # from this file
  generations: 100
  stop_window: 1000   # a reseeded best is the luckiest generation's
objective:
  draws: 2
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
stages: ~
