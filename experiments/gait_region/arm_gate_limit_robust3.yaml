# Arm "the knee gate and the study's knee limit, made robust, continued again" (issue 36; not
# the protocol): gate_limit_robust2's gait (it walks 30 s without noise; 16 of 20 fresh draws of
# 1 % motor noise walk 20 s, the bar is 18) through 100 more generations of 20 s walks, the
# noise from a third seed.
include: arm_gate_limit_robust2.yaml
optimizer:
  init_file: ../../results/gait_region/gate_limit_robust2/01_long20/best.par   # from this file
stages:
  - name: long20
    generations: 100
    set:
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 2, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
