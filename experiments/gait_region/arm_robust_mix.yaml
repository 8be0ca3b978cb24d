# Arm "the robust knee gait through Hyfydy's activation law, under noise" (issue 36; not the
# protocol): gate_limit_robust3's gait (the knee 5.8 deg at 25-45 %, a loading peak of 26.8
# deg at 7 %, 1.8 deg above the bar; 19 of 20 draws of 1 % motor noise walk 20 s) with the
# share of Hyfydy's activation law raised in two 30-generation stages, 0.1 and 0.2, each of
# 20 s walks under 2 new draws of 1 % motor noise per generation (a fourth noise seed) and
# ending on 10 fresh ones; the gate and the 5 deg limit held; 1,020 evaluations. (Planned to
# 0.4: 94-100 % of each generation's walks fell at 0.2, and the stages above it were not run.)
include: arm_gate_limit_robust3.yaml
optimizer:
  init_file: ../../results/gait_region/gate_limit_robust3/01_long20/best.par   # from this file
stages:
  - name: mix010
    generations: 30
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.1}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 3, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
  - {name: mix020, generations: 30, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.2}}}
