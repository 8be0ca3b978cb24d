#!/usr/bin/env bash
# Curriculum for the shipped walking result: 4 s, then 10 s simulations.
set -e
cd "$(dirname "$0")/../.."
G=${GAITOPT:-gaitopt}
$G run scenarios/h1922_gait.yaml --seeds 6 --generations 60 --init scenarios/init/H1922GaitRS2Hfd5.par \
  --set simulation.duration=4.0 --set controller.auto_std_factor=0.03 --set optimizer.stop_window=40 \
  --out results/h1922_gait/stage1_4s
$G run scenarios/h1922_gait.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage1_4s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --out results/h1922_gait/stage2_10s
# stage 3: a fresh CMA-ES around the best of stage 2 with a third of the step size
# (stopped by hand at generation 271: seeds 3 and 6 were still running, the others had stopped)
$G run scenarios/h1922_gait.yaml --seeds 6 --generations 271 --init results/h1922_gait/stage2_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 \
  --out results/h1922_gait/stage3_10s
# stage 4: the same restart around the best of stage 3
$G run scenarios/h1922_gait.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage3_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 \
  --out results/h1922_gait/stage4_10s
# stage 5: the same restart around the best of stage 4
$G run scenarios/h1922_gait.yaml --seeds 6 --generations 600 --init results/h1922_gait/stage4_10s/best.par \
  --set optimizer.init_use_best=true --set controller.auto_std_factor=0.03 --set optimizer.stop_window=150 \
  --set optimizer.sigma=0.33 \
  --out results/h1922_gait/stage5_10s
