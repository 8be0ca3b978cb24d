# Arm "wrap, placement" (issue 36): do the two things that widen the region that walks
# (docs/gait-region.md, "Why every search is local") add up? From the glut_med_wrap arm's
# gait, on its model, foot_placement_wide's law (gains from 0, prior SD 1.5) under the
# protocol: sigma 0.03, 100 generations.
include: arm_glut_med_wrap.yaml
optimizer:
  init_file: ../../results/gait_region/glut_med_wrap/best.par   # paths resolve from this file
controller:
  extra_reflexes:
    - {states: swing, type: com, target: glut_med, axis: z, delay: 0.05, KP: "0~1.5<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~1.5<-5,5>"}
    - {states: swing, type: com, target: add_mag, axis: z, delay: 0.05, KP: "0~1.5<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~1.5<-5,5>"}
