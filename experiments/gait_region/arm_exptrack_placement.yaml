# Arm "exptrack, placement" (issue 36): the flexed-knee start given a foot-placement law
# before a wider search (docs/gait-region.md, "Why every search is local"). From the
# ExpTrack start with foot_placement_wide's law (gains from 0, prior SD 1.5; that arm's
# learned gains, transplanted, fell this gait at 6.6 s): 60 generations at the protocol's
# sigma 0.03 to learn the law, then 40 at sigma 0.1. The protocol's 1,700 evaluations.
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: starts/exptrack_track10.par   # paths resolve from this file
stages:
  - {name: placement, generations: 60}
  - {name: wide, generations: 40, set: {optimizer.sigma: 0.1}}
