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
fourier:
  harmonics: 5
  window: 2.0
  bound: 10.0
contact:
  friction: 1.0
  heel_off: 0.5
constraints:
  posture_tol_deg: 10.0
  clearance: 0.01
cost:
  kind: fatigue
  exponent: 3.0
optimizer:
  method: slsqp
  max_iter: 150
  continuation: false
validation:
  ssp_start_percent: 12.0
  ssp_end_percent: 50.0
  emg_on_threshold: 0.2
