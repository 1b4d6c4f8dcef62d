#!/usr/bin/env bash
# The corrected-world runs of docs/results/corrected-world.md: every algorithm, SGIM-PB and
# SGIM-ACTS on three seeds in nn and exec evaluation, SGIM-PB with L over the whole memory
# on the same seeds, and the teachers reference; two at a time. Usage: run.sh RUNS_DIR (from the repository
# root, after `cargo build --release`).
set -euo pipefail
runs=${1:?usage: run.sh RUNS_DIR}
mkdir -p "$runs"
here=$(dirname "$0")
jobs=()
add() { jobs+=("$*"); }
add yumi_random_policy 0 nn scenarios/yumi_random_policy.ron
add yumi_sagg_riac 0 nn scenarios/yumi_sagg_riac.ron
add yumi_teachers 0 nn scenarios/yumi_teachers.ron
for seed in 0 1 2; do
  for mode in nn exec; do
    add yumi_sgim_pb_whole_memory "$seed" "$mode" "$here/yumi_sgim_pb_whole_memory.ron"
    add yumi_sgim_pb_nearest "$seed" "$mode" "$here/yumi_sgim_pb_nearest.ron"
    add yumi_sgim_acts "$seed" "$mode" scenarios/yumi_sgim_acts.ron
  done
done
printf '%s\n' "${jobs[@]}" | xargs -P 2 -L 1 bash -c '
  name=$0; seed=$1; mode=$2; scenario=$3; out='"$runs"'/$name-$seed-$mode
  target/release/sgim run "$scenario" --seed "$seed" --eval-mode "$mode" --out "$out" \
    --save "$out.save.ron" --save-every 0 > "$out.log" 2>&1 && echo "done $name $seed $mode"'
