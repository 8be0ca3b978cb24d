# Arm "the slack fibre's 0.11 gait, made robust where it stands" (issue 36; not the
# protocol): robust_slack_fine's 0.11 gait meets both knee bars (24.6 deg at 7 %, 6.5 deg at
# 25-45 %) and its hip adduction r is above 0, but only 8 of 20 draws of 1 % motor noise
# walk 20 s (its 0.10 gait: 17). From it, slack_speed 0.11 held, 100 generations of 20 s
# walks under 3 new draws of 1 % motor noise per generation (an eleventh noise seed), ending
# on 10 fresh ones; the gate and the 5 deg limit held; 5,100 walks.
include: arm_robust_slack.yaml
optimizer:
  init_file: ../../results/gait_region/robust_slack_fine/04_slack011/best.par   # from this file
stages:
  - name: hold011
    generations: 100
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.11}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 11, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
