# The study's optimum as a predictive gait with a flexed stance knee (issue 36,
# results/h1922_predictive_knee): h1922_predictive_ds.yaml's objective and controller, with
# Geyer & Herr's knee gate on the vasti (their force feedback off within 10 deg of
# extension while the knee extends), the study's 5 deg knee limit and the vasti's slack
# fibre keeping up (slack_speed 0.12; docs/gait-region.md, "From the robust knee gait"),
# from that gait.
include: h1922_predictive_ds.yaml
model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
controller:
  gates:
    - {target: vasti, dof: knee_angle, above: -0.175}
optimizer:
  init_file: ../results/h1922_predictive_knee/best.par
