# The study's optimum as a predictive gait with the double-support terms (issue 36,
# results/h1922_predictive_ds): CoT 1 + MusAct 1.5 + HeadStab 1.5 + FGImpact 1 (Table 1) with its
# penalties, 10 s walks on the default model, H1922RS2v3 with the frontal-plane and
# double-support terms of includes/h1922_double_support.yaml, from that gait. The base of the
# sweep rerun (sweep_study_ds.yaml).
include: [h1922.yaml, includes/h1922_double_support.yaml]
optimizer:
  sigma: 0.03               # small steps: the walking optimum is sharp
  init_file: ../results/h1922_predictive_ds/best.par
  init_use_best: true
  checkpoint_every: 5
