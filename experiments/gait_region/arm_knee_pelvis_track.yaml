# Arm "the knee gait, its frontal plane tracked under noise" (issue 36; not the protocol):
# the shipped knee gait (fine_hold012c: both knee bars, both robustness bars, hip adduction
# r +0.31) keeps obliquity r at -0.37, its roll leading the reference's by about a quarter
# cycle. pelvis_anneal's curriculum from it, under fine_hold012c's noisy 20 s walks (3 draws
# per generation, draw 0 without noise, a twenty-first noise seed, each stage ending on 10
# fresh draws): ExpTrack 4 with its shape term 2 on pelvic obliquity and hip adduction alone
# on top of the study's optimum for 50 generations at sigma 0.05 (pelvis_anneal's 0.03 left
# the robust gait's pelvis as it was), then the optimum alone, every variable scored, for 30
# at sigma 0.03; slack_speed 0.12, the gate and the 5 deg limit held; 4,080 walks.
include: arm_fine_hold012.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold012c/01_hold012c/best.par   # from this file
stages:
  - name: track
    generations: 50
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 21, reseed: generation, validate: 10, quiet: true}
      optimizer.stop_window: 1000
      optimizer.sigma: 0.05
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 4.0}
      evaluation.exptrack_r_weight: 2.0
      evaluation.exclude: [hip_flexion, hip_rotation, knee_flexion, ankle_dorsiflexion,
                           grf_vertical, grf_ap, grf_ml, hip_flexion_moment,
                           hip_adduction_moment, hip_rotation_moment, knee_flexion_moment,
                           ankle_dorsiflexion_moment, hip_power, knee_power, ankle_power,
                           pelvis_tilt, pelvis_rotation]
  - name: optimum
    generations: 30
    set:
      <<: *noisy20
      optimizer.sigma: 0.03
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0}
      evaluation.exptrack_r_weight: 0.0
      evaluation.exclude: []
