#!/usr/bin/env bash
# Builds dgp_bench_self_intersection in Release (build/bench) and runs it: ours beside CGAL's
# Polygon_mesh_processing::self_intersections on a 1.3M-face icosphere and on the mesh files
# given (e.g. the models scenes/fetch-large.sh extracts). Extra arguments go to the program:
#   bench/self_intersection_run.sh --runs 7 DIR/*.off
# Needs Debian's libcgal-dev. Exit 1 when a pair set differs from CGAL's.
set -euo pipefail

. "$(dirname "${BASH_SOURCE[0]}")/common.sh"
bench_build dgp_bench_self_intersection
"$build/bench/dgp_bench_self_intersection" "$@"
