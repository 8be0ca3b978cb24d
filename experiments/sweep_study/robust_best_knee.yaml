# The sweep's best predictive run from the knee gait (results/sweep_study_knee:
# CoT1+HeadStab1.5+FGImpact1, overall r 0.667) through the same noisy stages as
# robust_best.yaml gave the double-support sweep's best: its 10 s gait walks 20 s in 2 of 20
# draws of 1 % motor noise and falls at 18.6 s without noise (results/sweep_study_knee/check).
# Does its r survive robustness?
#   gaitopt run experiments/sweep_study/robust_best_knee.yaml --out results/sweep_study_knee/robust_best
#   noise10   100 generations of 10 s walks, 2 new draws of 1 % motor noise each
#   long20    150 generations of 20 s walks, the same noise, the speed judged on the last 5 s,
#             the final choice on 10 fresh draws
include: ../../scenarios/h1922_predictive_knee.yaml
objective:
  weights: {CoT: 1.0, MusAct: 0.0, HeadStab: 1.5, FGImpact: 1.0}   # the run's weighting
optimizer:
  seeds: 1                   # the sweep's one seed
  init_file: ../../results/sweep_study_knee/runs/CoT1+HeadStab1.5+FGImpact1/best.par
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
