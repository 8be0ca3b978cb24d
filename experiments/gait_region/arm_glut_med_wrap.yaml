# Arm "glut_med wrap" (issue 36's abductor path): glut_med wraps over a cylinder at the hip,
# so that its abduction moment arm stays near 4.5 cm as the hip adducts instead of falling
# to 3.5 cm at 20 deg (model option `glut_med_wrap: cylinder`, docs/physics.md). With the
# hip abducted 5 deg or more nothing changes; the robust gait, whose stance hip is abducted,
# walks 10 s with it (8.141, against 8.175 without), so the arm is the protocol with the
# option set.
include: ../../scenarios/h1922_predictive.yaml
model: {name: h1922, glut_med_wrap: cylinder}
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
  generations: 100
