# Arm "hip slant, forced" on CMA-ES seed 2 (issue 36): hip_slant_forced's gait (k 0.3) is the
# protocol's most robust (20 of 20 draws of 1 % motor noise walk 20 s) and its objective
# better than the baseline arm's (7.686 against 7.715). Is that the seed's?
include: arm_hip_slant_forced.yaml
optimizer: {first_seed: 2}
