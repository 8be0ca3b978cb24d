# Arm "hip slant, pelvis tracked" (issue 36): hip_slant's stance law (gains from 0) searched
# in pelvis_anneal's curriculum: the pelvis tracked for 50 generations, then the optimum alone
# for 50. Tracking moved the foot but not the load in every arm so far; with a term on the
# leg's slant, does tracking move the load, and does the optimum stage keep it?
include: arm_pelvis_anneal.yaml
controller:
  extra_reflexes:
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: "0~1.5<-5,5>", P0: "0.11~0.02<-0.2,0.3>", KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: "0~1.5<-5,5>", P0: "0.11~0.02<-0.2,0.3>", KV: "0~0.3<-2,2>"}
