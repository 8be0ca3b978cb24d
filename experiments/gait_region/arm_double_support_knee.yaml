# Arm "double support, trailing knee searched" (issue 36): preswing_knee's two constants in
# Liftoff (bifemsh and gastroc, from 0, prior SD 1), which the search raised to 0.50 and
# lowered to -0.27 from the robust gait, on double_support's optimum, its laws held and its
# curriculum dropped: 100 generations of the study's optimum.
include: arm_double_support_preswing.yaml
optimizer:
  generations: 100
controller:
  extra_reflexes:   # double_support's six laws, then preswing_knee's two constants
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: [Liftoff], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], target: bifemsh, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: [Liftoff], target: gastroc, delay: 0.01, C0: "0~1<-0.5,1>"}
stages: ~
