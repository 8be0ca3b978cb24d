# Arm "the slack fibre's 0.12 gait, made robust where it stands" (issue 36; not the
# protocol): robust_slack_fine's 0.12 gait has an overall r of 0.683 and a hip adduction r
# of +0.35, its loading peak 25.1 deg, but only 1 of 20 draws of 1 % motor noise walks 20 s.
# fine_hold011's recipe from it: slack_speed 0.12 held, 100 generations of 20 s walks under
# 3 new draws of 1 % motor noise per generation (a twelfth noise seed), ending on 10 fresh
# ones; the gate and the 5 deg limit held; 5,100 walks.
include: arm_fine_hold011.yaml
optimizer:
  init_file: ../../results/gait_region/robust_slack_fine/05_slack012/best.par   # from this file
stages:
  - name: hold012
    generations: 100
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 12, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
