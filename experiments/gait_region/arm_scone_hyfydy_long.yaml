# Arm "SCONE's start on Hyfydy's activation law, searched longer" (issue 36; not the
# protocol): scone_hyfydy's 10 s stage (its best falls at 3.5 s) continued for 200
# generations of 10 s walks; scone_opensim_long is its control.
include: arm_scone_hyfydy.yaml
optimizer:
  init_file: ../../results/gait_region/scone_hyfydy/02_walk10s/best.par
  init_use_best: true
  generations: 200
stages: ~
