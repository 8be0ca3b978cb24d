# Arm "trunk roll" (issue 36): Song & Geyer's (2015) stance abduction, a PD on the trunk's
# roll, on the stance glut_med and add_mag (`body` reflexes on the torso about x, mirrored for
# the left leg; gains from 0, prior SD 1.5), beside foot_placement_wide's swing law. From
# exptrack_noise's gait after its 0.7 % stage, the same 1 % robust stage as that arm's last
# (30 generations of 20 s walks, 2 new draws of 1 % motor noise each, the speed judged on the
# last 5 s, the final choice on 10 fresh draws): the one difference from exptrack_noise's
# robust20 is the stance law.
include: arm_foot_placement_wide.yaml
controller:
  extra_reflexes:   # foot_placement_wide's law (a list replaces the included one), then the new
    - {states: swing, type: com, target: glut_med, axis: z, delay: 0.05, KP: "0~1.5<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~1.5<-5,5>"}
    - {states: swing, type: com, target: add_mag, axis: z, delay: 0.05, KP: "0~1.5<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~1.5<-5,5>"}
    - {states: stance, type: body, target: glut_med, source: torso, axis: x, delay: 0.05, KP: "0~1.5<-5,5>", KV: "0~1.5<-5,5>"}
    - {states: stance, type: body, target: add_mag, source: torso, axis: x, delay: 0.05, KP: "0~1.5<-5,5>", KV: "0~1.5<-5,5>"}
optimizer:
  # its 4 stance-law gains are not in the file and start at their means, 0
  init_file: ../../results/gait_region/exptrack_noise/02_noise07/best.par   # from this file
  generations: 30
  stop_window: 1000   # a reseeded best is the luckiest generation's
simulation: {duration: 20.0}
objective:
  draws: 2
  speed_window: 5.0
  noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
