# Arm "hip slant, forced further" (issue 36): hip_slant_forced's continuation on from its last
# stage (k 0.3, objective 7.686, better than the baseline arm's 7.715, with the pelvis still
# dropping by -3.0 deg): k 0.5, 0.75, 1.0, 1.5, 2.0 in five 20-generation stages, another
# 1,700 evaluations. At k 2 and the stance hip at the baseline's -0.02 rad, each excitation
# moves by 0.26: is the slant then the law's, or does the search still keep the drop?
include: arm_hip_slant_forced.yaml
optimizer:
  init_file: ../../results/gait_region/hip_slant_forced/05_k030/best.par   # from this file
stages:
  - {name: k050, generations: 20, set: {"controller.extra_reflexes[0].KP": -0.5, "controller.extra_reflexes[1].KP": 0.5}}
  - {name: k075, generations: 20, set: {"controller.extra_reflexes[0].KP": -0.75, "controller.extra_reflexes[1].KP": 0.75}}
  - {name: k100, generations: 20, set: {"controller.extra_reflexes[0].KP": -1.0, "controller.extra_reflexes[1].KP": 1.0}}
  - {name: k150, generations: 20, set: {"controller.extra_reflexes[0].KP": -1.5, "controller.extra_reflexes[1].KP": 1.5}}
  - {name: k200, generations: 20, set: {"controller.extra_reflexes[0].KP": -2.0, "controller.extra_reflexes[1].KP": 2.0}}
