# Arm "Hyfydy's activation law, searched longer" (issue 36; not the protocol):
# activation_hyfydy's 10 s stage, whose best falls at 7.3 s, continued for 150 generations of
# 10 s walks of the study's optimum, on Hyfydy's activation law.
include: arm_activation_hyfydy.yaml
optimizer:
  init_file: ../../results/gait_region/activation_hyfydy/02_walk10s/best.par
  generations: 150
stages: ~
