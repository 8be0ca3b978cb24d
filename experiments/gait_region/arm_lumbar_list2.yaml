# Arm "lumbar on the list, finer" (issue 36): lumbar_list walked at 50 Nm/rad with the pelvis
# at -2.3 deg, and at 70 its best walk fell at 9.3 s, with the first positive single-stance
# obliquity of these arms (+0.5 deg). From its 50 Nm/rad gait, smaller steps: 56, 62, 68, 74,
# 80 Nm/rad in five 20-generation stages (another 1,700 evaluations). Does a gait walk with
# the pelvis up?
include: arm_lumbar_list.yaml
optimizer:
  init_file: ../../results/gait_region/lumbar_list/04_k50/best.par   # from this file
stages:
  - {name: k56, generations: 20, set: {"controller.trunk[3].KP": 56}}
  - {name: k62, generations: 20, set: {"controller.trunk[3].KP": 62}}
  - {name: k68, generations: 20, set: {"controller.trunk[3].KP": 68}}
  - {name: k74, generations: 20, set: {"controller.trunk[3].KP": 74}}
  - {name: k80, generations: 20, set: {"controller.trunk[3].KP": 80}}
