scenario: ../../scenarios/h1922_predictive_knee.yaml
overrides:
- optimizer.seeds=1
- optimizer.generations=100
- optimizer.checkpoint_every=5
base: CoT
base_weight: 1.0
criteria:
- MusAct
- HeadStab
- FGImpact
weights:
- 0.1
- 0.25
- 1.0
- 1.5
- 5.0
single_criteria: true
exptrack: true
grid_up_to: 1
weightings:
- MusAct: 1.5
  HeadStab: 1.5
- MusAct: 1.5
  FGImpact: 1.0
- HeadStab: 1.5
  FGImpact: 1.0
- MusAct: 1.5
  HeadStab: 1.5
  FGImpact: 1.0
- MusAct: 1.0
  HeadStab: 1.0
- MusAct: 1.0
  FGImpact: 1.0
- HeadStab: 1.0
  FGImpact: 1.0
- MusAct: 1.0
  HeadStab: 1.0
  FGImpact: 1.0
max_parallel_runs: 4
runs:
- CoT1
- MusAct1
- HeadStab1
- FGImpact1
- CoT1+MusAct0.1
- CoT1+MusAct0.25
- CoT1+MusAct1
- CoT1+MusAct1.5
- CoT1+MusAct5
- CoT1+HeadStab0.1
- CoT1+HeadStab0.25
- CoT1+HeadStab1
- CoT1+HeadStab1.5
- CoT1+HeadStab5
- CoT1+FGImpact0.1
- CoT1+FGImpact0.25
- CoT1+FGImpact1
- CoT1+FGImpact1.5
- CoT1+FGImpact5
- ExpTrack1
- CoT1+MusAct1.5+HeadStab1.5
- CoT1+MusAct1.5+FGImpact1
- CoT1+HeadStab1.5+FGImpact1
- CoT1+MusAct1.5+HeadStab1.5+FGImpact1
- CoT1+MusAct1+HeadStab1
- CoT1+MusAct1+FGImpact1
- CoT1+HeadStab1+FGImpact1
- CoT1+MusAct1+HeadStab1+FGImpact1
