# Arm "lumbar, pelvis tracked, then the optimum longer" (issue 36): lumbar_pelvis's gait
# through 100 more generations of the optimum alone (its lumbar term at 80 Nm/rad; another
# 1,700 evaluations). Does the optimum keep the pelvis where tracking put it, or take it back
# as it did from every other tracked gait?
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/gait_region/lumbar_pelvis/02_optimum/best.par   # from this file
  seeds: 1
  generations: 100
controller:
  trunk:   # arm_lumbar_pelvis.yaml's
    - {type: body, target: lumbar_extension, source: torso, axis: z, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: "-0.11~0.01<-0.5,0.5>"}
    - {type: body, target: lumbar_bending, source: torso, axis: x, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: 0}
    - {type: body, target: lumbar_rotation, source: torso, axis: y, delay: 0.005, KP: "150~7.5<0,500>", KV: "30~1.5<0,50>", P0: 0}
    - {type: dof, target: lumbar_bending, source: pelvis_list, delay: 0.005, KP: 80, KV: "0~5<-50,50>"}
