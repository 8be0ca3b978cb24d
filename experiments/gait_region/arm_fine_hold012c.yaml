# Arm "fine_hold012b continued" (issue 36; not the protocol): fine_hold012b's gait meets both
# knee bars (23.9 deg at 7 %, 6.7 deg at 25-45 %) and the hip adduction bar (r +0.10), and
# 13 of 20 draws of 1 % motor noise walk 20 s (the bar: 18). Its recipe for 80 generations
# more, from its final choice, under an eighteenth noise seed; 4,080 walks.
include: arm_fine_hold012.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold012b/01_hold012b/best.par   # from this file
stages:
  - name: hold012c
    generations: 80
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 18, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
