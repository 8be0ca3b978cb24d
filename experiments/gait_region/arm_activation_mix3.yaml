# Arm "Hyfydy's activation law by continuation, finer still" (issue 36; not the protocol):
# activation_mix2 walked 10 s at activation_mix 0.75 and fell from 0.8 on; from its 0.75
# gait, eight 20-generation stages of 0.03 to 0.04, 0.78 to 1 (Hyfydy's law alone), the
# study's optimum; 160 generations, 2,720 evaluations.
include: ../../scenarios/h1922_predictive_ds.yaml
optimizer:
  init_file: ../../results/gait_region/activation_mix2/07_mix075/best.par   # from this file
  seeds: 1
stages:
  - {name: mix078, generations: 20, set: {model: {name: h1922, activation_mix: 0.78}}}
  - {name: mix081, generations: 20, set: {model: {name: h1922, activation_mix: 0.81}}}
  - {name: mix084, generations: 20, set: {model: {name: h1922, activation_mix: 0.84}}}
  - {name: mix087, generations: 20, set: {model: {name: h1922, activation_mix: 0.87}}}
  - {name: mix090, generations: 20, set: {model: {name: h1922, activation_mix: 0.9}}}
  - {name: mix093, generations: 20, set: {model: {name: h1922, activation_mix: 0.93}}}
  - {name: mix096, generations: 20, set: {model: {name: h1922, activation_mix: 0.96}}}
  - {name: mix100, generations: 20, set: {model: {name: h1922, activation_mix: 1.0}}}
