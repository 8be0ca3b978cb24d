# The frontal-plane and double-support terms of the shipped predictive gait
# (results/h1922_predictive_ds, issue 36; docs/gait-region.md, "Double support"), as data on
# top of H1922RS2v3 (h1922_rs2_reflexes.yaml). Each was an arm of the gait-region study:
# - the lumbar motor also answers the pelvis's list at 70 Nm/rad (lumbar_list); the trunk list
#   replaces the included one, its first three terms H1922RS2v3's;
# - the stance leg's slant: glut_med and add_mag on the stance hip's adduction (hip_slant_forced);
# - the two legs of double support: glut_med and add_mag on the pelvis's list in Liftoff (the
#   trailing leg) and EarlyStance (the leading leg) (double_support);
# - the trailing knee: constant bifemsh and gastroc excitations in Liftoff (preswing_knee).
controller:
  trunk:
    - {type: body, target: lumbar_extension, source: torso, axis: z, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: "-0.11~0.01<-0.5,0.5>"}
    - {type: body, target: lumbar_bending, source: torso, axis: x, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: 0}
    - {type: body, target: lumbar_rotation, source: torso, axis: y, delay: 0.005, KP: "150~7.5<0,500>", KV: "30~1.5<0,50>", P0: 0}
    - {type: dof, target: lumbar_bending, source: pelvis_list, delay: 0.005, KP: 70, KV: "0~5<-50,50>"}
  extra_reflexes:
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: [Liftoff], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], target: bifemsh, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: [Liftoff], target: gastroc, delay: 0.01, C0: "0~1<-0.5,1>"}
