# Arm "pre-swing knee, forced" (issue 36): preswing_knee's bifemsh constant in Liftoff fixed
# and raised, so that the trailing knee flexes in double support whatever the optimum
# prefers: a continuation of five 20-generation stages at C0 0.1, 0.2, 0.3, 0.45 and 0.6
# (bifemsh's swing reflex adds its force feedback on top; the robust gait walks
# its 10 s with each); the protocol's 100 generations.
# Does the trailing side drop, and the leading side stay up?
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
controller:
  extra_reflexes:   # no free parameter: the stages set C0
    - {states: [Liftoff], target: bifemsh, delay: 0.01, C0: 0.1}
stages:
  - {name: c010, generations: 20, set: {"controller.extra_reflexes[0].C0": 0.1}}
  - {name: c020, generations: 20, set: {"controller.extra_reflexes[0].C0": 0.2}}
  - {name: c030, generations: 20, set: {"controller.extra_reflexes[0].C0": 0.3}}
  - {name: c045, generations: 20, set: {"controller.extra_reflexes[0].C0": 0.45}}
  - {name: c060, generations: 20, set: {"controller.extra_reflexes[0].C0": 0.6}}
