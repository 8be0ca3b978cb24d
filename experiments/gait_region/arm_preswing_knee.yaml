# Arm "pre-swing knee" (issue 36): in the first double support (0-13 % of the cycle,
# double_support.py) the reference lifts the leading side of the pelvis by 7.9 deg and the
# baseline lowers it by 3.4; the trailing knee starts on its limit spring (3.3 deg; the
# reference's 17.6) and flexes to 31.8 deg (50.7). In Liftoff (the trailing leg's double
# support) a constant excitation of the knee's flexors, bifemsh and gastroc, from 0, prior
# SD 1 (+-0.03 at sigma 0.03); the protocol's start and budget.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1                # the protocol's budget: 1 x 100 generations x lambda 17
  generations: 100
controller:
  extra_reflexes:   # 2 parameters not in the file, from 0 (a constant does not use the delay)
    - {states: [Liftoff], target: bifemsh, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: [Liftoff], target: gastroc, delay: 0.01, C0: "0~1<-0.5,1>"}
