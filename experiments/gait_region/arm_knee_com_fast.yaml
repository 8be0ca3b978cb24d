# Arm "the stance law on the lateral COM velocity, fast" (issue 36; not the protocol):
# knee_com_forced's law (a `com` reflex in stance on glut_med, KV on the body COM's sideways
# velocity) with a 10 ms delay, the stance hip's own (its slant law's), instead of 50 ms.
# Un-re-optimised on the shipped knee gait (com_law.py) KV 0.3 lifts obliquity r from -0.37
# to +0.36 in a walk without noise that falls at 8.8 s, with overall r 0.680 and the pelvis
# +0.6 deg in single stance, where at 50 ms it lifts it to -0.20; knee_com_forced's 0.3 gait
# lost 9 of 10 noise draws. The gain fixed at 0.1, 0.2 and 0.3, 20 generations each, then held at 0.3 for 40,
# every stage of fine_hold012c's noisy 20 s walks (3 draws per generation, draw 0 without
# noise, a twenty-fifth noise seed, each stage ending on 10 fresh draws); 5,100 walks.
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
    - {states: stance, type: com, target: glut_med, axis: z, delay: 0.01, KV: 0.1}   # the stages set KV
stages:
  - name: kv010
    generations: 20
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, slack_speed: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 25, reseed: generation, validate: 10, quiet: true}
      optimizer.stop_window: 1000
      "controller.extra_reflexes[8].KV": 0.1
  - {name: kv020, generations: 20, set: {<<: *noisy20, "controller.extra_reflexes[8].KV": 0.2}}
  - {name: kv030, generations: 20, set: {<<: *noisy20, "controller.extra_reflexes[8].KV": 0.3}}
  - {name: hold030, generations: 40, set: {<<: *noisy20, "controller.extra_reflexes[8].KV": 0.3}}
