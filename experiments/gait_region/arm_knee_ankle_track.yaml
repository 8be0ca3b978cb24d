# Arm "knee and ankle tracked, then the optimum" (issue 36; not the protocol: from the
# shipped gait). knee_track with the ankle angle tracked too: the gaits whose knee flexes
# in mid-stance carry the shank further forward (a more dorsiflexed ankle at 25-35 % of the
# cycle, "The mid-stance knee" in docs/gait-region.md), so the knee may need the shank.
include: arm_knee_track.yaml
stages:
  - name: track
    generations: 50
    set:
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 4.0}
      evaluation.exptrack_r_weight: 2.0
      evaluation.exclude: [hip_flexion, hip_adduction, hip_rotation,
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
