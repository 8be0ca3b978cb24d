# Arm "hip slant" (issue 36): a stance reflex on the stance hip's adduction, the leg's slant
# that sets where the foot carries the body, instead of on the pelvis's list. The stance
# glut_med and add_mag answer the hip's adduction about a target P0 (`dof` reflexes from
# hip_adduction, the leg's own, no mirroring: + is adduction on both sides) at the delay of
# their length reflexes (0.01 s). P0 starts at the reference's single-stance mean, 0.11 rad
# (6.7 deg at 15-45 % of the cycle, gaitopt/data/reference/); the gains start at 0 with
# foot_placement_wide's prior spread (KP std 1.5, so +-0.045 at sigma 0.03). The protocol's
# start and budget.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1                # the protocol's budget: 1 x 100 generations x lambda 17
  generations: 100
controller:
  extra_reflexes:   # 6 parameters not in the file: they start at their means
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: "0~1.5<-5,5>", P0: "0.11~0.02<-0.2,0.3>", KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: "0~1.5<-5,5>", P0: "0.11~0.02<-0.2,0.3>", KV: "0~0.3<-2,2>"}
