# Robust walking on the default physics (compliant tendons, Hunt-Crossley-fitted contact).
# Starts from the best of a first noisy stage (results/h1922_robust/compliant/01_noise05:
# the compliant curriculum's 10 s walk, 150 generations under 0.5 % motor noise) and
# optimises under SCONE's 1 % motor noise. Each candidate runs in 4 noise draws, common to
# all candidates; the fitness is the draws' mean. One seed with a doubled population (34):
# a larger population is CMA-ES's remedy for a rugged objective (pycma's IPOP restarts grow
# it the same way), and fall times under noise make this one rugged.
include: h1922_compliant.yaml
objective:
  draws: 4
  aggregate: mean
  noise: {motor: 0.01, seed: 0}
optimizer:
  seeds: 1
  popsize: 34
  init_file: ../results/h1922_robust/compliant/01_noise05/best.par
  init_use_best: true
  sigma: 0.15
  stop_window: 150
stages:
  - {name: noise10, generations: 400}
  - {name: noise10_15s, generations: 300, set: {simulation.duration: 15.0}}
