# Arm "SCONE's start on Hyfydy's activation law" (issue 36; a physics arm at the protocol's
# budget, with scone_opensim as its control): the robust gait's recipe from SCONE's own
# parameters (scenarios/h1922_gait.yaml: init/H1922GaitRS2Hfd5.par at auto_std_factor 0.03;
# 4 s walks, then 10 s), on Hyfydy's activation dynamics, the study's, instead of OpenSim's.
# On Hyfydy's law that .par keeps its stance knee flexed over its first steps (12.6 deg in
# mid-stance against 2.7, knee_hyfydy.py). 1 seed x (30 + 70) generations: 1,700 evaluations.
include: ../../scenarios/h1922_gait.yaml
model: {name: h1922, activation: hyfydy}
optimizer: {seeds: 1}
stages:
  - {name: short4s, generations: 30, set: {simulation.duration: 4.0, optimizer.stop_window: 40}}
  - {name: walk10s, generations: 70}
