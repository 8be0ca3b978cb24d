# Arm "ankle roll" (issue 36): Hyfydy's ankle off axes alone (model option `off_axis: ankle`:
# inversion-eversion and rotation against a spring, the knee a hinge). H1922's foot has no
# subtalar joint, so a stance leg slanting inwards, as the reference's adducted stance hip
# has it, tilts the foot onto its medial edge; every gait here stands on its lateral
# forefoot sphere with the centre of pressure close to the hip (frontal.py). Does a foot
# that can roll let the search adduct the stance hip? The robust gait falls with it (at
# 6.8 s at 2000 Nm/rad, 2.3 s at 500), so, as arm off_axis, a continuation of five
# 20-generation stages from 2000 Nm/rad down to Hyfydy's 500: the protocol's 100.
include: ../../scenarios/h1922_predictive.yaml
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
stages:
  - {name: k2000, generations: 20, set: {model: {name: h1922, off_axis: ankle, off_axis_stiffness: 2000}}}
  - {name: k1400, generations: 20, set: {model: {name: h1922, off_axis: ankle, off_axis_stiffness: 1400}}}
  - {name: k1000, generations: 20, set: {model: {name: h1922, off_axis: ankle, off_axis_stiffness: 1000}}}
  - {name: k700, generations: 20, set: {model: {name: h1922, off_axis: ankle, off_axis_stiffness: 700}}}
  - {name: k500, generations: 20, set: {model: {name: h1922, off_axis: ankle, off_axis_stiffness: 500}}}
