# Arm "the robust 0.12 gait one step on" (issue 36; not the protocol): fine_hold012c's gait
# walks 30 s without noise, 19 of 20 draws of 1 % motor noise walk 20 s, and it meets both
# knee bars (24.5 deg at 7 %, 6.3 deg at 25-45 %) and the hip adduction bar (r +0.31), at an
# overall r of 0.658 (robust_slack_fine's 0.12 gait, before it was held: 0.683 with 1 of 20
# draws). From its final choice, slack_speed 0.13 (robust_slack_fine's last step), 80
# generations of 20 s walks under 3 draws per generation, draw 0 without noise (`quiet`), a
# nineteenth noise seed, ending on 10 fresh ones (draw 0 quiet too); 4,080 walks.
include: arm_fine_hold012.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold012c/01_hold012c/best.par   # from this file
stages:
  - name: step013
    generations: 80
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.13}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 19, reseed: generation, validate: 10, quiet: true}
      optimizer.stop_window: 1000
