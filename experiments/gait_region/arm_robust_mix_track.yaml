# Arm "the robust knee gait on 0.16 of Hyfydy's activation law, the knee tracked under noise"
# (issue 36; not the protocol): robust_mix2's 0.16 stage (a loading peak of 25.0 deg at 7 %)
# through knee_track's curriculum under noise: ExpTrack 4 on the knee angle alone (40
# generations), then the study's optimum alone (100), each of 20 s walks under 2 new draws of
# 1 % motor noise per generation (a seventh noise seed) ending on 10 fresh ones; the share,
# the gate and the 5 deg limit held; 2,380 evaluations.
include: arm_robust_mix_long.yaml
stages:
  - name: track
    generations: 40
    set: &noisy20
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 6, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 4.0}
      evaluation.exptrack_r_weight: 2.0
      evaluation.exclude: [hip_flexion, hip_adduction, hip_rotation, ankle_dorsiflexion,
                           grf_vertical, grf_ap, grf_ml, hip_flexion_moment,
                           hip_adduction_moment, hip_rotation_moment, knee_flexion_moment,
                           ankle_dorsiflexion_moment, hip_power, knee_power, ankle_power,
                           pelvis_tilt, pelvis_list, pelvis_rotation]
  - name: optimum
    generations: 100
    set:
      <<: *noisy20
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0}
      evaluation.exptrack_r_weight: 0.0
      evaluation.exclude: []
