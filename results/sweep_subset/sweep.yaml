scenario: ../../scenarios/h1922_rigid.yaml
overrides:
- optimizer.init_file=../results/sweep_subset/init/stage1_3s_best.par
- optimizer.init_use_best=true
- optimizer.seeds=2
- optimizer.generations=16
- optimizer.checkpoint_every=2
- controller.auto_std_factor=0.03
- simulation.duration=4.0
- simulation.record_rate=100.0
- evaluation.skip_cycles=1
- evaluation.average_cycles=1
base: CoT
base_weight: 1.0
criteria:
- MusAct
- HeadStab
- FGImpact
weights:
- 1.5
single_criteria: true
exptrack: true
grid_up_to: null
weightings: []
max_parallel_runs: 12
runs:
- CoT1
- MusAct1
- HeadStab1
- FGImpact1
- CoT1+MusAct1.5
- CoT1+HeadStab1.5
- CoT1+FGImpact1.5
- CoT1+MusAct1.5+HeadStab1.5
- CoT1+MusAct1.5+FGImpact1.5
- CoT1+HeadStab1.5+FGImpact1.5
- CoT1+MusAct1.5+HeadStab1.5+FGImpact1.5
- ExpTrack1
