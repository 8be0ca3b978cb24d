# Arm "exptrack, a stable gait before a noisy one" (issue 36): the flexed-knee gaits fall
# without noise (exptrack_staged's 20 s stage walked 15.5 s, its 30 s stage 8.9 s), so before
# any noise stage, 400 generations of 60 s walks without noise from the longest of them
# (exptrack_staged's 20 s stage), the speed judged on the last 5 s: does the flexed knee give
# a gait that is a stable limit cycle? Not the protocol's budget; resumable (arms.sh).
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: ../../results/gait_region/exptrack_staged/02_long20/best.par   # from this file
  generations: 400
simulation: {duration: 60.0}
objective: {speed_window: 5.0}
