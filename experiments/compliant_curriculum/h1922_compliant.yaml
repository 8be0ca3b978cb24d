# The walking curriculum (h1922_curriculum.yaml) on the Hyfydy-like physics: compliant-tendon
# muscles and Hunt-Crossley-fitted contact (docs/physics.md), from SCONE's parameters, which
# walk 3.5 s on this model (2.1 s on the rigid one). 3 seeds instead of 6 to fit this machine.
include: ../../scenarios/h1922_curriculum.yaml
model: {name: h1922, muscles: compliant, contact: hunt_crossley}
optimizer: {seeds: 3, init_file: ../../scenarios/init/H1922GaitRS2Hfd5.par}
