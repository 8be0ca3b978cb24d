# Arm "baseline, seed 2" (issue 36): arm_baseline.yaml on CMA-ES seed 2 instead of 1, so that
# a one-seed arm's lead over the baseline can be set beside the spread of two seeds.
include: arm_baseline.yaml
optimizer: {first_seed: 2}
