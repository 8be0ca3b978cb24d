# Arm "fine_hold011c on 3 draws" (issue 36; not the protocol): fine_hold011c's gait meets both
# knee bars (23.5 deg at 8 %, 6.7 deg at 25-45 %) and walks 30 s without noise, but 17 of 20
# draws of 1 % motor noise walk 20 s (the bar: 18). From its final choice, 40 generations of
# 30 s walks under 3 new draws per generation (a seventeenth noise seed), ending on 10 fresh
# ones; slack_speed 0.11, the gate and the 5 deg limit held; 2,040 walks.
include: arm_fine_hold011.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold011c/01_long30/best.par   # from this file
stages:
  - name: long30b
    generations: 40
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.11}
      simulation.duration: 30.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 17, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
