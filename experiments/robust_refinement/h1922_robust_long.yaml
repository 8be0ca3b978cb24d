# Robust walking on the default physics, fifth attempt: a 30 s horizon. Every noise-trained
# gait so far falls near the end of its 10 s horizon even without noise (the fourth
# attempt's generation-305 CMA-ES mean: 9.43 s without noise, a median 9.21 s under 1 %
# motor noise, all 20 fresh draws falling between 7.0 and 11.8 s; README.md,
# session 6): the walk is an unstable orbit whose fall time is set by
# the horizon it was trained on, and the noise only spreads it. A 30 s horizon rewards a
# walk that stays on its orbit; 3 new noise draws per generation (instead of 6) keep the
# cost per generation near the 10 s runs' while most candidates still fall (a fallen world
# stops). The start is the fourth attempt's CMA-ES mean at generation 305. The run ends by
# re-scoring its best candidate and its CMA-ES mean on 10 fresh draws and keeping the
# better (objective.noise.validate; gaitopt/optimiser/validation.py).
include: h1922_robust_reseed.yaml
simulation: {duration: 30.0}
objective:
  draws: 3
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
optimizer:
  init_file: init/reseed_mean305.par
  sigma: 0.07
stages:
  - {name: long30, generations: 500}
