# Arm "slant, then lumbar" (issue 36): lumbar_slant's two levers in the other order. From
# hip_slant_forced's gait (its stance law at k 0.3, the protocol's most robust gait), the
# lumbar term on the pelvis's list (lumbar_list's, + turns the stance side up) raised in five
# 20-generation stages, 10, 20, 35, 50, 70 Nm/rad, with the slant law held at k 0.3.
include: arm_lumbar_list.yaml
optimizer:
  init_file: ../../results/gait_region/hip_slant_forced/05_k030/best.par   # from this file
controller:
  extra_reflexes:   # hip_slant_forced's law at its last stage's gains
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
