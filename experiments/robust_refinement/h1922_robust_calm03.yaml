# Robust walking on the default physics, eighth attempt: the compliant curriculum's walk
# (init/compliant_03_wide.par) at a 30 s horizon without noise. Unlike its
# noise-trained descendants, which coast down from the initial 1.08 m/s, 03_wide settles:
# 1.03, 0.84, 0.80, 0.81, 0.82 m/s in successive 2 s windows (a speed probe, README.md), and falls sideways at 10.25 s after drifting 1.09 m to the side. So here its
# own speed is kept as the floor (0.8 m/s over the last 5 s walked) and only the fall
# penalty of a 30 s horizon pushes: the lateral drift is what has to go. Stage 2 adds
# 3 new draws of 1 % motor noise per generation.
include: h1922_robust_steady.yaml
objective: {min_speed: 0.8, speed_window: 5.0}
optimizer:
  init_file: init/compliant_03_wide.par
  sigma: 0.15
stages:
  - {name: calm30, generations: 400}
  - name: noisy30
    generations: 300
    set:
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
