# Arm "the knee gate and the study's knee limit, from the shipped gait" (issue 36; not the
# protocol): the two knee levers that moved the protocol's mid-stance knee most, together.
# Geyer & Herr's knee-overextension gate on the stance vasti (knee_gate: 3.2 deg at 25-45 %
# against the baseline's 2.2) and the knee's extension limit at the study's 5 deg instead of
# H1922's 3 (knee_limit: 3.8 deg), from results/h1922_predictive_ds: the gate alone (20
# generations), then the limit at 4 deg (40) and 5 deg (40); the study's optimum, 1,700
# evaluations.
include: ../../scenarios/h1922_predictive_ds.yaml
controller:
  gates:
    - {target: vasti, dof: knee_angle, above: -0.175}
optimizer:
  init_file: ../../results/h1922_predictive_ds/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: gate, generations: 20}
  - {name: knee4, generations: 40, set: {model: {name: h1922, knee_limit_deg: 4.0}}}
  - {name: knee5, generations: 40, set: {model: {name: h1922, knee_limit_deg: 5.0}}}
