#!/usr/bin/env bash
# Curriculum for the shipped walking result: 4 s, then 10 s simulations.
# Each stage reads its initial .par from the committed results/h1922_gait/ and writes to $OUT
# (default results/h1922_gait_rerun), so every stage can be rerun on its own and compared with
# its committed counterpart: `OUT=results/my_rerun bash results/h1922_gait/curriculum.sh`
# (OUT relative to the checkout) reruns them all (about 3.5 h).
# (Stages 1-8 wrote .par files with 10 significant digits; the writer now keeps 17, so a chain
# fed by its own fresh outputs would drift from the committed histories after stage 1.)
set -e
cd "$(dirname "$0")/../.."
G=${GAITOPT:-gaitopt}
OUT=${OUT:-results/h1922_gait_rerun}
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 60 --init scenarios/init/H1922GaitRS2Hfd5.par \
  --set simulation.duration=4.0 --set controller.auto_std_factor=0.03 --set optimizer.stop_window=40 \
  --out $OUT/stage1_4s
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage1_4s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --out $OUT/stage2_10s
# stage 3: a fresh CMA-ES around the best of stage 2 with a third of the step size
# (stopped by hand at generation 271: seeds 3 and 6 were still running, the others had stopped)
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 271 --init results/h1922_gait/stage2_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 \
  --out $OUT/stage3_10s
# stage 4: the same restart around the best of stage 3
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage3_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 \
  --out $OUT/stage4_10s
# stage 5: the same restart around the best of stage 4
# (stopped by SIGTERM at generation 242 without beating stage 4; only its checkpoint is kept)
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage4_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 \
  --out $OUT/stage5_10s
# The next stages weight the four criteria by 0.1 x the study's weights (CoT 0.1, MusAct 0.15,
# HeadStab 0.15, FGImpact 0.1), so that the fall penalty dominates and CMA-ES looks for survival.
W="--set objective.weights.CoT=0.1 --set objective.weights.MusAct=0.15 \
   --set objective.weights.HeadStab=0.15 --set objective.weights.FGImpact=0.1"
# stage 6: survival weighting around stage 4 (stopped at generation 298, best 16.37: no better)
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage4_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 $W \
  --out $OUT/stage6_survival
# stage 7: survival weighting, sigma 1 and a 0.9 m/s speed floor (stopped at generation 286, best 38.59)
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage4_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  $W --set objective.min_speed=0.9 \
  --out $OUT/stage7_fast
# stage 8: survival weighting with the trunk-yaw PD bounds widened to KP <0,1000>, KV <0,200>
# (the optimum of stage 4 had KV at 49 of 50). Seed 2 walks 10 s from generation 263.
# Stopped by SIGTERM at generation 423 and finished with `--resume ... --generations 423`.
# Its best (KP 291, KV 49.5) lies inside the study's original bounds.
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 423 --init results/h1922_gait/stage4_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 $W \
  --set 'controller.trunk[2].KP=150~7.5<0,1000>' --set 'controller.trunk[2].KV=30~1.5<0,200>' \
  --out $OUT/stage8_yawgain
# stage 9 (shipped): the study's objective itself (CoT 1, MusAct 1.5, HeadStab 1.5, FGImpact 1) around
# stage 8's best, sigma 0.1. Stopped by SIGTERM at generation 309 (three seeds had stopped on the
# progress rule) and finished with `--resume results/h1922_gait/stage9_10s --generations 309`.
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 309 --init results/h1922_gait/stage8_yawgain/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.1 \
  --out $OUT/stage9_10s
# stage 10: a speed attempt around stage 9 with the stage-6 weights and a 1.0 m/s speed floor;
# every seed stopped on the progress rule by generation 314, best 16.85 (walks 10 s but at
# 0.84 m/s, so the speed penalty stays): a dead end.
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage9_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 $W --set objective.min_speed=1.0 \
  --out $OUT/stage10_speed
# stage 11: robustness, the study's objective over 15 s simulations around stage 9 (which falls
# at 12.2 s when run for 15 s). Stopped by SIGTERM at generation 148 with best 32.20 (walks about
# 11.5 s), no better than its start: a checkpoint to continue.
$G run scenarios/h1922_rigid.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage9_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.1 --set simulation.duration=15.0 \
  --out $OUT/stage11_15s
