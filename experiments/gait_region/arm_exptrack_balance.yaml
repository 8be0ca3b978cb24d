# Arm "exptrack, balance first" (issue 36; docs/gait-region.md, "What this leaves"): the
# flexed-knee start learns sideways balance before a wide search. Under 1 % motor noise
# the ExpTrack start falls in 8 of 8 draws of 10 s (median 6.5 s; the baseline arm's gait:
# 4 of 8), and 170 of its 186 one-parameter steps fall it. So:
#   balance  only foot_placement_wide's law is searched (its gains from 0, prior SD 1.5):
#            starts/exptrack_balance.par holds the start's other parameters at 0.001 x
#            their prior SD; 2 new draws of 1 % motor noise per generation, the final
#            choice on 10 fresh draws. 30 generations, 1,020 walks.
#   wide     every parameter at its prior SD, sigma 0.1, no noise: 40 generations, 680.
# The protocol's 1,700 walks of 10 s in all.
include: arm_foot_placement_wide.yaml
optimizer:
  init_file: starts/exptrack_balance.par   # paths resolve from this file
  init_std: par
  sigma: 0.05              # the law's steps 0.075 (foot_placement_wide's: 0.045)
stages:
  - name: balance
    generations: 30
    set:
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
  - name: wide
    generations: 40
    set: {optimizer.init_std: scenario, optimizer.sigma: 0.1, objective.draws: 1,
          objective.noise: {motor: 0.0}}
