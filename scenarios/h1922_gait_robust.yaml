# A robust walk from SCONE's published parameters: h1922_gait.yaml's curriculum, with the
# horizon and the noise of a robust gait built in from the 10 s stage on, instead of added to a
# finished 10 s walk (the attempts in experiments/robust_refinement/README.md refined such walks, and
# every one stayed as fragile as its start). The speed floor (the study's 0.75 m/s) applies
# to the last 5 s walked, so a walk cannot pass on its fast start and then coast down.
#   short4s   4 s, no noise: a first walk (as h1922_gait.yaml)
#   walk10s   10 s, 2 new draws of 1 % motor noise per generation
#   long20    20 s, the same noise
#   long30    30 s, 3 draws; the final best.par is the better of the best candidate and the
#             CMA-ES mean on 10 fresh draws (objective.noise.validate)
include: h1922_gait.yaml
objective: {speed_window: 5.0}
stages:
  - {name: short4s, generations: 60, set: {simulation.duration: 4.0, optimizer.stop_window: 40}}
  - name: walk10s
    generations: 400
    set:
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation}
      optimizer.stop_window: 1000   # a reseeded best is the luckiest generation's
  - name: long20
    generations: 400
    set:
      simulation.duration: 20.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 0, reseed: generation}
      optimizer.stop_window: 1000   # a reseeded best is the luckiest generation's
  - name: long30
    generations: 400
    set:
      simulation.duration: 30.0
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
