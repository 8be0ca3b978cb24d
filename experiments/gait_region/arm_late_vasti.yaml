# Arm "late-stance vasti" (issue 36): a constant on the vasti in LateStance (from the stance
# foot passing behind the pelvis to the other foot's contact), searched from 0 (prior SD 1)
# under the common protocol: may the optimum turn the vasti down in mid-stance, where their
# length feedback holds them on against the knee's flexors? The robust gait walks its 10 s
# with C0 -0.05 (at a lower objective than with 0) and falls at 7.4 s with -0.1.
include: arm_baseline.yaml
controller:
  extra_reflexes:
    - {states: [LateStance], target: vasti, delay: 0.02, C0: "0~1<-1,1>"}
