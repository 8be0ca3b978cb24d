# Robust walking: the shipped stage-9 gait (rigid tendons) re-optimised under 1 % motor noise.
# Each candidate is simulated in 3 noise draws (common to all candidates); the fitness is the
# draws' mean. Stages lengthen the horizon once the gait survives the noise.
include: ../../scenarios/h1922_rigid.yaml   # rigid tendons, as the shipped stage-9 gait
controller: {auto_std_factor: 0.03}
objective:
  draws: 3
  aggregate: mean
  noise: {motor: 0.01, seed: 0}
optimizer:
  seeds: 1
  init_file: ../../results/h1922_gait/stage9_10s/best.par
  init_use_best: true
  sigma: 0.1
  stop_window: 150
stages:
  - {name: noisy12, generations: 400, set: {simulation.duration: 12.0}}
  - {name: noisy20, generations: 400, set: {simulation.duration: 20.0}}
