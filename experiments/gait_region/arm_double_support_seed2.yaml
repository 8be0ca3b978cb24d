# Arm "double support" on CMA-ES seed 2 (issue 36): double_support's optimum has the best
# objective of any arm on H1922's model and the pelvis at -1.0 deg. Is that the seed's?
include: arm_double_support.yaml
optimizer: {first_seed: 2}
