# USDEID single-support-phase prediction at four speeds (Rahmati et al. 2018, THC 26:889).
# Defaults are documented in gaitopt/usdeid/scenario.py and docs/usdeid.md.
method: usdeid
name: ssp2d_usdeid
speeds: [1.55, 2.07, 3.10, 4.07]
model:
  path: models/planar7.xml
  fmax: gait2dc
timing:
  nodes: 24
  intervals: 23
  reference_speed: 1.55
  reference_interval: 0.024
  # 1.0: the 23 intervals span the SSP (literal); 0.76: they span a step (docs/usdeid.md)
  ssp_fraction: 1.0
  speed_rule: time_scaling   # the speed scales time only; hip_mean adds a hip-speed equality
fourier:
  harmonics: 5
  window: 2.0
  bound: 10.0
contact:
  friction: 1.0
  heel_off: 0.5
constraints:
  posture_tol_deg: 5.0
  clearance: 0.01
  min_dependent_force: 0.001   # F_d >= 0.1 % Fmax (facts 1.4: F_d >= eps)
cost:
  kind: fatigue
  exponent: 3.0
optimizer:
  method: ipopt           # IPOPT via CasADi, exact derivatives; slsqp | trust-constr | cma
  max_iter: 500           # per IPOPT phase (feasibility, then optimality)
  tol: 1.0e-6
  continuation: true      # speed ladder: each speed starts from the previous, time-scaled
  ladder_depth: 2
  feasibility_tol: 1.0e-3
  fallback: none
validation:
  ssp_start_percent: 12.0
  ssp_end_percent: 50.0
  emg_on_threshold: 0.2
  mse: range
