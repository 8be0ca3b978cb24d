# Arm "foot placement" (issue 36): a frontal foot-placement law in swing, SIMBICON's
# theta_d = theta_d0 + c_d d + c_v v (Yin et al. 2007) and Song & Geyer's (2015) lateral
# target, as `com` reflexes on the swing leg's abductor (glut_med) and adductor (add_mag):
# the body COM's sideways position relative to the stance foot about P0 (KP) and its
# sideways velocity (KV). The gains start at 0, so the start is the robust gait exactly.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1                # the protocol's budget: 1 x 100 generations x lambda 17
  generations: 100
controller:
  extra_reflexes:
    - {states: swing, type: com, target: glut_med, axis: z, delay: 0.05, KP: "0~0.1<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~0.1<-5,5>"}
    - {states: swing, type: com, target: add_mag, axis: z, delay: 0.05, KP: "0~0.1<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~0.1<-5,5>"}
