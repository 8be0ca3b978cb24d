# Arm "placement, tracked" (issue 36): arm_exptrack_anneal.yaml's curriculum (ExpTrack 4 with
# the shape term 2 on every variable for 50 generations, then the optimum alone for 50) from
# the foot_placement_wide arm's gait at sigma 0.1, where the region that walks is wider
# (arm_placement_sigma.yaml). Its first stage bounds what tracking reaches from there.
include: arm_placement_sigma.yaml
evaluation: {exptrack_r_weight: 2.0}
stages:
  - {name: track, generations: 50, set: {objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0, ExpTrack: 4.0}}}
  - {name: optimum, generations: 50, set: {objective.weights: {CoT: 1.0, MusAct: 1.5, HeadStab: 1.5, FGImpact: 1.0}, evaluation.exptrack_r_weight: 0.0}}
