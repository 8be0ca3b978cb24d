# Arm "pre-swing knee" (issue 36): in the baseline's double support (80 ms from the leading
# leg's load) the pelvis rolls by +2.8 deg, the leading side down. The leading knee flexes
# from 14 to 24 deg (the leg 11-14 mm shorter), the trailing one from 3.7 to 16 deg only
# (7-9 mm; the reference's from 20 to 41 deg), so the leading side sinks. In Liftoff (the
# trailing leg's double support) a constant excitation of the knee's flexors, bifemsh and
# gastroc, from 0, prior SD 1 (+-0.03 at sigma 0.03); the protocol's start and budget.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1                # the protocol's budget: 1 x 100 generations x lambda 17
  generations: 100
controller:
  extra_reflexes:   # 2 parameters not in the file, from 0 (a constant does not use the delay)
    - {states: [Liftoff], target: bifemsh, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: [Liftoff], target: gastroc, delay: 0.01, C0: "0~1<-0.5,1>"}
