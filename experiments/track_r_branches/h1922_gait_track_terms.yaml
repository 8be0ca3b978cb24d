# The tracking-assisted gait (h1922_gait_track.yaml) with two new controller terms, for the
# two places where its r is lost (results/h1922_gait_track/README.md):
#   - a stance knee-angle reflex on the vasti, KP (P0 - knee_angle): with KP > 0 it inhibits
#     the vasti when the knee is straighter than P0 (knee_angle is negative in flexion), so
#     the knee need not snap straight after loading;
#   - a constant stance excitation (C0) of glut_med and of add_mag, which shifts the level
#     at which the stance pelvis-list reflexes hold the pelvis (their P0 is 0, level).
# Every new gain starts at 0, so the first candidate mean is the tracking-assisted gait.
#   gaitopt run experiments/track_r_branches/h1922_gait_track_terms.yaml
include: ../../scenarios/h1922_gait_track.yaml
controller:
  extra_reflexes:
    - {states: stance, type: dof, target: vasti, source: knee_angle, delay: 0.02, scope: knee_target,
       KP: "0~0.1<-5,5>", P0: "-0.2~0.02<-0.6,0>"}
    - {states: stance, target: glut_med, delay: 0.05, scope: list_offset, C0: "0~0.01<-0.3,0.3>"}
    - {states: stance, target: add_mag, delay: 0.05, scope: list_offset, C0: "0~0.01<-0.3,0.3>"}
optimizer:
  init_file: ../../results/h1922_gait_track/best.par
  init_use_best: true
stages:
  - name: terms30
    generations: 300
    set:
      simulation.duration: 30.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
      optimizer.stop_window: 1000   # a reseeded best is the luckiest generation's
      optimizer.sigma: 0.2
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 8.0}
