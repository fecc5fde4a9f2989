#!/usr/bin/env bash
# Builds the query benchmarks in Release (build/bench), runs them and prints the table of
# medians, ours vs CGAL's AABB tree. Extra arguments go to the benchmark program, e.g.
#   bench/query_run.sh --benchmark_filter='closest_surface'
# DGP_BENCH_REPETITIONS (default 5) sets the repetitions; DGP_BENCH_MODELS a colon-separated
# list of extra mesh files. Needs Debian's libcgal-dev. Exit 1 when a target is missed.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/bench"

generator=()
[ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DDGP_BUILD_BENCH=ON -DDGP_BUILD_TESTS=OFF -DDGP_CHECKED=OFF -DDGP_SANITIZE=OFF \
  -DDGP_WERROR=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target dgp_bench_query

out="$build/query.json"
"$build/bench/dgp_bench_query" --benchmark_out="$out" --benchmark_out_format=json "$@"
echo
python3 "$root/bench/query_summarize.py" "$out"
