# Arm "the knee gate, the study's knee limit and Hyfydy's activation law, finer" (issue 36;
# not the protocol): gate_limit_mix walked 10 s at activation_mix 0.1, fell at 0.2, and at
# 0.3 met both knee bars (6.8 deg at 25-45 %, a loading peak of 21.8 deg at 9 %) in a walk
# that fell at 9.9 s; from its 0.1 gait, five 25-generation stages of 0.04, 0.14 to 0.3, the
# gate and the 5 deg limit held; the study's optimum, 2,125 evaluations.
include: arm_gate_limit.yaml
model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.1}
optimizer:
  init_file: ../../results/gait_region/gate_limit_mix/01_mix010/best.par   # from this file
stages:
  - {name: mix014, generations: 25, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.14}}}
  - {name: mix018, generations: 25, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.18}}}
  - {name: mix022, generations: 25, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.22}}}
  - {name: mix026, generations: 25, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.26}}}
  - {name: mix030, generations: 25, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.3}}}
