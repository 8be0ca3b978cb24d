# Arm "Hyfydy's activation law" (issue 36; a physics arm, not the protocol: from the shipped
# gait). The study's Gait3D scenario runs on Hyfydy's activation dynamics, da/dt = (u - a)
# (75 u + 25) (facts section 3: SCONE sets use_opensim_activation_dynamics only in its 2D
# GH2010 scenario), and gaitopt's default is OpenSim's first-order law, chosen because
# SCONE's .par walked longer with it (docs/physics.md). On Hyfydy's law SCONE's .par keeps
# its stance knee flexed over its first steps (knee_hyfydy.py). The shipped gait falls at
# 2.8 s on it, so the robust gait's first stage comes first: 4 s walks (30 generations),
# then 10 s (70), the study's optimum; 1,700 evaluations.
include: ../../scenarios/h1922_predictive_ds.yaml
model: {name: h1922, activation: hyfydy}
optimizer:
  init_file: ../../results/h1922_predictive_ds/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: short4s, generations: 30, set: {simulation.duration: 4.0, optimizer.stop_window: 40}}
  - {name: walk10s, generations: 70}
