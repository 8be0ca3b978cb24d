# Geyer & Herr's (2010) knee-overextension gate on the stance vasti (SCONE's GH2010 port,
# ConditionalMuscleReflex; not in H1922RS2v3), as data: the vasti's own force, length and
# velocity feedback is off while the knee, read with the reflex's delay, is within 10 deg of
# full extension (-0.175 rad) and still extending (docs/controller.md). With the study's 5 deg
# knee limit it lifts the stance knee off its limit spring (issue 36; docs/gait-region.md,
# "From the shipped gait": the arms knee_gate, gate_limit and after).
controller:
  gates:
    - {target: vasti, dof: knee_angle, above: -0.175}
