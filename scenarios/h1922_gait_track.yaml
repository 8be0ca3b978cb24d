# A tracking-assisted refinement of the shipped robust gait (results/h1922_gait_robust):
#   gaitopt run scenarios/h1922_gait_track.yaml
# Two stages from results/h1922_gait_robust/best.par with the study's physiological objective
# plus ExpTrack (the mean RMSE/SD against the reference curves, docs/evaluation.md), keeping
# the robust stage's horizon and noise so the walk stays robust: 30 s, 2 new draws of 1 %
# motor noise per generation, each stage's final choice on 10 fresh draws, and the speed
# floor raised to 1.0 m/s over the last 5 s.
#   track30     ExpTrack at weight 3 (about 40 % of the objective)
#   track30_w8  ExpTrack at weight 8 (about two thirds), added when the first stage,
#               planned for 200 generations, progressed slowly; stopped at 56
# The study reports ExpTrack alone as the upper bound of its framework (r 0.77, RMSE/SD
# 1.36). This gait is a blend, so it is not a purely predictive result:
# results/h1922_gait_track/README.md compares it with the predictive one.
include: h1922_gait_robust.yaml
objective:
  weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 3.0}
  min_speed: 1.0
optimizer:
  init_file: ../results/h1922_gait_robust/best.par
  init_use_best: true
stages:
  - name: track30
    generations: 56
    set:
      simulation.duration: 30.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
      optimizer.stop_window: 1000   # a reseeded best is the luckiest generation's
      optimizer.sigma: 0.2
  - name: track30_w8
    generations: 90
    set:
      simulation.duration: 30.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
      optimizer.sigma: 0.2
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 8.0}
