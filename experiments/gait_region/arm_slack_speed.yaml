# Arm "a slack fibre that keeps up with its path" (issue 36; not the protocol): at heel
# strike the vasti of every gait here are slack (40-55 ms from heel strike to 200 N, the knee
# flexing to about 20 deg meanwhile), because in swing the inactive damped fibre, as in
# OpenSim's Millard2012EquilibriumMuscle, shortens at about 0.07 v_max, slower than its path.
# The model option slack_speed lets a slack tendon's fibre shorten towards the path at least
# at that share of v_max. From gate_limit_robust3's gait (the knee gate and the study's 5 deg
# limit), the share raised from 0.07 to 0.5 in nine 20-generation stages of 10 s walks, the
# study's optimum without noise; 3,060 evaluations.
include: arm_gate_limit_robust3.yaml
optimizer:
  init_file: ../../results/gait_region/gate_limit_robust3/01_long20/best.par   # from this file
stages:
  - {name: slack007, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.07}}}
  - {name: slack010, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.1}}}
  - {name: slack013, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.13}}}
  - {name: slack016, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.16}}}
  - {name: slack020, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.2}}}
  - {name: slack025, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.25}}}
  - {name: slack030, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.3}}}
  - {name: slack040, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.4}}}
  - {name: slack050, generations: 20, set: {model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.5}}}
