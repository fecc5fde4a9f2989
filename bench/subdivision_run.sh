#!/usr/bin/env bash
# One level of Loop and of Catmull-Clark on a real model, the reference beside OpenMesh 9's
# LoopT and CatmullClarkT, as whole processes: builds build/bench (Release, as run.sh
# does), extracts armadillo.off (52,000 faces) from Debian's libcgal-demo with
# scenes/fetch-large.sh, makes its 208,000-face Loop refinement with OpenMesh (binary PLY)
# in a temporary directory, and prints the medians of 5 runs (time and peak memory) of
# each side (subdivision_bench.py). DGP_BENCH_RUNS sets the runs; DGP_BENCH_MODEL another
# archive model. Exit status 1 when a run failed or a target was missed (0.5x OpenMesh's
# CPU time and less memory, for both schemes).
set -euo pipefail

. "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bench_build dgp_bench_subdivision_ours \
  dgp_bench_subdivision_openmesh

data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
model=${DGP_BENCH_MODEL:-armadillo}
"$root/scenes/fetch-large.sh" "$data" "$model" >/dev/null
"$build/bench/dgp_bench_subdivision_openmesh" make "$data/${model%.off}.off" "$data/input.ply"
python3 "$root/bench/subdivision_bench.py" "$build" "$data/input.ply" "${DGP_BENCH_RUNS:-5}"
