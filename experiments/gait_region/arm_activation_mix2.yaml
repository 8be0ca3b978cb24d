# Arm "Hyfydy's activation law by continuation, finer" (issue 36; not the protocol):
# activation_mix walked 10 s up to activation_mix 0.4 and fell from 0.5 on; from its 0.4
# gait, twelve 15-generation stages of 0.05, 0.45 to 1 (Hyfydy's law alone), the study's
# optimum; 180 generations, 3,060 evaluations.
include: ../../scenarios/h1922_predictive_ds.yaml
optimizer:
  init_file: ../../results/gait_region/activation_mix/06_mix040/best.par   # from this file
  seeds: 1
stages:
  - {name: mix045, generations: 15, set: {model: {name: h1922, activation_mix: 0.45}}}
  - {name: mix050, generations: 15, set: {model: {name: h1922, activation_mix: 0.5}}}
  - {name: mix055, generations: 15, set: {model: {name: h1922, activation_mix: 0.55}}}
  - {name: mix060, generations: 15, set: {model: {name: h1922, activation_mix: 0.6}}}
  - {name: mix065, generations: 15, set: {model: {name: h1922, activation_mix: 0.65}}}
  - {name: mix070, generations: 15, set: {model: {name: h1922, activation_mix: 0.7}}}
  - {name: mix075, generations: 15, set: {model: {name: h1922, activation_mix: 0.75}}}
  - {name: mix080, generations: 15, set: {model: {name: h1922, activation_mix: 0.8}}}
  - {name: mix085, generations: 15, set: {model: {name: h1922, activation_mix: 0.85}}}
  - {name: mix090, generations: 15, set: {model: {name: h1922, activation_mix: 0.9}}}
  - {name: mix095, generations: 15, set: {model: {name: h1922, activation_mix: 0.95}}}
  - {name: mix100, generations: 15, set: {model: {name: h1922, activation_mix: 1.0}}}
