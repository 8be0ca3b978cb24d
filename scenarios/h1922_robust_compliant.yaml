# Robust walking on the default physics (compliant tendons, Hunt-Crossley-fitted contact):
# the compliant curriculum's first 10 s walk (results/h1922_compliant/curriculum/03_wide)
# re-optimised under motor noise. Each candidate runs in 4 noise draws, common to all
# candidates; the fitness is the draws' mean. The noise grows from 0.5 % to SCONE's 1 %,
# the speed floor from 0.9 to 1.0 m/s, then the horizon from 10 to 15 s.
include: h1922_compliant.yaml
objective:
  draws: 4
  aggregate: mean
  noise: {motor: 0.01, seed: 0}
optimizer:
  seeds: 2
  init_file: ../results/h1922_compliant/curriculum/03_wide/best.par
  init_use_best: true
  sigma: 0.1
  stop_window: 150
stages:
  - {name: noise05, generations: 150, set: {objective.noise.motor: 0.005, objective.min_speed: 0.9}}
  - {name: noise10, generations: 400, set: {objective.min_speed: 1.0}}
  - {name: noise10_15s, generations: 400, set: {objective.min_speed: 1.0, simulation.duration: 15.0}}
