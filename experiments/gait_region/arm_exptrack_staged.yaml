# Arm "exptrack, the robust gait's stages in full" (issue 36): the shipping step at the budget
# that made the robust gait (scenarios/h1922_gait_robust.yaml: 400 generations a stage), from
# the flexed-knee gait that learned to walk its 10 s under 1 % motor noise in 100 generations
# (exptrack_noise10). The 40-generation tries of the next stage (exptrack_long20) and of the
# horizon (exptrack_horizon) asked whether a short stage is enough; this asks whether the
# robust gait's whole budget is, on one seed (the robust gait's had three). Each stage meets
# 2 (30 s: 3) new draws of 1 % motor noise per generation, judges the speed on the last 5 s
# (exptrack_noise10 judged the whole walk) and ends on the better of its best and its mean
# on 10 fresh draws.
#   walk10s   300 generations of 10 s walks (with exptrack_noise10's 100: the robust gait's 400)
#   long20    400 generations of 20 s walks
#   long30    400 generations of 30 s walks, 3 draws
# Not the protocol's budget: 1,100 generations x 17 candidates x 2-3 draws; hours on 2 cores,
# resumable (arms.sh continues a begun folder).
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: ../../results/gait_region/exptrack_noise10/best.par   # from this file
  stop_window: 1000   # a reseeded best is the luckiest generation's
objective:
  draws: 2
  speed_window: 5.0
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
stages:
  - {name: walk10s, generations: 300}
  - {name: long20, generations: 400, set: {simulation.duration: 20.0}}
  - {name: long30, generations: 400, set: {simulation.duration: 30.0, objective.draws: 3}}
