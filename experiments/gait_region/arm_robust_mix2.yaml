# Arm "the robust knee gait through Hyfydy's activation law, under noise, finer" (issue 36;
# not the protocol): robust_mix's 0.1 stage (a loading peak of 25.5 deg at 7 %, the knee 6.1
# deg at 25-45 %, 16 of 20 draws walking 20 s) with the share of Hyfydy's activation law
# raised by 0.02 in five 40-generation stages, 0.12 to 0.2, each of 20 s walks under 2 new
# draws of 1 % motor noise per generation (a fifth noise seed) and ending on 10 fresh ones;
# the gate and the 5 deg limit held; 3,400 evaluations.
include: arm_robust_mix.yaml
optimizer:
  init_file: ../../results/gait_region/robust_mix/01_mix010/best.par   # from this file
stages:
  - name: mix012
    generations: 40
    set: &noisy20
      model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.12}
      simulation.duration: 20.0
      objective.speed_window: 5.0
      objective.draws: 2
      objective.noise: {motor: 0.01, seed: 4, reseed: generation, validate: 10}
      optimizer.stop_window: 1000
  - {name: mix014, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.14}}}
  - {name: mix016, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.16}}}
  - {name: mix018, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.18}}}
  - {name: mix020, generations: 40, set: {<<: *noisy20, model: {name: h1922, knee_limit_deg: 5.0, activation_mix: 0.2}}}
