# Arm "the slack fibre's gait, the noise raised in steps" (issue 36; not the protocol):
# slack_speed's 0.3 gait (a loading peak of 21.0 deg, the knee 7.0 deg at 25-45 %; it walks
# 10 s without noise and no draw of 1 % motor noise walks 20 s) through 10 s walks under 2
# new draws per generation of 0.25, 0.5, 0.75 and 1 % motor noise (40 generations each), then
# 60 generations of 20 s walks at 1 %, each stage ending on 10 fresh draws; slack_speed 0.3,
# the gate and the 5 deg limit held; 3,740 evaluations. gate_limit_robust and slack_robust050
# went to 1 % at once.
include: arm_gate_limit_robust3.yaml
model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.3}
optimizer:
  init_file: ../../results/gait_region/slack_speed/07_slack030/best.par   # from this file
stages:
  - name: noise025
    generations: 40
    set: &noisy
      objective.draws: 2
      objective.noise: {motor: 0.0025, seed: 8, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
  - {name: noise050, generations: 40, set: {<<: *noisy, objective.noise: {motor: 0.005, seed: 8, reseed: generation, validate: 10}}}
  - {name: noise075, generations: 40, set: {<<: *noisy, objective.noise: {motor: 0.0075, seed: 8, reseed: generation, validate: 10}}}
  - {name: noise100, generations: 40, set: {<<: *noisy, objective.noise: {motor: 0.01, seed: 8, reseed: generation, validate: 10}}}
  - name: long20
    generations: 60
    set:
      <<: *noisy
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.noise: {motor: 0.01, seed: 8, reseed: generation, validate: 10}
