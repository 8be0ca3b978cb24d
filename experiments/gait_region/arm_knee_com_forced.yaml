# Arm "the knee gait, the stance law on the lateral COM velocity forced" (issue 36; not the
# protocol): on the shipped knee gait, un-re-optimised, a `com` reflex in stance on glut_med
# (KV on the body COM's sideways velocity, mirrored for the left leg; SIMBICON's c_v v, Yin et
# al. 2007; Song & Geyer 2015) moves the roll's phase: obliquity r from -0.37 to -0.27 at KV
# 0.2, -0.20 at 0.3 and +0.11 at 0.5, hip adduction r to +0.70 and overall r to 0.694 at 0.5
# (10 s walks without noise), but the gait falls at 0.4 and 0.6. The gain fixed and raised
# from 0.1 to 0.5 in steps of 0.1, each re-optimised for 20 generations under fine_hold012c's
# noisy 20 s walks (3 draws per generation, draw 0 without noise, a twenty-fourth noise seed,
# each stage ending on 10 fresh draws); slack_speed 0.12, the gate and the 5 deg limit held;
# 5,100 walks.
include: arm_fine_hold012.yaml
optimizer:
  init_file: ../../results/gait_region/fine_hold012c/01_hold012c/best.par   # from this file
controller:
  extra_reflexes:   # includes/h1922_double_support.yaml's (a list replaces the included one), then the law
    - {states: stance, type: dof, target: glut_med, source: hip_adduction, delay: 0.01, KP: -0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: stance, type: dof, target: add_mag, source: hip_adduction, delay: 0.01, KP: 0.3, P0: 0.11, KV: "0~0.3<-2,2>"}
    - {states: [Liftoff], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: glut_med, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [EarlyStance], type: dof, target: add_mag, source: pelvis_list, mirror_left: true, delay: 0.05, KP: "0~1<-5,5>", KV: "0~0.1<-1,1>"}
    - {states: [Liftoff], target: bifemsh, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: [Liftoff], target: gastroc, delay: 0.01, C0: "0~1<-0.5,1>"}
    - {states: stance, type: com, target: glut_med, axis: z, delay: 0.05, KV: 0.1}   # the stages set KV
stages:
  - name: kv010
    generations: 20
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 24, reseed: generation, validate: 10, quiet: true}
      optimizer.stop_window: 1000
      "controller.extra_reflexes[8].KV": 0.1
  - {name: kv020, generations: 20, set: {<<: *noisy20, "controller.extra_reflexes[8].KV": 0.2}}
  - {name: kv030, generations: 20, set: {<<: *noisy20, "controller.extra_reflexes[8].KV": 0.3}}
  - {name: kv040, generations: 20, set: {<<: *noisy20, "controller.extra_reflexes[8].KV": 0.4}}
  - {name: kv050, generations: 20, set: {<<: *noisy20, "controller.extra_reflexes[8].KV": 0.5}}
