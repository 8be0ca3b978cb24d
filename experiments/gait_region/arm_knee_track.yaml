# Arm "knee tracked, then the optimum" (issue 36; not the protocol: from the shipped gait).
# track_bound tracked all 19 variables at ExpTrack 4 and its stance knee stayed on the limit
# spring (2.5 deg at 25-45 %): the knee was 1/19 of the term. Here stage 1 tracks the knee
# angle alone (ExpTrack 4, shape term 2) on top of the study's optimum, from
# results/h1922_predictive_ds at sigma 0.03; stage 2 is the optimum alone with every variable
# scored. 50 + 50 generations: the protocol's 1,700 evaluations.
include: ../../scenarios/h1922_predictive_ds.yaml
optimizer:
  init_file: ../../results/h1922_predictive_ds/best.par   # paths resolve from this file
  seeds: 1
stages:
  - name: track
    generations: 50
    set:
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 4.0}
      evaluation.exptrack_r_weight: 2.0
      evaluation.exclude: [hip_flexion, hip_adduction, hip_rotation, ankle_dorsiflexion,
                           grf_vertical, grf_ap, grf_ml, hip_flexion_moment,
                           hip_adduction_moment, hip_rotation_moment, knee_flexion_moment,
                           ankle_dorsiflexion_moment, hip_power, knee_power, ankle_power,
                           pelvis_tilt, pelvis_list, pelvis_rotation]
  - name: optimum
    generations: 50
    set:
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0}
      evaluation.exptrack_r_weight: 0.0
      evaluation.exclude: []
