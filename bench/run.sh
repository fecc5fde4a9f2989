#!/usr/bin/env bash
# Builds the foundation benchmarks in Release (build/bench), runs them and prints the table
# of medians, ours vs OpenMesh. Extra arguments go to the benchmark program, e.g.
#   bench/run.sh --benchmark_filter='validate|traverse'
# DGP_BENCH_REPETITIONS (default 5) sets the repetitions; DGP_BENCH_MODELS a colon-separated
# list of extra mesh files to run on. Exit status 1 when a target is missed or a run failed.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/bench"

generator=()
[ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DDGP_BUILD_BENCH=ON -DDGP_BUILD_TESTS=OFF -DDGP_CHECKED=OFF -DDGP_SANITIZE=OFF \
  -DDGP_WERROR=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target dgp_bench_foundation

out="$build/foundation.json"
"$build/bench/dgp_bench_foundation" --benchmark_out="$out" --benchmark_out_format=json "$@"
echo
python3 "$root/bench/summarize.py" "$out"
