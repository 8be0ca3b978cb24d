# The walking curriculum of results/h1922_gait/curriculum.sh as one command:
#   gaitopt run scenarios/h1922_curriculum.yaml
# From SCONE's published parameters (H1922GaitRS2Hfd5.par) through the stages that led to the
# shipped stage-9 gait (1-4, 8, 9 of curriculum.sh; 5-7 were dead ends). Each stage restarts
# CMA-ES from the previous stage's best (docs/robustness.md, "Stages"). The hand-run chain took about 3 h on
# this machine; this staged form has not been rerun end to end yet (the chain is chaotic, so a
# rerun finds a different gait).
include: h1922_rigid.yaml   # rigid tendons, as the shipped stage-9 gait
controller: {auto_std_factor: 0.03}
optimizer:
  seeds: 6
  init_file: init/H1922GaitRS2Hfd5.par
  stop_window: 150
stages:
  - {name: short4s, generations: 60, set: {simulation.duration: 4.0, optimizer.stop_window: 40}}
  - {name: walk10s, generations: 600}
  - {name: wide, generations: 271, set: {optimizer.sigma: 0.33}}
  - {name: wide2, generations: 600, set: {optimizer.sigma: 0.33}}
  - name: yawgain         # criteria at 0.1 x the study's weights: the fall penalty leads
    generations: 423
    set:
      optimizer.sigma: 0.33
      objective.weights: {CoT: 0.1, MusAct: 0.15, HeadStab: 0.15, FGImpact: 0.1}
      controller.trunk[2].KP: 150~7.5<0,1000>
      controller.trunk[2].KV: 30~1.5<0,200>
  - {name: study, generations: 309, set: {optimizer.sigma: 0.1}}
