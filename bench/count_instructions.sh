#!/usr/bin/env bash
# Instructions per local operation, ours and OpenMesh's, counted by valgrind's callgrind:
# a measure of the work done that neither the machine's load nor its caches change. Each
# batch of 200 operations runs once (dgp_bench_local_ops --count=task/side/dataset) with
# instrumentation on only around the batch; building and checking the data is not counted.
#   bench/count_instructions.sh                      # grid10k-patch, grid1M-patch
#   bench/count_instructions.sh grid10k grid1M-spread   # other datasets of local_ops.cpp
# DGP_BENCH_BUILD (default build/bench) is the Release build directory to use; it is
# configured and built as by bench/run.sh. Needs valgrind (Debian package valgrind).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${DGP_BENCH_BUILD:-$root/build/bench}
datasets=("$@")
[ ${#datasets[@]} -gt 0 ] || datasets=(grid10k-patch grid1M-patch)

if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DDGP_BUILD_BENCH=ON \
    -DDGP_BUILD_TESTS=OFF -DDGP_CHECKED=OFF -DDGP_SANITIZE=OFF -DDGP_WERROR=ON >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target dgp_bench_local_ops >/dev/null
program="$build/bench/dgp_bench_local_ops"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Instructions of one batch, the operations it applied and attempted: "IR APPLIED BATCH".
count() {
  local log="$out/log" file="$out/callgrind.out"
  valgrind --tool=callgrind --instr-atstart=no --callgrind-out-file="$file" \
    "$program" --count="$1" >"$log" 2>&1 || { cat "$log" >&2; return 1; }
  local ir applied
  ir=$(sed -n 's/^totals: *\([0-9]*\).*/\1/p' "$file")
  applied=$(sed -n 's/.*: applied \([0-9]*\) of \([0-9]*\)$/\1 \2/p' "$log")
  [ "${ir:-0}" -gt 0 ] || { echo "no instructions counted for $1 (built without valgrind/callgrind.h?)" >&2; return 1; }
  echo "$ir $applied"
}

# per_op: instructions / operations attempted, as the benchmark's per-operation times.
printf '%-12s %-9s %-14s %12s %8s %10s\n' op side dataset instructions applied per_op
for dataset in "${datasets[@]}"; do
  for op in flip split collapse triangulate; do
    for side in ours openmesh; do
      [ "$op/$side" = triangulate/openmesh ] && continue  # OpenMesh's TriMesh has no polygons
      result=$(count "$op/$side/$dataset")  # exits here (set -e) when the run failed
      read -r ir applied batch <<<"$result"
      awk -v op="$op" -v side="$side" -v d="$dataset" -v ir="$ir" -v a="$applied" -v b="$batch" \
        'BEGIN { printf "%-12s %-9s %-14s %12d %8d %10.0f\n", op, side, d, ir, a, ir / b }'
    done
  done
done
