# Arm "abductors" (issue 36): glut_med's max isometric force x 1.5 (model option
# `glut_med_strength`, docs/physics.md). The abductors are the model's thinnest margin (1.52x
# the reference's peak hip abduction moment) and a stance-side pelvis drop is the gait of weak
# abductors (compensated Trendelenburg). The robust gait falls at 4.7 s with x 1.1 and at
# 2.4 s with x 1.5, so the arm is a continuation: five stages raise the strength by 0.1 each,
# each restarting from the last best, 20 generations apiece: the protocol's 100 generations.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: x1_1, generations: 20, set: {model: {name: h1922, glut_med_strength: 1.1}}}
  - {name: x1_2, generations: 20, set: {model: {name: h1922, glut_med_strength: 1.2}}}
  - {name: x1_3, generations: 20, set: {model: {name: h1922, glut_med_strength: 1.3}}}
  - {name: x1_4, generations: 20, set: {model: {name: h1922, glut_med_strength: 1.4}}}
  - {name: x1_5, generations: 20, set: {model: {name: h1922, glut_med_strength: 1.5}}}
