#!/usr/bin/env bash
# Builds the benchmarks in Release (build/bench), runs them and prints the tables of medians,
# ours vs OpenMesh: the foundation (dgp_bench_foundation) and the local operations with the
# journal (dgp_bench_local_ops). Extra arguments go to both programs, e.g.
#   bench/run.sh --benchmark_filter='validate|traverse|flip'
# DGP_BENCH_REPETITIONS (default 5) sets the repetitions; DGP_BENCH_MODELS a colon-separated
# list of extra mesh files for the foundation benchmarks; DGP_BENCH_PROGRAMS the programs
# to run (default "foundation local_ops"). Exit status 1 when a target is missed or a run
# failed.
set -euo pipefail

. "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bench_build
programs=${DGP_BENCH_PROGRAMS:-foundation local_ops}
targets=()
for program in $programs; do targets+=("dgp_bench_$program"); done
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}"

status=0
for program in $programs; do
  out="$build/$program.json"
  "$build/bench/dgp_bench_$program" --benchmark_out="$out" --benchmark_out_format=json "$@"
  echo
  summarize="$root/bench/summarize.py"
  [ "$program" = foundation ] || summarize="$root/bench/summarize_$program.py"
  python3 "$summarize" "$out" || status=1
done
exit $status
