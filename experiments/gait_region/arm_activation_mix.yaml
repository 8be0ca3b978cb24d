# Arm "Hyfydy's activation law by continuation" (issue 36; a physics arm, not the protocol:
# from the shipped gait). activation_hyfydy changed the law at once and its best falls at
# 7-8 s after 250 generations; here the model option activation_mix blends OpenSim's law
# into Hyfydy's (docs/physics.md), raised in twelve 15-generation stages from 0.05 to 1
# (Hyfydy's law alone, the study's; the shipped gait walks 10 s at 0.05 and falls at 0.1),
# the study's optimum; 180 generations, 3,060 evaluations.
include: ../../scenarios/h1922_predictive_ds.yaml
optimizer:
  init_file: ../../results/h1922_predictive_ds/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: mix005, generations: 15, set: {model: {name: h1922, activation_mix: 0.05}}}
  - {name: mix010, generations: 15, set: {model: {name: h1922, activation_mix: 0.1}}}
  - {name: mix015, generations: 15, set: {model: {name: h1922, activation_mix: 0.15}}}
  - {name: mix020, generations: 15, set: {model: {name: h1922, activation_mix: 0.2}}}
  - {name: mix030, generations: 15, set: {model: {name: h1922, activation_mix: 0.3}}}
  - {name: mix040, generations: 15, set: {model: {name: h1922, activation_mix: 0.4}}}
  - {name: mix050, generations: 15, set: {model: {name: h1922, activation_mix: 0.5}}}
  - {name: mix060, generations: 15, set: {model: {name: h1922, activation_mix: 0.6}}}
  - {name: mix070, generations: 15, set: {model: {name: h1922, activation_mix: 0.7}}}
  - {name: mix080, generations: 15, set: {model: {name: h1922, activation_mix: 0.8}}}
  - {name: mix090, generations: 15, set: {model: {name: h1922, activation_mix: 0.9}}}
  - {name: mix100, generations: 15, set: {model: {name: h1922, activation_mix: 1.0}}}
