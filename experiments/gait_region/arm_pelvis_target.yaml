# Arm "pelvis target" (issue 36): H1922RS2v3's stance glut_med and add_mag answer the pelvis's
# list about 0, level (their P0, controller.reflexes[20] and [21] of
# scenarios/includes/h1922_rs2_reflexes.yaml, mirrored for the left leg). The reference's
# stance side is up by 3.7 deg in single stance, a list of -0.065 rad for the right leg's
# stance. The robust gait falls with P0 -0.02 (at 5.3 s), so, as the model changes, a
# continuation of five 20-generation stages moving both targets there: -0.01, -0.02, -0.035,
# -0.05, -0.065 rad; the protocol's 100 generations. Does the pelvis follow its target?
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: p010, generations: 20, set: {"controller.reflexes[20].P0": -0.01, "controller.reflexes[21].P0": -0.01}}
  - {name: p020, generations: 20, set: {"controller.reflexes[20].P0": -0.02, "controller.reflexes[21].P0": -0.02}}
  - {name: p035, generations: 20, set: {"controller.reflexes[20].P0": -0.035, "controller.reflexes[21].P0": -0.035}}
  - {name: p050, generations: 20, set: {"controller.reflexes[20].P0": -0.05, "controller.reflexes[21].P0": -0.05}}
  - {name: p065, generations: 20, set: {"controller.reflexes[20].P0": -0.065, "controller.reflexes[21].P0": -0.065}}
