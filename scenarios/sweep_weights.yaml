# The study's objective-function search (scone-h1922-3d-verification, sections 2.4, 3.1-3.2):
# the four single criteria, every "CoT + additional criteria" form with each added weight
# from the set below (3 x 5 + 3 x 25 + 125 = 215 CoT-based runs), and ExpTrack: 220 runs.
#   gaitopt sweep weights --config scenarios/sweep_weights.yaml --out runs/sweeps/sweep_weights
scenario: h1922.yaml         # relative to this file; a SCENARIO argument replaces it
base: CoT                         # in every combination, at base_weight
base_weight: 1.0
criteria: [MusAct, HeadStab, FGImpact]   # added to the base
weights: [0.1, 0.25, 1, 1.5, 5]   # the weight set of each added criterion
single_criteria: true             # CoT, MusAct, HeadStab, FGImpact alone (weight 1)
exptrack: true                    # ExpTrack alone: the tracking upper bound
max_parallel_runs: 4              # runs whose candidates share one simulation batch
set:                              # dotted scenario overrides for every run (paths: this file)
  optimizer.init_file: init/H1922GaitRS2Hfd5.par
  optimizer.seeds: 30
  optimizer.generations: 2000
