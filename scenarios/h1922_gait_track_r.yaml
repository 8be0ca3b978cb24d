# The tracking-assisted gait (h1922_gait_track.yaml) with ExpTrack tracking the curves'
# shapes as well as their amplitudes: evaluation.exptrack_r_weight adds 2 (1 - overall r)
# to ExpTrack's mean RMSE/SD, r being the overall r of the report (docs/evaluation.md).
# The study's ExpTrack is RMSE/SD alone; this one aims at both of issue #12's fidelity bars.
# It also has the two controller terms of h1922_gait_track_terms.yaml, with wider initial
# spreads (there, 54 generations left them near 0):
#   - a stance knee-angle reflex on the vasti, KP (P0 - knee_angle);
#   - constant stance excitations (C0) of glut_med and add_mag.
# Every new gain starts at 0, so the first candidate mean is the tracking-assisted gait.
#   gaitopt run scenarios/h1922_gait_track_r.yaml
include: h1922_gait_track.yaml
controller:
  extra_reflexes:
    - {states: stance, type: dof, target: vasti, source: knee_angle, delay: 0.02, scope: knee_target,
       KP: "0~0.5<-5,5>", P0: "-0.2~0.05<-0.6,0>"}
    - {states: stance, target: glut_med, delay: 0.05, scope: list_offset, C0: "0~0.05<-0.3,0.3>"}
    - {states: stance, target: add_mag, delay: 0.05, scope: list_offset, C0: "0~0.05<-0.3,0.3>"}
evaluation: {exptrack_r_weight: 2.0}
optimizer:
  init_file: ../results/h1922_gait_track/best.par
  init_use_best: true
stages:
  - name: shape30
    generations: 180
    set:
      simulation.duration: 30.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
      optimizer.stop_window: 1000   # a reseeded best is the luckiest generation's
      optimizer.sigma: 0.2
      objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 8.0}
