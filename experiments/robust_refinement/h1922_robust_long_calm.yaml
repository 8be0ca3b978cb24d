# Robust walking on the default physics, sixth attempt: first the 30 s walk without noise,
# then the noise. The fourth attempt's generation-305 CMA-ES mean falls at 9.43 s without
# noise, and a copy with an initial offset changed by 1e-6 or 1e-4 rad falls within 0.06 s
# of it: the fall is the nominal walk's own slow sideways drift (lateral COM velocity
# swinging from +0.15 to -0.7 m/s over 9 s), not a perturbation grown large, and 1 % motor
# noise only spreads it (a median 9.21 s). So stage 1 optimises the 30 s walk without
# noise (one world per candidate: a third of the fifth attempt's cost per generation), and
# stage 2 adds 3 new draws of 1 % motor noise per generation, ending with the choice of the
# better of its best and its CMA-ES mean on 10 fresh draws (objective.noise.validate).
include: h1922_robust_long.yaml
objective:
  draws: 1
  noise: {motor: 0.0, reseed: never, validate: 0}
stages:
  - {name: calm30, generations: 400}
  - name: noisy30
    generations: 300
    set:
      objective.draws: 3
      objective.noise: {motor: 0.01, seed: 0, reseed: generation, validate: 10}
