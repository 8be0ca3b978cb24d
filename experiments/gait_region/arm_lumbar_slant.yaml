# Arm "lumbar and slant" (issue 36): the two levers that each moved one half of the frontal
# plane, together. lumbar_list2's lumbar term on the pelvis's list at 80 Nm/rad (the pelvis
# up to -1.3 deg, the steps 0.112 m wide) with hip_slant_forced's stance law, which narrowed
# the steps to 0.069 m and adducted the stance hip at k 1 (the pelvis still at -3.1 deg):
# from lumbar_list2's 80 Nm/rad gait, the slant law's k 0.02, 0.05, 0.1, 0.25, 0.5 in five
# 20-generation stages (its KV free from 0; that gait falls with k 0.02 already, at 6.6 s).
include: arm_lumbar_list.yaml
optimizer:
  init_file: ../../results/gait_region/lumbar_list2/05_k80/best.par   # from this file
controller:
  extra_reflexes:   # hip_slant_forced's; the stages set KP
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.02, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.02, P0: 0.11, KV: "0~0.3<-2,2>"}
stages:
  - {name: s002, generations: 20, set: {"controller.trunk[3].KP": 80, "controller.extra_reflexes[0].KP": -0.02, "controller.extra_reflexes[1].KP": 0.02}}
  - {name: s005, generations: 20, set: {"controller.trunk[3].KP": 80, "controller.extra_reflexes[0].KP": -0.05, "controller.extra_reflexes[1].KP": 0.05}}
  - {name: s010, generations: 20, set: {"controller.trunk[3].KP": 80, "controller.extra_reflexes[0].KP": -0.1, "controller.extra_reflexes[1].KP": 0.1}}
  - {name: s025, generations: 20, set: {"controller.trunk[3].KP": 80, "controller.extra_reflexes[0].KP": -0.25, "controller.extra_reflexes[1].KP": 0.25}}
  - {name: s050, generations: 20, set: {"controller.trunk[3].KP": 80, "controller.extra_reflexes[0].KP": -0.5, "controller.extra_reflexes[1].KP": 0.5}}
