# Arm "pre-swing knee, forced further" (issue 36): preswing_forced continued from its last
# stage (C0 0.6), whose pelvis rose with every stage: C0 0.7, 0.8, 0.9 and 1.0 (the
# excitation's ceiling) in four more 20-generation stages, another 1,360 evaluations.
include: arm_preswing_forced.yaml
optimizer:
  init_file: ../../results/gait_region/preswing_forced/05_c060/best.par   # from this file
stages:
  - {name: c070, generations: 20, set: {"controller.extra_reflexes[0].C0": 0.7}}
  - {name: c080, generations: 20, set: {"controller.extra_reflexes[0].C0": 0.8}}
  - {name: c090, generations: 20, set: {"controller.extra_reflexes[0].C0": 0.9}}
  - {name: c100, generations: 20, set: {"controller.extra_reflexes[0].C0": 1.0}}
