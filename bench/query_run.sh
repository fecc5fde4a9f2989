#!/usr/bin/env bash
# Builds the query benchmarks in Release (build/bench), runs them and prints the table of
# medians, ours vs CGAL's AABB tree. Extra arguments go to the benchmark program, e.g.
#   bench/query_run.sh --benchmark_filter='closest_surface'
# DGP_BENCH_REPETITIONS (default 5) sets the repetitions; DGP_BENCH_MODELS a colon-separated
# list of extra mesh files. Needs Debian's libcgal-dev. Exit 1 when a target is missed.
set -euo pipefail

. "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bench_build dgp_bench_query

out="$build/query.json"
"$build/bench/dgp_bench_query" --benchmark_out="$out" --benchmark_out_format=json "$@"
echo
python3 "$root/bench/query_summarize.py" "$out"
