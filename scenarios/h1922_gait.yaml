# H1922 3D gait from SCONE's published parameters to a walking gait, in one command:
#   gaitopt run scenarios/h1922_gait.yaml
# The scenario of h1922.yaml (the study's best physiological objective) on the default model
# (compliant tendons, Hunt-Crossley-fitted contact: docs/physics.md), as three CMA-ES stages,
# each restarted from the previous stage's best (docs/robustness.md, "Stages"): 4 s
# simulations first, then 10 s, then a wider search. 3 seeds x 17 candidates per generation.
# On this 2-core machine the three stages took about 50 minutes (2 + 33 + 15, beside other
# jobs) and end in a gait that walks the full 10 s: results/h1922_compliant/curriculum/03_wide,
# which is this command's result (the same stages and seeds; h1922_compliant.yaml).
include: h1922.yaml
controller: {auto_std_factor: 0.03}
optimizer:
  seeds: 3
  init_file: init/H1922GaitRS2Hfd5.par
  stop_window: 150
stages:
  - {name: short4s, generations: 60, set: {simulation.duration: 4.0, optimizer.stop_window: 40}}
  - {name: walk10s, generations: 600}
  - {name: wide, generations: 271, set: {optimizer.sigma: 0.33}}
