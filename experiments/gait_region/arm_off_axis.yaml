# Arm "off-axis springs" (issue 36's physics change): Hyfydy's knee and ankle turn about
# their off axes (varus/valgus and rotation at the knee, inversion and rotation at the
# ankle) against 500 Nm/rad springs, where gaitopt's are hinges (model option
# `off_axis: springs`, docs/physics.md). The robust gait falls at 1.7 s at 500 Nm/rad
# and at 3.5 s at 2000, the stiffest that is stable at 2.5 ms, so the arm is a continuation
# in five stages of 20 generations (the protocol's 100), 2000 down to H1922's 500 Nm/rad.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: k2000, generations: 20, set: {model: {name: h1922, off_axis: springs, off_axis_stiffness: 2000}}}
  - {name: k1400, generations: 20, set: {model: {name: h1922, off_axis: springs, off_axis_stiffness: 1400}}}
  - {name: k1000, generations: 20, set: {model: {name: h1922, off_axis: springs, off_axis_stiffness: 1000}}}
  - {name: k700, generations: 20, set: {model: {name: h1922, off_axis: springs, off_axis_stiffness: 700}}}
  - {name: k500, generations: 20, set: {model: {name: h1922, off_axis: springs, off_axis_stiffness: 500}}}
