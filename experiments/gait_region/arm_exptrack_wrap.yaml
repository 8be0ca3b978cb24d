# Arm "exptrack, wrap" (issue 36): the flexed-knee start on the glut_med wrap's model. The
# wrap holds glut_med's abduction moment arm in adduction, and it made the stiff-knee gait
# the most noise-tolerant of the protocol's arms (7 of 8 draws of 1 % motor noise walk 10 s;
# the ExpTrack start: 0 of 8, every one falling sideways). The ExpTrack start falls at 4.8 s
# on this model, so the search begins from a falling gait. The protocol's 1,700 evaluations.
include: arm_glut_med_wrap.yaml
optimizer:
  init_file: starts/exptrack_track10.par   # paths resolve from this file
