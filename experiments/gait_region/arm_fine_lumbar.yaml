# Arm "the robust 0.12 gait, the pelvis lifted" (issue 36; not the protocol): fine_hold012c's
# gait (walks 30 s without noise, 19 of 20 noise draws, both knee bars, hip adduction r +0.31)
# keeps the old obliquity (r -0.37). Its lumbar term on the pelvis's list (trunk[3], from
# lumbar_list: + turns the stance side up) is at 70 Nm/rad, where lumbar_list lifted the
# pelvis to -1.5 deg and above 80 every gait of that line fell without noise. From its final
# choice, KP 80, then 90, 40 generations each of 20 s walks under 3 draws per generation,
# draw 0 without noise (`quiet`), a twentieth noise seed, each ending on 10 fresh ones (draw
# 0 quiet too); slack_speed 0.12, the gate and the 5 deg limit held; 4,080 walks.
include: arm_fine_hold012.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold012c/01_hold012c/best.par   # from this file
stages:
  - name: lumbar080
    generations: 40
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 20, reseed: generation, validate: 10, quiet: true}
      optimizer.stop_window: 1000
      "controller.trunk[3].KP": 80
  - {name: lumbar090, generations: 40, set: {<<: *noisy20, "controller.trunk[3].KP": 90}}
