# Arm "double support" (issue 36): the roll keeps its phase under every lever (the landing
# side up at heel strike, sinking through the loading response), so this arm gives the two
# legs of double support frontal laws of their own: the trailing leg's (Liftoff, where the
# swing group's femur law drives glut_med and add_mag while the leg still carries 460 N) and
# the leading leg's (EarlyStance, on top of the stance law), each glut_med and add_mag on the
# pelvis's list (mirror_left), gains from 0, prior SD 1 and 0.1. From slant_lumbar_pelvis's
# optimum (both of its laws held), in pelvis_anneal's curriculum: the pelvis and the hip's
# adduction tracked for 50 generations, then the optimum alone for 50.
include: arm_slant_lumbar_pelvis.yaml
optimizer:
  init_file: ../../results/gait_region/slant_lumbar_pelvis/02_optimum/best.par   # from this file
controller:
  extra_reflexes:   # slant_lumbar_pelvis's law at k 0.3, then the 8 new parameters
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: [Liftoff], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
