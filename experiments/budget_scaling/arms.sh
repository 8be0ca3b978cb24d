#!/usr/bin/env bash
# The budget study's arms (docs/budget-scaling.md), one after the other, each a checkpointed
# run folder under results/budget_scaling/. Run again to continue: a folder with a
# checkpoint and no summary.json resumes, a finished one is skipped.
#   bash experiments/budget_scaling/arms.sh            (from the repository root)
# Seeds are independent (each draws from its own generator), so seeds 1..N of plain_s16
# are the N-seed plain arm bit for bit: analyse.py reads the 8-seed arm from plain_s16
# and checks that plain_s02 and plain_s04, which ran on their own, equal its first seeds.
set -uo pipefail
cd "$(dirname "$0")/../.."
SCN=scenarios/h1922_predictive.yaml
OUT=results/budget_scaling
mkdir -p "$OUT"
arm() {  # name, then gaitopt run options
    local name=$1; shift
    local dir="$OUT/$name"
    if [ -f "$dir/summary.json" ]; then echo "$name: done"; return; fi
    if [ -f "$dir/checkpoint.json" ]; then
        gaitopt run --resume "$dir" --quiet || echo "$name: failed ($?)"
    else
        gaitopt run "$SCN" --out "$dir" --quiet "$@" || echo "$name: failed ($?)"
    fi
}
arm plain_s02 --seeds 2 --generations 60
arm plain_s04 --seeds 4 --generations 60
arm racing_s16 --seeds 16 --generations 60 --set "optimizer.racing={at: [10, 20, 30], keep: 0.5}"
arm plain_s16 --seeds 16 --generations 60
arm plain_s04_parstd --seeds 4 --generations 60 --set optimizer.init_std=par --set optimizer.sigma=1.0
