# Arm "late-stance vasti, forced" (issue 36): a negative constant on the vasti in LateStance
# (from the stance foot passing behind the pelvis to the other foot's contact), fixed and
# lowered in five 20-generation stages, C0 -0.03 to -0.15: the vasti's length feedback
# (the robust gait's L0 0.32, below the fibre's 0.59 l_opt at full extension) keeps them on
# against the knee's flexors through mid-stance, so the knee rests on its limit spring. The
# robust gait walks its 10 s with -0.05 and falls at 7.4 s with -0.1; the protocol's 100
# generations. Does the stance knee leave its spring?
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
controller:
  extra_reflexes:   # no free parameter: the stages set C0
    - {states: [LateStance], target: vasti, delay: 0.02, C0: -0.03}
stages:
  - {name: c003, generations: 20, set: {"controller.extra_reflexes[0].C0": -0.03}}
  - {name: c006, generations: 20, set: {"controller.extra_reflexes[0].C0": -0.06}}
  - {name: c009, generations: 20, set: {"controller.extra_reflexes[0].C0": -0.09}}
  - {name: c012, generations: 20, set: {"controller.extra_reflexes[0].C0": -0.12}}
  - {name: c015, generations: 20, set: {"controller.extra_reflexes[0].C0": -0.15}}
