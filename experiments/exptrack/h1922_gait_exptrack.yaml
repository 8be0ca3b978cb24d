# The study's ExpTrack objective, its upper bound (r 0.77, RMSE/SD 1.36 in Hyfydy), on this
# framework: h1922_gait.yaml's three stages from SCONE's parameters, with ExpTrack alone
# (weight 10; CoT, MusAct, HeadStab and FGImpact at 0) tracking shapes too
# (evaluation.exptrack_r_weight: 2, as h1922_gait_track_r.yaml). No noise, 10 s: a measure of
# how close the model and controller can come to the reference curves from SCONE's
# solution, not a robust or predictive gait.
#   gaitopt run experiments/exptrack/h1922_gait_exptrack.yaml
include: ../../scenarios/h1922_gait.yaml
optimizer: {init_file: ../../scenarios/init/H1922GaitRS2Hfd5.par}  # relative to this file
objective:
  weights: {CoT: 0.0, MusAct: 0.0, HeadStab: 0.0, FGImpact: 0.0, ExpTrack: 10.0}
evaluation: {exptrack_r_weight: 2.0}
