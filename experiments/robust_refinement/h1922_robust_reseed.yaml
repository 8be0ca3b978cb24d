# Robust walking on the default physics, fourth attempt: new noise draws in every generation.
# The fixed-draw runs (h1922_robust_compliant.yaml; README.md) lowered
# their objective steadily while fresh draws gained little: the best candidates were partly
# selected for surviving their own noise sequences. Here every generation meets 6 new draws
# of 1 % motor noise (objective.noise.reseed: generation), so only survival under noise in
# general is rewarded. The ranking gets noisier; a larger population (34 instead of 17, the
# same 204 simulations a generation as 17 x 12) is the usual answer of CMA-ES to noise.
# Start: the 12-draw run's best after its 10 s stage (generation 400).
include: h1922_robust_compliant.yaml
objective:
  draws: 6
  noise: {motor: 0.01, seed: 0, reseed: generation}
optimizer:
  popsize: 34
  init_file: init/draws12_best.par
  sigma: 0.1
  stop_window: 1000    # the best of a reseeded run is its luckiest generation: no early stop on it
stages:
  - {name: reseed10, generations: 500}
  - {name: reseed15, generations: 300, set: {simulation.duration: 15.0}}
