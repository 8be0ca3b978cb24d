# Arm "fine_hold012 continued" (issue 36; not the protocol): fine_hold012's gait meets both
# knee bars (24.5 deg at 7 %, 6.5 deg at 25-45 %) and the hip adduction bar (r +0.29), its
# overall r 0.668, and 12 of 20 draws of 1 % motor noise walk 20 s (the bar: 18). Its recipe
# for 80 generations more, from its final choice, under a fifteenth noise seed; 4,080 walks.
include: arm_fine_hold012.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold012/01_hold012/best.par   # from this file
stages:
  - name: hold012b
    generations: 80
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 15, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
