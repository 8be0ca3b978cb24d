# The shape-tracking gait (results/h1922_gait_track_r) with a knee-extension-limit cost:
# objective.knee_penalty adds 3 x the time-mean of the knee limit moment [Nm] (SCONE's
# DofKnee1 knee term, Veerkamp 2021's KneeExt; docs/robustness.md). That gait's stance knee
# rests on its limit spring from 20 % to 55 % of the cycle (about 1.8 Nm on average), which
# costs the knee's and the hip's r; the cost asks for a flexed stance knee.
#   knee10   10 s, 2 new draws of 1 % motor noise per generation: quick generations
#   knee30   30 s, the same noise, the final choice on 10 fresh draws
#   gaitopt run experiments/track_r_branches/h1922_gait_knee.yaml
# Tried in session 11 and stopped at generation 122 of knee10: the cost halved the limit
# moment (1.8 -> 0.9 Nm) by holding the knee at the spring's edge (about 3 deg), not by flexing
# it; r fell from 0.61 to 0.59 (docs/robustness.md, "A knee cost and the study's ExpTrack").
include: ../../scenarios/h1922_gait_track_r.yaml
objective: {knee_penalty: 3.0}
optimizer:
  init_file: ../../results/h1922_gait_track_r/best.par
  init_use_best: true
stages:
  - name: knee10
    generations: 240
    set:
      simulation.duration: 10.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation}
      optimizer.stop_window: 1000   # a reseeded best is the luckiest generation's
      optimizer.sigma: 0.2
  - name: knee30
    generations: 100
    set:
      simulation.duration: 30.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
      optimizer.sigma: 0.2
