# Arm "placement, pelvis tracked" (issue 36): arm_pelvis_anneal.yaml's curriculum (pelvis
# tracking for 50 generations, then the optimum alone for 50) from the foot_placement_wide
# arm's gait at sigma 0.1, where the region that walks is wider (arm_placement_sigma.yaml).
include: arm_pelvis_anneal.yaml
optimizer:
  init_file: ../../results/gait_region/foot_placement_wide/best.par   # paths resolve from this file
  sigma: 0.1
controller:
  extra_reflexes:
    - {states: swing, type: com, target: glut_med, axis: z, delay: 0.05, KP: "0~1.5<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~1.5<-5,5>"}
    - {states: swing, type: com, target: add_mag, axis: z, delay: 0.05, KP: "0~1.5<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~1.5<-5,5>"}
