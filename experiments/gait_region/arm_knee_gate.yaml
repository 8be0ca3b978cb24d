# Arm "knee gate" (issue 36): Geyer & Herr's (2010) knee-overextension gate on the stance
# vasti, as SCONE's GH2010 port has it (ConditionalMuscleReflex, knee_angle above -0.175 rad
# and extending: the vasti's own KF, KL and KV terms off, C0 kept). Everything else is the
# common protocol of experiments/gait_region/README.md: the study's optimum objective, 10 s
# walks, from the robust gait.
include: ../../scenarios/h1922_predictive.yaml
controller:
  gates:
    - {target: vasti, dof: knee_angle, above: -0.175}
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1                # the protocol's budget: 1 x 100 generations x lambda 17
  generations: 100
