#!/usr/bin/env bash
# Issue 36's arms, one after the other (each arm's file holds its budget), each a checkpointed run folder under
# results/gait_region/ (the common protocol: README.md beside this file). Run again to
# continue: a folder with a checkpoint and no summary.json resumes, a finished one is skipped.
#   bash experiments/gait_region/arms.sh [ARM ...]      (from the repository root)
set -uo pipefail
cd "$(dirname "$0")/../.."
HERE=experiments/gait_region
OUT=results/gait_region
mkdir -p "$OUT"
arm() {  # name: runs $HERE/arm_<name>.yaml into $OUT/<name>
    local name=$1 dir="$OUT/$1" start=$SECONDS
    if [ -f "$dir/summary.json" ]; then echo "$name: done"; return; fi
    if [ -f "$dir/checkpoint.json" ] || [ -f "$dir/stages.json" ]; then  # a staged arm
        gaitopt run --resume "$dir" --quiet || echo "$name: failed ($?)"
    else
        gaitopt run "$HERE/arm_$name.yaml" --out "$dir" --quiet || echo "$name: failed ($?)"
    fi
    # wall seconds of this try, one line per try (a resumed arm adds a line)
    [ -d "$dir" ] && echo $((SECONDS - start)) >> "$dir/wall_s.txt"
}
for name in "${@:-baseline knee_gate foot_placement knee_gate_placement abductors knee_limit}"; do
    for n in $name; do arm "$n"; done
done
