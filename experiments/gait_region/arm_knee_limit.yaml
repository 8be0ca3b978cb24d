# Arm "knee limit" (issue 36's physics change): the knee's extension limit spring begins at
# 5 deg of flexion, as the study's text has it, instead of H1922's 3 deg (model option
# `knee_limit_deg`, docs/physics.md). The robust gait falls at 9.0 s with 5 deg, so the arm
# is a continuation: 4 deg, then 5 deg, 50 generations each (the protocol's 100).
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: knee4, generations: 50, set: {model: {name: h1922, knee_limit_deg: 4.0}}}
  - {name: knee5, generations: 50, set: {model: {name: h1922, knee_limit_deg: 5.0}}}
