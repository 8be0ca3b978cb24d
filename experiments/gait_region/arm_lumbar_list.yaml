# Arm "lumbar on the list" (issue 36): hip_slant_forced2 pushed the stance leg's slant to the
# reference's (hip adduction r -0.23, steps 0.069 m wide) and the pelvis still dropped (-3.1
# deg): the roll is the pelvis's, not the leg's. Between pelvis and torso, the lumbar motor
# (SCONE's joint motor, which no criterion charges) answers only the torso's world roll. Here
# it also answers the pelvis's list: a `dof` term on lumbar_bending from pelvis_list, KP fixed
# and raised in five 20-generation stages (10, 20, 35, 50, 70 Nm/rad; + turns the pelvis's
# stance side up: the robust gait's single-stance obliquity goes from -4.1 to -3.5 deg at 20
# and it falls at 60, at 7.1 s), KV free from 0; the protocol's start and 100 generations.
# The trunk list replaces the included one: its first three terms are H1922RS2v3's.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
controller:
  trunk:
    - {type: body, target: lumbar_extension, source: torso, axis: z, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: "-0.11~0.01<-0.5,0.5>"}
    - {type: body, target: lumbar_bending, source: torso, axis: x, delay: 0.005, KP: "150~7.5<0,500>", KV: "20~1<0,50>", P0: 0}
    - {type: body, target: lumbar_rotation, source: torso, axis: y, delay: 0.005, KP: "150~7.5<0,500>", KV: "30~1.5<0,50>", P0: 0}
    - {type: dof, target: lumbar_bending, source: pelvis_list, delay: 0.005, KP: 10, KV: "0~5<-50,50>"}
stages:
  - {name: k10, generations: 20, set: {"controller.trunk[3].KP": 10}}
  - {name: k20, generations: 20, set: {"controller.trunk[3].KP": 20}}
  - {name: k35, generations: 20, set: {"controller.trunk[3].KP": 35}}
  - {name: k50, generations: 20, set: {"controller.trunk[3].KP": 50}}
  - {name: k70, generations: 20, set: {"controller.trunk[3].KP": 70}}
