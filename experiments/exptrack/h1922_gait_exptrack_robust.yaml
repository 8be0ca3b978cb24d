# h1922_gait_exptrack.yaml's tracking gait made robust, in four stages more (the first three
# are that scenario's, unchanged, so that this list can extend its run with --stages-from):
#   track10    10 s, no noise, the speed floor raised to 1.02 m/s over the last 5 s
#              (the tracking gait walks at the study's floor, 0.75 m/s)
#   noise10    10 s, 2 new draws of 1 % motor noise per generation, and the objective of
#              h1922_gait_track_r.yaml: the study's physiological criteria plus ExpTrack at
#              weight 8 (so a tracking-assisted gait, not a predictive one)
#   long20     the same over 20 s
#   long30     the same over 30 s with 3 draws; the final choice on 10 fresh draws
# The noise stages are h1922_gait_robust.yaml's, which took that gait from a 10 s walk to
# a 30 s one under noise.
#   gaitopt run experiments/exptrack/h1922_gait_exptrack_robust.yaml
# or, from a finished h1922_gait_exptrack run:
#   gaitopt run --resume runs/h1922_gait_exptrack --stages-from experiments/exptrack/h1922_gait_exptrack_robust.yaml --out runs/h1922_gait_exptrack_robust
include: h1922_gait_exptrack.yaml
stages:
  - {name: short4s, generations: 60, set: {simulation.duration: 4.0, optimizer.stop_window: 40}}
  - {name: walk10s, generations: 600}
  - {name: wide, generations: 271, set: {optimizer.sigma: 0.33}}
  - name: track10
    generations: 300
    set: {optimizer.sigma: 0.2, objective.min_speed: 1.02, objective.speed_window: 5.0}
  - name: noise10
    generations: 300
    set: &noisy
      objective.min_speed: 1.02
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation}
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 8.0}
      optimizer.stop_window: 1000   # a reseeded best is the luckiest generation's
      optimizer.sigma: 0.2
  - name: long20
    generations: 300
    set: {<<: *noisy, simulation.duration: 20.0}
  - name: long30
    generations: 300
    set:
      <<: *noisy
      simulation.duration: 30.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
