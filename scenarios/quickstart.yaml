# Quickstart (README's main command): a short optimisation of the study's best physiological
# objective, 4 seeds x 4 generations of 10 s simulations, starting from the shipped walking
# result. About 20 s on 2 cores; results in results/quickstart/<date.time>/.
include: h1922_rigid.yaml   # rigid tendons, as the shipped stage-9 gait
optimizer:
  sigma: 0.03               # small steps: the shipped optimum is sharp (at 0.1 most candidates fall)
  seeds: 4
  generations: 4
  init_file: ../results/h1922_gait/stage9_10s/best.par
  init_use_best: true
  checkpoint_every: 1
