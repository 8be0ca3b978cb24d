# Arm "double support, longer" (issue 36): double_support's optimum through 100 more
# generations of the optimum alone (the included arm's controller; its curriculum dropped),
# as lumbar_pelvis_long: does the objective keep falling, and does the pelvis stay up?
include: arm_double_support.yaml
optimizer:
  init_file: ../../results/gait_region/double_support/02_optimum/best.par   # from this file
  generations: 100
stages: ~
