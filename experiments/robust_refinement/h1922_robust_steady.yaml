# Robust walking on the default physics, seventh attempt: a steady walk. The noise-free
# walks of the earlier attempts never settle: they start at the initial state's 1.08 m/s
# and coast down (the fourth attempt's generation-305 mean: 1.09, 0.93, 0.89, ... 0.65 m/s
# in successive seconds, falling at 9.4 s; the sixth attempt's best at generation 60: down
# to 0.61 m/s, falling at 15.6 s). Their mean speed passes the 0.75 m/s floor on the fast
# start alone. Here the floor is 1.0 m/s (the study's gait: 1.01) and applies to the speed
# of the last 5 s walked (objective.speed_window), so only a walk that keeps its speed
# passes it. It starts from the sixth attempt's best at generation 60; stage 1 is noise-free
# at 30 s, stage 2 adds 3 new draws of 1 % motor noise per generation.
include: h1922_robust_long_calm.yaml
objective: {min_speed: 1.0, speed_window: 5.0}
optimizer:
  init_file: init/calm30_gen60_best.par
stages:
  - {name: steady30, generations: 400}
  - name: noisy30
    generations: 300
    set:
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
