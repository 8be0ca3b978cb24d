# Arm "knee gate + foot placement" (issue 36): both controller changes together.
include: arm_foot_placement.yaml
controller:
  gates:
    - {target: vasti, dof: knee_angle, above: -0.175}
