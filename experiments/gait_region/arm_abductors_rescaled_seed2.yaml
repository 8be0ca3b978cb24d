# Arm "abductors, rescaled, seed 2" (issue 36): arm_abductors_rescaled.yaml on CMA-ES seed 2
# instead of 1 (the baseline's second seed: arm_baseline_seed2.yaml).
include: arm_abductors_rescaled.yaml
optimizer: {first_seed: 2}
