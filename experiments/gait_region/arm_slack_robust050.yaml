# Arm "a slack fibre that keeps up, made robust" (issue 36; not the protocol): slack_speed's
# 0.5 gait (both knee bars in a 10 s walk that 1 % motor noise fells) through the noisy stages
# that made the shipped gait and gate_limit_robust pass the noise bar: 100 generations of 10 s
# walks and 150 of 20 s walks, each under 2 new draws of 1 % motor noise per generation and
# ending on 10 fresh ones; slack_speed 0.5, the gate and the 5 deg limit held; 4,250 evaluations.
include: arm_gate_limit_robust.yaml
model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.5}
optimizer:
  init_file: ../../results/gait_region/slack_speed/09_slack050/best.par   # from this file
