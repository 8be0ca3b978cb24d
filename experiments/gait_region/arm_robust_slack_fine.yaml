# Arm "the slack fibre under noise, in finer steps" (issue 36; not the protocol):
# robust_slack kept 17 of 20 draws of 1 % motor noise at slack_speed 0.07 and lost every
# draw in its next step, 0.1. From its 0.07 gait, slack_speed raised from 0.08 to 0.13 in
# steps of 0.01, six 40-generation stages of 20 s walks, each under 2 new draws of 1 %
# motor noise per generation (a ninth noise seed) and ending on 10 fresh ones; the gate and
# the 5 deg limit held; 4,080 evaluations.
include: arm_robust_slack.yaml
optimizer:
  init_file: ../../results/gait_region/robust_slack/01_slack007/best.par   # from this file
stages:
  - name: slack008
    generations: 40
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.08}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 9, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
  - {name: slack009, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.09}}}
  - {name: slack010, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.1}}}
  - {name: slack011, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.11}}}
  - {name: slack012, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}}}
  - {name: slack013, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.13}}}
