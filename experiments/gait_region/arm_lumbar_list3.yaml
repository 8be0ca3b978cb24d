# Arm "lumbar on the list, further" (issue 36): lumbar_list2 walks at 80 Nm/rad with the
# pelvis's single-stance drop down to -1.3 deg (-2.3 at 74, -1.9 at 62): from its 80 Nm/rad
# gait, 84, 88, 94, 100, 110 Nm/rad in five more 20-generation stages (5,100 evaluations since
# the robust gait; that gait falls at 84, at 7.5 s). Does the pelvis cross to the
# reference's side?
include: arm_lumbar_list.yaml
optimizer:
  init_file: ../../results/gait_region/lumbar_list2/05_k80/best.par   # from this file
stages:
  - {name: k84, generations: 20, set: {"controller.trunk[3].KP": 84}}
  - {name: k88, generations: 20, set: {"controller.trunk[3].KP": 88}}
  - {name: k94, generations: 20, set: {"controller.trunk[3].KP": 94}}
  - {name: k100, generations: 20, set: {"controller.trunk[3].KP": 100}}
  - {name: k110, generations: 20, set: {"controller.trunk[3].KP": 110}}
