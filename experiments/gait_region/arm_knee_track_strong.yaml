# Arm "knee tracked hard, then the optimum" (issue 36; not the protocol: from the shipped
# gait). knee_track kept the stance knee on its spring (2.5 deg at 25-45 %) with ExpTrack 4
# on the knee alone at sigma 0.03; here the weight is 20 and sigma 0.1 in the tracking stage:
# can the knee be forced off its spring from this gait at all? Then the optimum alone at
# sigma 0.03. 50 + 50 generations: the protocol's 1,700 evaluations.
include: arm_knee_track.yaml
stages:
  - name: track
    generations: 50
    set:
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 20.0}
      evaluation.exptrack_r_weight: 2.0
      optimizer.sigma: 0.1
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
      optimizer.sigma: 0.03
      evaluation.exclude: []
