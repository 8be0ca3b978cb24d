# Arm "fine_hold011b on 30 s walks" (issue 36; not the protocol): fine_hold011b's gait meets
# both knee bars (23.3 deg at 7 %, 6.6 deg at 25-45 %) and 19 of 20 draws of 1 % motor noise
# walk 20 s, but without noise it falls at 17.3 s. From its final choice, 40 generations of
# 30 s walks under 2 new draws of 1 % motor noise per generation (a sixteenth noise seed),
# ending on 10 fresh ones; slack_speed 0.11, the gate and the 5 deg limit held; 1,360 walks.
include: arm_fine_hold011.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold011b/01_hold011b/best.par   # from this file
stages:
  - name: long30
    generations: 40
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.11}
      simulation.duration: 30.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 16, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
