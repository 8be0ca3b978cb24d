# Arm "abductors, rescaled" (issue 36): glut_med's max isometric force x 1.3 (model option
# `glut_med_strength`) from the robust gait with every glut_med gain (KL, KV, KP, C0; not L0)
# divided by 1.3 (starts/glut_med_x1_3.par), so that the start asks the stronger muscle for
# about the same force at 1/1.3 of the activation: the start walks (the robust gait itself
# falls at 2.9 s on this model) and its abductors cost less. The arm `abductors` raised the
# strength with the gains unchanged and fell. Otherwise the common protocol: does the search
# spend the cheaper abductors on the frontal plane? Every gait here carries about half the
# reference's stance hip abductor moment (docs/gait-region.md).
include: ../../scenarios/h1922_predictive.yaml
model: {name: h1922, glut_med_strength: 1.3}
optimizer:
  init_file: starts/glut_med_x1_3.par   # paths resolve from this file
  seeds: 1                # the protocol's budget: 1 x 100 generations x lambda 17
  generations: 100
