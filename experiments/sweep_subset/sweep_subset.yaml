# An affordable subset of sweep_weights.yaml for a 2-core machine (about 10 minutes): the
# four single criteria, the seven CoT-based forms at one weight (1.5) and ExpTrack, with
# 2 seeds, 16 generations and 4 s simulations, all 12 runs in one shared batch.
# It starts from a 3 s walking solution (the best of a 120-generation run from
# scenarios/init/H1922GaitRS2Hfd5.par, which alone falls after 1.4 s), kept beside the
# results. With 4 s of gait the score averages one cycle after one skipped one (the study:
# 5 after 2, of 10 s).
#   gaitopt sweep weights --config experiments/sweep_subset/sweep_subset.yaml --out runs/sweep_subset
scenario: ../../scenarios/h1922_rigid.yaml         # rigid tendons, as its 3 s init solution
criteria: [MusAct, HeadStab, FGImpact]
weights: [1.5]                    # CoT1+MusAct1.5, ..., CoT1+MusAct1.5+HeadStab1.5+FGImpact1.5
single_criteria: true
exptrack: true
max_parallel_runs: 12
set:
  optimizer.init_file: ../../results/sweep_subset/init/stage1_3s_best.par
  optimizer.init_use_best: true
  optimizer.seeds: 2
  optimizer.generations: 16
  optimizer.checkpoint_every: 2
  controller.auto_std_factor: 0.03
  simulation.duration: 4.0
  simulation.record_rate: 100.0    # keeps each trajectory.npz under 1 MB
  evaluation.skip_cycles: 1
  evaluation.average_cycles: 1
