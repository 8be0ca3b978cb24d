# Arm "exptrack, horizon" (issue 36): the protocol optimises 10 s walks, and its flexed-knee
# gaits end soon after 10 s even without noise (exptrack_balance's at 12.6 s; noise.py). So
# the robust stage that failed from exptrack_balance's gait (exptrack_robust) is preceded here
# by the horizon the robust gait was grown through (scenarios/h1922_gait_robust.yaml): 20 s
# walks without noise (30 generations), 30 s (30), then exptrack_robust's 1 % stage over 20 s
# (30). Not the protocol's budget: the shipping step, grown as the robust gait was.
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: ../../results/gait_region/exptrack_balance/02_wide/best.par   # from this file
  stop_window: 1000
objective: {speed_window: 5.0}
stages:
  - name: long20
    generations: 30
    set: {simulation.duration: 20.0}
  - name: long30
    generations: 30
    set: {simulation.duration: 30.0}
  - name: robust20
    generations: 30
    set: {simulation.duration: 20.0, objective.draws: 2,
          objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}}
