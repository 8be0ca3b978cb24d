# Robust walking on the default physics, fifth attempt: the fourth (h1922_robust_reseed.yaml)
# continued at a 15 s horizon. Its 10 s stage stalled after generation 270 (population
# median 20-22) while its gaits fell at a median 9.2 s on fresh draws: a 10 s horizon gives
# no credit for walking on, so this one scores 15 s. It starts from the fourth's CMA-ES mean
# at generation 305 (the distribution's centre, not its luckiest candidate) with new draws
# of 1 % motor noise in every generation. The second stage asks for the study's speed
# (min_speed 1.0 m/s; the walks so far hold the 0.75 m/s floor). Each stage ends by
# re-scoring its best candidate and its CMA-ES mean on 20 fresh draws and keeping the
# better (objective.noise.validate; gaitopt/selection.py): the next stage starts from it.
include: h1922_robust_reseed.yaml
simulation: {duration: 15.0}
objective:
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 20}
optimizer:
  init_file: ../results/h1922_robust/compliant_reseed/mean305.par
  sigma: 0.07
stages:
  - {name: reseed15, generations: 300}
  - {name: fast15, generations: 300, set: {objective.min_speed: 1.0}}
