# Arm "the slack fibre's gait, its horizon grown before the noise" (issue 36; not the
# protocol): slack_speed's gaits meet both knee bars but end near 10 s even without noise,
# since they were grown on 10 s walks, and every noisy stage from there fell. From its 0.13
# gait (a loading peak of 23.1 deg, the knee 7.2 deg at 25-45 %), 50 generations of 20 s and
# 50 of 30 s walks without noise, as the robust gait was grown, then 60 of 10 s and 60 of
# 20 s walks under 2 new draws of 1 % motor noise per generation (a tenth noise seed), each
# ending on 10 fresh ones; slack_speed 0.13, the gate and the 5 deg limit held; 3,740
# evaluations.
include: arm_gate_limit_robust3.yaml
model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.13}
optimizer:
  init_file: ../../results/gait_region/slack_speed/03_slack013/best.par   # from this file
stages:
  - name: quiet20
    generations: 50
    set: {simulation.duration: 20.0, objective.speed_window: 5.0}
  - name: quiet30
    generations: 50
    set: {simulation.duration: 30.0, objective.speed_window: 5.0}
  - name: noise10
    generations: 60
    set: &noisy
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 10, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
  - name: long20
    generations: 60
    set:
      <<: *noisy
      simulation.duration: 20.0
      objective.speed_window: 5.0
