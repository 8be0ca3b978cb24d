# Arm "double support, trailing knee" (issue 36): preswing_forced's lever on double_support's
# optimum. In preswing_forced the re-optimised pelvis rose from -3.7 to -2.5 deg as the
# trailing leg's bifemsh constant in Liftoff rose from 0.1 to 0.6; double_support's gait
# walks with 0.1 and falls with 0.2 (at 8.4 s), so a continuation of five 20-generation
# stages, C0 0.05, 0.1, 0.15, 0.2 and 0.3, double_support's laws held and its curriculum
# dropped (the study's optimum throughout); the protocol's 100 generations.
include: arm_double_support.yaml
optimizer:
  init_file: ../../results/gait_region/double_support/02_optimum/best.par   # from this file
controller:
  extra_reflexes:   # double_support's six laws (its gains from its optimum), then the constant
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: [Liftoff], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], target: bifemsh, delay: 0.01, C0: 0.05}
stages:
  - {name: c005, generations: 20, set: {"controller.extra_reflexes[6].C0": 0.05}}
  - {name: c010, generations: 20, set: {"controller.extra_reflexes[6].C0": 0.1}}
  - {name: c015, generations: 20, set: {"controller.extra_reflexes[6].C0": 0.15}}
  - {name: c020, generations: 20, set: {"controller.extra_reflexes[6].C0": 0.2}}
  - {name: c030, generations: 20, set: {"controller.extra_reflexes[6].C0": 0.3}}
