# Arm "the knee gait, a stance law on the lateral COM velocity" (issue 36; not the protocol):
# the shipped knee gait's roll leads the reference's by about a quarter cycle (pelvis list
# peaks at 91 % of the cycle, the reference's at 15 %), and no lever on the roll's mean moved
# its phase. A velocity term shifts the stance abductors' drive by a quarter cycle of the
# body's sway: SIMBICON's c_v v (Yin et al. 2007) and Song & Geyer's (2015) COM-velocity
# terms, as `com` reflexes in stance on glut_med and add_mag (KV on the body COM's sideways
# velocity, mirrored for the left leg; gains from 0, prior SD 1.5, as foot_placement_wide's),
# beside the shipped gait's laws. From its final choice under fine_hold012c's noisy 20 s walks
# (3 draws per generation, draw 0 without noise, a twenty-third noise seed, ending on 10
# fresh draws), 80 generations of the study's optimum; 4,080 walks.
include: arm_fine_hold012.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold012c/01_hold012c/best.par   # from this file
controller:
  extra_reflexes:   # includes/h1922_double_support.yaml's (a list replaces the included one), then the new
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: [Liftoff], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], target: bifemsh, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: [Liftoff], target: gastroc, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: stance, type: com, target: glut_med, axis: z, delay: 0.05, KV: "0~1.5<-5,5>"}
    - {states: stance, type: com, target: add_mag, axis: z, delay: 0.05, KV: "0~1.5<-5,5>"}
stages:
  - name: com080
    generations: 80
    set:
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 23, reseed: generation, validate: 10, quiet: true}
      optimizer.stop_window: 1000
