method: usdeid
name: ssp2d_usdeid
speeds:
- 1.55
- 2.07
- 3.1
- 4.07
model:
  path: models/planar7.xml
  fmax: gait2dc
  dependent:
  - glutei
  - vasti
  - soleus
timing:
  nodes: 24
  intervals: 23
  reference_speed: 1.55
  reference_interval: 0.024
  ssp_fraction: 1.0
  speed_rule: time_scaling
fourier:
  harmonics: 5
  window: 2.0
  bound: 10.0
contact:
  friction: 1.0
  heel_off: 0.5
  max_pitch_deg: 45.0
constraints:
  rom_hip:
  - -30.0
  - 60.0
  rom_knee:
  - 0.0
  - 90.0
  rom_ankle:
  - -40.0
  - 30.0
  rom_hat:
  - -10.0
  - 25.0
  posture_tol_deg: 5.0
  clearance: 0.01
  swing_contact_at_ends: true
  min_dependent_force: 0.001
cost:
  kind: fatigue
  exponent: 3.0
optimizer:
  method: ipopt
  max_iter: 500
  tol: 1.0e-06
  acceptable_tol: 0.0001
  hessian: exact
  feasibility_phase: true
  fd_step: 1.0e-06
  continuation: true
  ladder_depth: 2
  feasibility_tol: 0.001
  fallback: none
  fallback_iter: 100
  cma_sigma: 0.02
  cma_popsize: 0
  penalty: 1000.0
  seed: 1
  restore_iter: 60
  restore_tol: 0.001
validation:
  ssp_start_percent: 12.0
  ssp_end_percent: 50.0
  emg_on_threshold: 0.2
  mse: range
