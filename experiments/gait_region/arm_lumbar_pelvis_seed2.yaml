# Arm "lumbar, pelvis tracked" on CMA-ES seed 2 (issue 36): lumbar_pelvis is the first arm
# whose optimum stage kept what tracking gave (the pelvis at -1.6 deg after tracking, -1.2
# after the optimum; hip adduction r -0.41). Is that the seed's?
include: arm_lumbar_pelvis.yaml
optimizer: {first_seed: 2}
