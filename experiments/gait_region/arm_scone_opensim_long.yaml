# Arm "SCONE's start on the default activation law, searched longer": scone_hyfydy_long's
# control, scone_opensim's 10 s stage continued for 200 generations of 10 s walks.
include: arm_scone_opensim.yaml
optimizer:
  init_file: ../../results/gait_region/scone_opensim/02_walk10s/best.par
  init_use_best: true
  generations: 200
stages: ~
