#!/usr/bin/env bash
# Mesh I/O as whole processes beside OpenMesh 9: builds build/bench (Release, as run.sh
# does), writes the 1M-face grid as OFF, OBJ and binary PLY into a temporary directory,
# and prints the medians of 5 runs (time and peak memory) of read + build, `dgp validate`
# and `dgp convert`, each beside OpenMesh's read_mesh (and write_mesh). DGP_BENCH_RUNS sets
# the runs. Exit status 1 when a command failed or a target was missed.
set -euo pipefail

. "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bench_build dgp dgp_bench_io_make dgp_bench_io_ours \
  dgp_bench_io_openmesh

data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT
"$build/bench/dgp_bench_io_make" "$data"
ls -l "$data"
python3 "$root/bench/io_bench.py" "$build" "$data" "${DGP_BENCH_RUNS:-5}"
