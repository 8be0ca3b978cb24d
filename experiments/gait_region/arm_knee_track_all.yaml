# Arm "the knee gait, every variable tracked under noise" (issue 36; not the protocol): the
# shipped knee gait (fine_hold012c) scores overall r 0.658; its 0.12 start had 0.683 with 1
# of 20 noise draws, and the noisy stages gave r back as they won the draws. exptrack_anneal's
# curriculum from it under fine_hold012c's noisy 20 s walks (3 draws per generation, draw 0
# without noise, a twenty-second noise seed, each stage ending on 10 fresh draws): ExpTrack 4
# with its shape term 2 on every variable on top of the study's optimum for 50 generations,
# then the optimum alone for 30, both at sigma 0.03; slack_speed 0.12, the gate and the 5 deg
# limit held; 4,080 walks.
include: arm_fine_hold012.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold012c/01_hold012c/best.par   # from this file
stages:
  - name: track
    generations: 50
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 22, reseed: generation, validate: 10, quiet: true}
      optimizer.stop_window: 1000
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 4.0}
      evaluation.exptrack_r_weight: 2.0
  - name: optimum
    generations: 30
    set:
      <<: *noisy20
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0}
      evaluation.exptrack_r_weight: 0.0
