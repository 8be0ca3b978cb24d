# Arm "placement, wider steps" (issue 36's search that leaves the robust gait): the learned
# foot-placement law widens the region that walks. Of the 2 x 93 one-parameter steps of one
# prior SD, 87 fell the baseline arm's gait and 34 (of 2 x 99) the foot_placement_wide arm's
# (docs/gait-region.md, "Why every search is local"). So this arm starts from that arm's gait
# at 3.3x the protocol's sigma (0.1 instead of 0.03), the study's optimum, 100 generations.
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: ../../results/gait_region/foot_placement_wide/best.par   # paths resolve from this file
  sigma: 0.1
