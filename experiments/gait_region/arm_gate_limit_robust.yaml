# Arm "the knee gate and the study's knee limit, made robust" (issue 36; not the protocol):
# gate_limit_track's gait (knee 6.1 deg at 25-45 %) through the noisy stages that made the
# shipped gait pass the noise bar (sweep_study/robust_best.yaml's): 100 generations of 10 s
# walks and 150 of 20 s walks, each under 2 new draws of 1 % motor noise per generation and
# ending on 10 fresh ones; the gate and the 5 deg limit held; 4,250 evaluations.
include: arm_gate_limit.yaml
model: {name: h1922, knee_limit_deg: 5.0}
optimizer:
  init_file: ../../results/gait_region/gate_limit_track/02_optimum/best.par   # from this file
  init_use_best: true
stages:
  - name: noise10
    generations: 100
    set:
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
      optimizer.stop_window: 1000   # a reseeded best is the luckiest generation's
  - name: long20
    generations: 150
    set:
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
