# Arm "slant, then lumbar, pelvis tracked" (issue 36): pelvis_anneal's curriculum (the pelvis
# tracked for 50 generations, then the optimum alone for 50) from slant_lumbar's 70 Nm/rad
# gait, both of its laws held (the slant law at k 0.3, the lumbar term at 70 Nm/rad).
include: arm_pelvis_anneal.yaml
optimizer:
  init_file: ../../results/gait_region/slant_lumbar/05_k70/best.par   # from this file
controller:
  extra_reflexes:   # hip_slant_forced's law at k 0.3
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
  trunk:   # arm_lumbar_list.yaml's, at slant_lumbar's last gain
    - {type: body, target: lumbar_extension, source: torso, axis: z, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: "-0.11~0.01<-0.5,0.5>"}
    - {type: body, target: lumbar_bending, source: torso, axis: x, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: 0}
    - {type: body, target: lumbar_rotation, source: torso, axis: y, delay: 0.005, KP: "150~7.5<0,500>", KV: "30~1.5<0,50>", P0: 0}
    - {type: dof, target: lumbar_bending, source: pelvis_list, delay: 0.005, KP: 70, KV: "0~5<-50,50>"}
