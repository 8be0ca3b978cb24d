# Arm "vasti at landing" (issue 36): the leading knee lands at 12.6 deg and peaks at 27 deg
# at 7 % of the cycle (the reference: 7.5, and 21.7 at 12 %), while the pelvis's leading
# side sinks through double support (double_support.py). The vasti act in stance only, so
# they answer the load after the leg's state changes and their 0.02 s delay; Perry's (1992)
# vasti are on from 95 % of the cycle (gaitopt/data/reference/perry1992_emg_onoff.csv). A
# constant excitation of the vasti in the Landing state, from 0, prior SD 1; the protocol's
# start and budget.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
  generations: 100
controller:
  extra_reflexes:
    - {states: [Landing], target: vasti, delay: 0.01, C0: "0~1<-0.5,1>"}
