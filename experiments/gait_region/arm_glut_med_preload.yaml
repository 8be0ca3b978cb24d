# Arm "glut_med preload" (issue 36): in every gait here the stance side drops in the
# loading response (pelvic obliquity +1.4 deg at heel strike, -2.5 deg at 10 %, where the
# reference rises from -1.6 to +4.9), and glut_med answers it only after the leg enters
# stance and the list's 0.05 s delay. Perry's (1992) glut_med is on from 95 % of the cycle,
# in terminal swing (gaitopt/data/reference/perry1992_emg_onoff.csv), and add_mag from 90 %.
# A constant excitation (C0) of each in the Landing state, from 0, prior SD 1 (+-0.03 at
# sigma 0.03); the protocol's start and budget.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1                # the protocol's budget: 1 x 100 generations x lambda 17
  generations: 100
controller:
  extra_reflexes:   # 2 parameters not in the file, from their means, 0 (a delay is required; a
                    # constant does not use it)
    - {states: [Landing], target: glut_med, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: [Landing], target: add_mag, delay: 0.01, C0: "0~1<-0.5,1>"}
