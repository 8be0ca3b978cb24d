# Arm "early liftoff" (issue 36): in every gait here the trailing knee stays on its limit
# spring until the other foot lands (3 deg at 52 % of the cycle against the reference's 20;
# 19 deg at 60 % against 41) and the trailing hip extends to -12 deg (-2), so the trailing leg
# stays long through double support, and in the loading response the new stance side drops
# (pelvic obliquity +1.4 deg at heel strike, -2.5 at 10 %; the reference rises from -1.6 to
# +4.9). The vasti's stance reflexes end at Liftoff, which H1922's GaitStateController enters
# when the other leg is loaded (SCONE's liftoff_threshold -1, never by the leg's position).
# Here the trailing leg also enters Liftoff when it is far enough behind the body: the
# threshold in leg lengths (controller.liftoff_threshold; -0.45 leaves the robust gait as it
# is, -0.40 fells it at 6.9 s), moved in five 20-generation stages, -0.44, -0.42, -0.40,
# -0.38, -0.36; the protocol's start and 100 generations. Does an earlier pre-swing knee let
# the trailing side drop, and the stance side rise?
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: t44, generations: 20, set: {controller.liftoff_threshold: -0.44}}
  - {name: t42, generations: 20, set: {controller.liftoff_threshold: -0.42}}
  - {name: t40, generations: 20, set: {controller.liftoff_threshold: -0.40}}
  - {name: t38, generations: 20, set: {controller.liftoff_threshold: -0.38}}
  - {name: t36, generations: 20, set: {controller.liftoff_threshold: -0.36}}
