# Arm "a slack fibre that keeps up, under noise" (issue 36; not the protocol): slack_speed
# raised without noise met both knee bars from 0.13 on, in 10 s gaits that noise fells.
# Here gate_limit_robust3's gait (19 of 20 draws of 1 % motor noise walk 20 s) goes through
# slack_speed 0.07 to 0.2 in five 40-generation stages of 20 s walks, each under 2 new draws
# of 1 % motor noise per generation (an eighth noise seed) and ending on 10 fresh ones, as
# robust_mix2 took Hyfydy's activation law; the gate and the 5 deg limit held; 3,400
# evaluations.
include: arm_gate_limit_robust3.yaml
optimizer:
  init_file: ../../results/gait_region/gate_limit_robust3/01_long20/best.par   # from this file
stages:
  - name: slack007
    generations: 40
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.07}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 7, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
  - {name: slack010, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.1}}}
  - {name: slack013, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.13}}}
  - {name: slack016, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.16}}}
  - {name: slack020, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.2}}}
