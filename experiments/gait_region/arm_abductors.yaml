# Arm "abductors" (issue 36): glut_med's max isometric force x 1.5 (model option
# `abductors: strong`, docs/physics.md), since the abductors are the model's thinnest margin
# (1.52x the reference's peak hip abduction moment) and the stance-side pelvis drop is the
# gait of weak abductors (compensated Trendelenburg). Controller and protocol unchanged.
include: ../../scenarios/h1922_predictive.yaml
model: {name: h1922, abductors: strong}
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
