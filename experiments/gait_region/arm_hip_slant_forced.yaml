# Arm "hip slant, forced" (issue 36): hip_slant's law with its gains fixed and raised, so
# that the stance hip is pushed towards the reference's adduction whatever the optimum
# prefers: glut_med KP -k and add_mag KP +k about P0 0.11 rad (the sign hip_slant's search
# chose for both, at -0.05 and +0.12). The robust gait walks with k 0.05 and falls with 0.1
# (at 6.9 s), so a continuation of five 20-generation stages: k 0.05, 0.1, 0.15, 0.2, 0.3
# (at k 0.3 and the robust gait's mid-stance hip, about -0.03 rad, a shift of 0.04 in each
# excitation); the protocol's 100 generations. Does the stance leg's slant, and with it the
# load, follow?
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
controller:
  extra_reflexes:   # the KV gains are free, from 0; the stages set KP
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.05, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.05, P0: 0.11, KV: "0~0.3<-2,2>"}
stages:
  - {name: k005, generations: 20, set: {"controller.extra_reflexes[0].KP": -0.05, "controller.extra_reflexes[1].KP": 0.05}}
  - {name: k010, generations: 20, set: {"controller.extra_reflexes[0].KP": -0.1, "controller.extra_reflexes[1].KP": 0.1}}
  - {name: k015, generations: 20, set: {"controller.extra_reflexes[0].KP": -0.15, "controller.extra_reflexes[1].KP": 0.15}}
  - {name: k020, generations: 20, set: {"controller.extra_reflexes[0].KP": -0.2, "controller.extra_reflexes[1].KP": 0.2}}
  - {name: k030, generations: 20, set: {"controller.extra_reflexes[0].KP": -0.3, "controller.extra_reflexes[1].KP": 0.3}}
