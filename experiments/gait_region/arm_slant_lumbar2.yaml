# Arm "slant, then lumbar, further" (issue 36): slant_lumbar walks at every gain up to
# 70 Nm/rad with the pelvis at -1.3 deg and the best objective on H1922's model (7.424).
# From its 70 Nm/rad gait, 80, 90, 100, 115, 130 Nm/rad in five more 20-generation stages,
# the slant law held at k 0.3 (3,400 evaluations since hip_slant_forced's gait).
include: arm_slant_lumbar.yaml
optimizer:
  init_file: ../../results/gait_region/slant_lumbar/05_k70/best.par   # from this file
stages:
  - {name: k80, generations: 20, set: {"controller.trunk[3].KP": 80}}
  - {name: k90, generations: 20, set: {"controller.trunk[3].KP": 90}}
  - {name: k100, generations: 20, set: {"controller.trunk[3].KP": 100}}
  - {name: k115, generations: 20, set: {"controller.trunk[3].KP": 115}}
  - {name: k130, generations: 20, set: {"controller.trunk[3].KP": 130}}
