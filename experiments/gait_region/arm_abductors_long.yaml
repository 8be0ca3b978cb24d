# Arm "abductors, long" (issue 36): abductors_rescaled (glut_med x 1.3, its gains / 1.3) at 8x
# the protocol's budget, 4 seeds x 200 generations x lambda 17 = 13,600 evaluations, as
# exptrack_long: with cheaper abductors, does a longer search move the frontal plane?
include: arm_abductors_rescaled.yaml
optimizer:
  seeds: 4
  generations: 200
