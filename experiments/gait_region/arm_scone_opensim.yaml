# Arm "SCONE's start on the default activation law": scone_hyfydy's control, the same
# recipe, budget and seed on gaitopt's default model (OpenSim's first-order activation law).
include: arm_scone_hyfydy.yaml
model: h1922
