# Arm "slant, then lumbar, pelvis tracked" on CMA-ES seed 2 (issue 36): slant_lumbar_pelvis
# has the best objective of any arm on H1922's model, the pelvis at -1.1 deg and the
# abductors loaded. Is that the seed's?
include: arm_slant_lumbar_pelvis.yaml
optimizer: {first_seed: 2}
