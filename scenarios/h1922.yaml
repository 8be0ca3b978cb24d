# H1922 3D gait: SCONE's "Gait3D - H1922" scenario on gaitopt's MuJoCo model.
include: includes/h1922_rs2_reflexes.yaml
model: h1922            # the built-in model (models/h1922.xml: compliant tendons, Hunt-Crossley-
                        # fitted contact; docs/physics.md), or a path to an MJCF
simulation:
  duration: 10.0        # s
  control_rate: 200.0   # Hz (SCONE's fixed_control_step_size 0.005)
  record_rate: 200.0    # Hz
  fall_fraction: 0.85   # fallen when COM height < 0.85 x initial (Gait10)
  initial_load: 1.0     # start with the feet carrying 1 body weight
initial_state:          # SCONE InitStateH1922Gait10 (rad, m, rad/s, m/s)
  positions: {pelvis_tilt: -0.120951, pelvis_list: 0.0561996, pelvis_rotation: 0.01309,
              pelvis_tx: 0, pelvis_ty: 0.94, pelvis_tz: 0,
              hip_flexion_r: 0.335278, hip_adduction_r: 0.0509636, hip_rotation_r: 0.169821,
              knee_angle_r: -0.277856, ankle_angle_r: 0.174533,
              hip_flexion_l: 0.182387, hip_adduction_l: 0.0509636, hip_rotation_l: -0.138056,
              knee_angle_l: -1.08577, ankle_angle_l: -0.402298,
              lumbar_extension: 0.0657989, lumbar_bending: -0.0204204, lumbar_rotation: -0.097913}
  velocities: {pelvis_tilt: -0.0872665, pelvis_tx: 1.08, pelvis_ty: 0.15,
               hip_flexion_r: -1.36136, knee_angle_r: 0.261799, ankle_angle_r: 0.837758,
               hip_flexion_l: 3.35103, knee_angle_l: -3.15905, ankle_angle_l: 1.27409}
  offset: "0~0.01<-0.5,0.5>"   # '<dof>.offset' for every DOF except the pelvis translations
objective:              # the study's best physiological combination
  weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0}
optimizer:
  seeds: 30
  generations: 2000
  sigma: 1.0
  stop_window: 500
  min_progress: 1.0e-5
  checkpoint_every: 10
evaluation: {}
