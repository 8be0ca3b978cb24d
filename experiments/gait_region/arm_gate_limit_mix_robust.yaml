# Arm "both knee bars, made robust" (issue 36; not the protocol): gate_limit_mix2's gait at
# activation_mix 0.3 (the knee 6.8 deg at 25-45 %, a loading peak of 24.7 deg at 8 %: the
# first walking gait of the study's optimum to meet both knee bars) through
# gate_limit_robust's noisy stages: 100 generations of 10 s walks and 150 of 20 s walks, each
# under 2 new draws of 1 % motor noise per generation and ending on 10 fresh ones; the gate,
# the 5 deg limit and the mix held; 4,250 evaluations.
include: arm_gate_limit_robust.yaml
model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.3}
optimizer:
  init_file: ../../results/gait_region/gate_limit_mix2/05_mix030/best.par   # from this file
