# Arm "pelvis anneal" (issue 36's search that leaves the robust gait): from the robust gait,
# tracking of the pelvis alone as a curriculum's assistance. Stage 1 adds ExpTrack (weight
# 4, with the shape term exptrack_r_weight 2) to the study's optimum, scored on pelvic tilt,
# obliquity and hip adduction only (evaluation.exclude: the other 16 variables); stage 2 is
# the optimum alone with every variable scored, as the issue's shipped gait must end.
# 50 + 50 generations: the protocol's 1,700 evaluations.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
stages:
  - name: track
    generations: 50
    set:
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 4.0}
      evaluation.exptrack_r_weight: 2.0
      evaluation.exclude: [hip_flexion, hip_rotation, knee_flexion, ankle_dorsiflexion,
                           grf_vertical, grf_ap, grf_ml, hip_flexion_moment,
                           hip_adduction_moment, hip_rotation_moment, knee_flexion_moment,
                           ankle_dorsiflexion_moment, hip_power, knee_power, ankle_power,
                           pelvis_rotation]
  - name: optimum
    generations: 50
    set:
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0}
      evaluation.exptrack_r_weight: 0.0
      evaluation.exclude: []
