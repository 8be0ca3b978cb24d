# Arm "exptrack, noise curriculum" (issue 36): exptrack_robust's robust stage at 1 % motor
# noise found no flexed-knee gait that walks a draw. exptrack_balance's gait walks 13 of 20
# draws of 0.2 % noise for 10 s, 8 of 0.4 % and 9 of 0.6 % (noise.py), so here the noise
# grows in stages, each with 2 new draws per generation: 0.4 % and 0.7 % over 10 s walks
# (25 generations each), then the robust stage itself: 1 %, 20 s, the speed judged on the
# last 5 s, the final choice on 10 fresh draws (30 generations). Not the protocol's budget:
# 80 generations x 17 candidates x 2 draws.
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: ../../results/gait_region/exptrack_balance/02_wide/best.par   # from this file
  stop_window: 1000   # a reseeded best is the luckiest generation's
objective:
  draws: 2
stages:
  - name: noise04
    generations: 25
    set: {objective.noise: {motor: 0.004, seed: 0, reseed: generation}}
  - name: noise07
    generations: 25
    set: {objective.noise: {motor: 0.007, seed: 0, reseed: generation}}
  - name: robust20
    generations: 30
    set: {simulation.duration: 20.0, objective.speed_window: 5.0,
          objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}}
