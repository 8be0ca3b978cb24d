# Arm "the knee gate and the study's knee limit, made robust, continued" (issue 36; not the
# protocol): gate_limit_robust's 20 s stage (17 of 20 fresh draws of 1 % motor noise walk
# 20 s; the bar is 18) continued for 100 generations, the noise from another seed, as
# double_support_knee_long20b continued the shipped gait's.
include: arm_gate_limit_robust.yaml
optimizer:
  init_file: ../../results/gait_region/gate_limit_robust/02_long20/best.par   # from this file
stages:
  - name: long20
    generations: 100
    set:
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 1, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
