# Arm "the knee gate and the study's knee limit, the knee tracked" (issue 36; not the
# protocol): gate_limit's gait (knee 5.9 deg at 25-45 %, its loading peak 27 deg at 7 %)
# through knee_track's curriculum, which took the shipped gait's loading peak from 26 to 25
# deg: ExpTrack 4 on the knee angle alone (50 generations), then the optimum alone (50); the
# gate and the 5 deg limit held. 1,700 evaluations.
include: arm_knee_track.yaml
model: {name: h1922, knee_limit_deg: 5.0}
controller:
  gates:
    - {target: vasti, dof: knee_angle, above: -0.175}
optimizer:
  init_file: ../../results/gait_region/gate_limit/03_knee5/best.par   # from this file
