# Arm "lumbar, pelvis tracked" (issue 36): pelvis_anneal's curriculum (the pelvis tracked for
# 50 generations, then the optimum alone for 50) from lumbar_list2's 80 Nm/rad gait, with its
# lumbar term on the pelvis's list held at 80 Nm/rad. Tracking alone lifted the robust gait's
# pelvis to -1.7 deg, and the optimum took it back; with a lever that lifts it, does the
# optimum stage keep it?
include: arm_pelvis_anneal.yaml
optimizer:
  init_file: ../../results/gait_region/lumbar_list2/05_k80/best.par   # from this file
controller:
  trunk:   # arm_lumbar_list.yaml's, at lumbar_list2's last gain
    - {type: body, target: lumbar_extension, source: torso, axis: z, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: "-0.11~0.01<-0.5,0.5>"}
    - {type: body, target: lumbar_bending, source: torso, axis: x, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: 0}
    - {type: body, target: lumbar_rotation, source: torso, axis: y, delay: 0.005, KP: "150~7.5<0,500>", KV: "30~1.5<0,50>", P0: 0}
    - {type: dof, target: lumbar_bending, source: pelvis_list, delay: 0.005, KP: 80, KV: "0~5<-50,50>"}
