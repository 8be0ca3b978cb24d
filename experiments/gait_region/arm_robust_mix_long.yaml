# Arm "the robust knee gait on 0.16 of Hyfydy's activation law, made robust again" (issue 36;
# not the protocol): robust_mix2's 0.16 stage (overall r 0.665, a loading peak of 25.0 deg at
# 7 %, the knee 6.1 deg at 25-45 %; 10 of 20 draws of 1 % motor noise walk 20 s) through 100
# generations of 20 s walks under 2 new draws of 1 % motor noise per generation (a sixth
# noise seed), ending on 10 fresh ones; the share, the gate and the 5 deg limit held; 1,700
# evaluations.
include: arm_robust_mix2.yaml
model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.16}
optimizer:
  init_file: ../../results/gait_region/robust_mix2/03_mix016/best.par   # from this file
stages:
  - name: long20
    generations: 100
    set:
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 5, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
