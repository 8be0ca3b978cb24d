# h1922_gait_robust.yaml's curriculum with foot placement on the body's centre of mass added
# to SCONE's controller (type: com, README.md "Controller and scenario files"). In swing:
#   sideways  glut_med and add_mag answer the COM's position relative to the stance foot
#             (KP, about P0) and its velocity (KV);
#   forwards  iliopsoas and glut_max answer the COM's forward velocity (KV, about V0), the
#             speed regulation of SIMBICON-like walkers.
# The 93 SCONE parameters keep their names and order; the ten new ones follow them, their
# gains starting at 0, so the initial mean is SCONE's controller exactly (CMA-ES then samples
# all 103 around it).
# Why: the walks of the refinements in README.md lose about 0.05 m/s per second and then fall sideways
# after the pelvis yaws +-20 deg per stride. SCONE's swing-hip terms see the stance femur's
# roll, which follows where the body is only through the leg's angle, and nothing sets the
# step length from the speed.
include: ../../scenarios/h1922_gait_robust.yaml
optimizer: {init_file: ../../scenarios/init/H1922GaitRS2Hfd5.par}  # relative to this file
controller:
  extra_reflexes:
    - {states: swing, type: com, target: glut_med, axis: z, delay: 0.05, KP: "0~0.1<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~0.1<-5,5>"}
    - {states: swing, type: com, target: add_mag, axis: z, delay: 0.05, KP: "0~0.1<-5,5>", P0: "0.08~0.01<-0.3,0.3>", KV: "0~0.1<-5,5>"}
    - {states: swing, type: com, target: iliopsoas, axis: x, delay: 0.05, KV: "0~0.1<-5,5>", V0: "1.0~0.05<0,2>"}
    - {states: swing, type: com, target: glut_max, axis: x, delay: 0.05, KV: "0~0.1<-5,5>", V0: "1.0~0.05<0,2>"}
