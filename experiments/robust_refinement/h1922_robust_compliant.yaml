# Robust walking on the default physics (compliant tendons, Hunt-Crossley-fitted contact):
# the compliant curriculum's 10 s walk (init/compliant_03_wide.par)
# re-optimised under SCONE's 1 % motor noise. Each candidate runs in 12 noise draws,
# common to all candidates; the fitness is the draws' mean. With 4 draws (the earlier
# attempts in README.md) the mean rewarded surviving those 4 noise
# sequences: fresh draws fell as early as before. 12 draws make the mean a measure of
# how often and how late a gait falls under noise, at 3x the cost per candidate.
include: ../compliant_curriculum/h1922_compliant.yaml
objective:
  draws: 12
  aggregate: mean
  noise: {motor: 0.01, seed: 0}
optimizer:
  seeds: 1
  init_file: init/compliant_03_wide.par
  init_use_best: true
  sigma: 0.15
  stop_window: 150
stages:
  - {name: noise10, generations: 400}
  - {name: noise10_15s, generations: 300, set: {simulation.duration: 15.0}}
