controller:
  symmetric: true
  auto_std_factor: 0.02
  auto_std_minimum: 0.01
  stance_load_threshold: ~0.2<0.001,1>
  reflexes:
  - states: all
    target: tib_ant
    delay: 0.035
    KL: ~0.78<0,10>
    L0: ~0.52<0.5,2>
    KF: ~0.67<-10,10>
  - states: all
    target: soleus
    delay: 0.035
    KL: ~0.5<0,10>
    L0: ~0.84<0.5,2>
    KF: ~0.89<-10,10>
  - states: all
    target: gastroc
    delay: 0.035
    KL: ~0.63<0,10>
    L0: ~0.84<0.5,2>
    KF: ~0.83<-10,10>
  - states: all
    target: tib_ant
    source: soleus
    delay: 0.035
    KL: ~-0.11<-10,0>
    KF: ~-1.0<-2,0>
  - states: all
    target: tib_ant
    source: gastroc
    delay: 0.035
    KL: ~-0.09<-10,0>
    KF: ~-0.64<-2,0>
  - states: all
    target: soleus
    source: tib_ant
    delay: 0.035
    KF: ~-0.59<-2,0>
  - states: all
    target: gastroc
    source: tib_ant
    delay: 0.035
    KF: ~-0.65<-2,0>
  - states: stance
    target: vasti
    delay: 0.02
    KL: ~1.46<0,4>
    L0: ~0.5<0,2>
    KV: ~0.05<0,2>
    KF: ~0.92<0,4>
    allow_neg_V: true
  - states: stance
    target: vasti
    source: bifemsh
    delay: 0.02
    KL: ~-0.85<-2,0>
    L0: ~0.97<0,2>
    KV: ~-0.1<-2,0>
    allow_neg_V: false
    allow_neg_L: false
  - states: stance
    target: iliopsoas
    delay: 0.01
    KL: ~2.05<0,4>
    L0: ~0.86<0,2>
  - states: stance
    target: rect_fem
    delay: 0.015
    KL: ~0.5<0,4>
    L0: ~0.94<0,2>
  - states: stance
    target: hamstrings
    delay: 0.015
    KL: ~1<0,4>
    L0: ~0.82<0,2>
    KV: ~0.21<0,2>
    allow_neg_V: true
  - states: stance
    target: hamstrings
    source: gastroc
    delay: 0.02
    KF: ~0.2<0,4>
    F0: ~0.15<0,0.5>
    allow_neg_F: false
  - states: stance
    target: bifemsh
    delay: 0.02
    KL: ~1.05<0,4>
    L0: ~1.10<0,2>
    KV: ~0.07<0,2>
    allow_neg_V: true
  - states: stance
    target: bifemsh
    source: gastroc
    delay: 0.02
    KF: ~0.74<0,4>
    F0: ~0.15<0,0.5>
    allow_neg_F: false
  - states: stance
    target: glut_max
    delay: 0.01
    KL: ~0.22<0,4>
    L0: ~0.85<0,2>
  - states: stance
    type: dof
    target: hamstrings
    source: pelvis_tilt
    delay: 0.05
    KP: ~0.87<-10,10>
    P0: -0.105
  - states: stance
    type: dof
    target: rect_fem
    source: pelvis_tilt
    delay: 0.05
    KP: ~-1.49<-10,10>
    P0: -0.105
  - states: stance
    target: glut_med
    delay: 0.01
    KL: ~1.7<0,2>
    L0: ~0.54<0,2>
    KV: ~0.4<0,2>
    allow_neg_V: true
  - states: stance
    target: add_mag
    delay: 0.01
    KL: ~1.3<0,2>
    L0: ~0.7<0,2>
    KV: ~0.2<0,2>
    allow_neg_V: true
  - states: stance
    type: dof
    target: glut_med
    source: pelvis_list
    mirror_left: true
    delay: 0.05
    KP: ~1.09<0,5>
    KV: ~0.05<0,1>
  - states: stance
    type: dof
    target: add_mag
    source: pelvis_list
    mirror_left: true
    delay: 0.05
    KP: ~-0.5<-5,0>
    KV: ~-0.01<-1,0>
  - states: swing
    target: iliopsoas
    delay: 0.01
    KL: ~1.05<0,10>
    L0: ~0.67<0,2>
  - states: swing
    target: rect_fem
    delay: 0.015
    KL: ~0.51<0,10>
    L0: ~1.89<0,2>
  - states: swing
    type: dof
    target: iliopsoas
    source: pelvis_tilt
    delay: 0.05
    KP: ~0.45<0,10>
    P0: -0.105
  - states: swing
    target: iliopsoas
    source: hamstrings
    delay: 0.015
    KL: ~-2.58<-10,10>
    L0: ~0.72<0,2>
  - states: swing
    target: hamstrings
    delay: 0.015
    KL: ~0.72<-10,10>
    L0: ~1.17<0,2>
    KV: ~0.02<0,2>
    allow_neg_V: true
  - states: swing
    target: bifemsh
    delay: 0.02
    KF: ~0.1<0,4>
  - states: swing
    target: glut_max
    delay: 0.01
    KL: ~1<-10,10>
    L0: ~1<0,2>
  - states: swing
    type: body
    target: glut_med
    source: femur_o
    axis: x
    delay: 0.05
    KP: ~0.4<-3,3>
    KV: ~0.2<-1,1>
    C0: -0.04~0.01<-1,1>
  - states: swing
    type: body
    target: add_mag
    source: femur_o
    axis: x
    delay: 0.05
    KP: ~-0.6<-3,3>
    KV: ~-0.25<-1,1>
    C0: -0.02~0.01<-1,1>
  trunk:
  - type: body
    target: lumbar_extension
    source: torso
    axis: z
    delay: 0.005
    KP: 150~7.5<0,500>
    KV: 20~1<0,50>
    P0: -0.11~0.01<-0.5,0.5>
  - type: body
    target: lumbar_bending
    source: torso
    axis: x
    delay: 0.005
    KP: 150~7.5<0,500>
    KV: 20~1<0,50>
    P0: 0
  - type: body
    target: lumbar_rotation
    source: torso
    axis: y
    delay: 0.005
    KP: 150~7.5<0,500>
    KV: 30~1.5<0,50>
    P0: 0
  - type: dof
    target: lumbar_bending
    source: pelvis_list
    delay: 0.005
    KP: 70
    KV: 0~5<-50,50>
  extra_reflexes:
  - states: stance
    type: dof
    target: glut_med
    source: hip_adduction
    delay: 0.01
    KP: -0.3
    P0: 0.11
    KV: 0~0.3<-2,2>
  - states: stance
    type: dof
    target: add_mag
    source: hip_adduction
    delay: 0.01
    KP: 0.3
    P0: 0.11
    KV: 0~0.3<-2,2>
  - states:
    - Liftoff
    type: dof
    target: glut_med
    source: pelvis_list
    mirror_left: true
    delay: 0.05
    KP: 0~1<-5,5>
    KV: 0~0.1<-1,1>
  - states:
    - Liftoff
    type: dof
    target: add_mag
    source: pelvis_list
    mirror_left: true
    delay: 0.05
    KP: 0~1<-5,5>
    KV: 0~0.1<-1,1>
  - states:
    - EarlyStance
    type: dof
    target: glut_med
    source: pelvis_list
    mirror_left: true
    delay: 0.05
    KP: 0~1<-5,5>
    KV: 0~0.1<-1,1>
  - states:
    - EarlyStance
    type: dof
    target: add_mag
    source: pelvis_list
    mirror_left: true
    delay: 0.05
    KP: 0~1<-5,5>
    KV: 0~0.1<-1,1>
  - states:
    - Liftoff
    target: bifemsh
    delay: 0.01
    C0: 0~1<-0.5,1>
  - states:
    - Liftoff
    target: gastroc
    delay: 0.01
    C0: 0~1<-0.5,1>
  - states: stance
    type: com
    target: glut_med
    axis: z
    delay: 0.05
    KV: 0~1.5<-5,5>
  - states: stance
    type: com
    target: add_mag
    axis: z
    delay: 0.05
    KV: 0~1.5<-5,5>
  gates:
  - target: vasti
    dof: knee_angle
    above: -0.175
model:
  knee_limit_deg: 5.0
  name: h1922
  slack_speed: 0.12
simulation:
  duration: 20.0
  control_rate: 200.0
  record_rate: 200.0
  fall_fraction: 0.85
  initial_load: 1.0
initial_state:
  positions:
    pelvis_tilt: -0.120951
    pelvis_list: 0.0561996
    pelvis_rotation: 0.01309
    pelvis_tx: 0
    pelvis_ty: 0.94
    pelvis_tz: 0
    hip_flexion_r: 0.335278
    hip_adduction_r: 0.0509636
    hip_rotation_r: 0.169821
    knee_angle_r: -0.277856
    ankle_angle_r: 0.174533
    hip_flexion_l: 0.182387
    hip_adduction_l: 0.0509636
    hip_rotation_l: -0.138056
    knee_angle_l: -1.08577
    ankle_angle_l: -0.402298
    lumbar_extension: 0.0657989
    lumbar_bending: -0.0204204
    lumbar_rotation: -0.097913
  velocities:
    pelvis_tilt: -0.0872665
    pelvis_tx: 1.08
    pelvis_ty: 0.15
    hip_flexion_r: -1.36136
    knee_angle_r: 0.261799
    ankle_angle_r: 0.837758
    hip_flexion_l: 3.35103
    knee_angle_l: -3.15905
    ankle_angle_l: 1.27409
  offset: 0~0.01<-0.5,0.5>
objective:
  weights:
    CoT: 1.0
    MusAct: 1.5
    HeadStab: 1.5
    FGImpact: 1.0
  speed_window: 5.0
  draws: 3
  noise:
    motor: 0.01
    quiet: true
    reseed: generation
    seed: 23
    validate: 10
optimizer:
  seeds: 1
  generations: 80
  sigma: 0.03
  stop_window: 1000
  min_progress: 1.0e-05
  checkpoint_every: 5
  init_file: ../../fine_hold012c/01_hold012c/best.par
  init_use_best: true
evaluation: {}
