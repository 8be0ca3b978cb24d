# Arm "tracking bound" (issue 36): how far does tracking itself go from the widest region
# found? From the glut_med_wrap arm's gait (its search's sigma grew to 0.067; 58 of its 186
# one-parameter steps fall, against the baseline arm's 87), ExpTrack 4 with the shape term 2
# on top of the study's optimum, at sigma 0.1, 200 generations (3,400 evaluations: twice the
# protocol's budget). No optimum-alone stage: it bounds the overall r that this model and
# controller reach near the robust gait, not a gait to ship.
include: arm_glut_med_wrap.yaml
optimizer:
  init_file: ../../results/gait_region/glut_med_wrap/best.par   # paths resolve from this file
  sigma: 0.1
  generations: 200
objective:
  weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 4.0}
evaluation: {exptrack_r_weight: 2.0}
