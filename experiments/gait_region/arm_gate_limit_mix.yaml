# Arm "the knee gate, the study's knee limit and Hyfydy's activation law" (issue 36; not the
# protocol): gate_limit's gait (its mid-stance knee 5.9 deg, its loading peak 27 deg at 7 %)
# through activation_mix's continuation, which lowered and delayed the loading peak of the
# shipped gait (25 deg at 7 % to 21-22 deg at 8-9 %): activation_mix 0.1 to 0.5 in five
# 20-generation stages, the knee limit at 5 deg and the gate held; the study's optimum,
# 1,700 evaluations.
include: arm_gate_limit.yaml
model: {name: h1922, knee_limit_deg: 5.0}
optimizer:
  init_file: ../../results/gait_region/gate_limit/03_knee5/best.par   # from this file
stages:
  - {name: mix010, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.1}}}
  - {name: mix020, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.2}}}
  - {name: mix030, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.3}}}
  - {name: mix040, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.4}}}
  - {name: mix050, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.5}}}
