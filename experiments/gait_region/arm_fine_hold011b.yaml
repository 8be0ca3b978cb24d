# Arm "fine_hold011 continued" (issue 36; not the protocol): fine_hold011's gait meets both
# knee bars (23.9 deg at 7 %, 6.8 deg at 25-45 %) and walks 30 s without noise, and 15 of 20
# draws of 1 % motor noise walk 20 s (the bar: 18). Its recipe for 80 generations more, from
# its final choice, under a fourteenth noise seed; 4,080 walks.
include: arm_fine_hold011.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold011/01_hold011/best.par   # from this file
stages:
  - name: hold011b
    generations: 80
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.11}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 14, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
