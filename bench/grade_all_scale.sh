#!/usr/bin/env bash
# Scale figures for a course (issue 13): `dgp grade-all` on N generated submissions (copies
# of the reference, of the stubs and of the broken reference variants of
# tests/grader/variants/variants.cmake, mixed: 1 in 4, 1 in 4 and 1 in 2) at -j JOBS, and
# the time of the Gradescope bundle's run_autograder on one full submission (the
# reference), against Gradescope's limit (10 minutes by default, 40 at most).
#   bench/grade_all_scale.sh [COUNT [JOBS]]        defaults: 200 submissions, -j 2
# DGP_SCALE_BUILD (default build/release) is the release build to use; it is configured
# and its `grading` target built as by ./lab. Prints the machine's load before and after:
# the figures are wall times.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${DGP_SCALE_BUILD:-$root/build/release}
count=${1:-200}
jobs=${2:-2}
say() { printf 'grade_all_scale: %s\n' "$*" >&2; }
now() { date +%s.%N; }
# calc EXPRESSION: awk's arithmetic, one decimal.
calc() { awk "BEGIN { printf \"%.1f\", $1 }"; }

if [ ! -f "$build/CMakeCache.txt" ]; then
  (cd "$root" && cmake --preset release -B "$build" >/dev/null)
fi
cmake --build "$build" -j "$(nproc)" --target grading dgp >/dev/null
dgp=$build/src/cli/dgp
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
make_submission="$root/tests/release/autograder_reference_submission.cmake"

# One copy of each kind, then the N submissions copied from them.
mapfile -t variants < <(sed -n 's/^dgp_variant(\([A-Za-z0-9_]*\) .*/\1/p' \
  "$root/tests/grader/variants/variants.cmake")
cmake -DSOURCE="$root" -DOUT="$work/kinds/reference" -P "$make_submission"
mkdir -p "$work/kinds/stubs/student"
cp "$root"/student/*.cpp "$work/kinds/stubs/student/"
for variant in "${variants[@]}"; do
  cmake -DSOURCE="$root" -DOUT="$work/kinds/variant-$variant" -DVARIANT="$variant" \
    -P "$make_submission"
done
mkdir -p "$work/submissions"
for ((i = 0; i < count; i++)); do
  case $((i % 4)) in
    0) kind=reference ;;
    1) kind=stubs ;;
    *) kind=variant-${variants[$(((i / 2) % ${#variants[@]}))]} ;;
  esac
  cp -r "$work/kinds/$kind" "$(printf '%s/submissions/s%03d-%s' "$work" "$i" "$kind")"
done
say "$count submissions ($((count - count / 2)) variants of ${#variants[@]} kinds)"

say "load before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"
start=$(now)
"$dgp" grade-all "$work/submissions" -j "$jobs" --csv "$work/gradebook.csv" \
  2>"$work/grade-all.log" >/dev/null
wall=$(calc "$(now) - $start")
say "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
graded=$(($(wc -l <"$work/gradebook.csv") - 1))
say "grade-all: $graded submissions at -j $jobs in $wall s ($(calc "$wall / $graded") s a submission)"
awk -F, 'NR > 1 { status[$NF]++ } END { for (s in status) printf "  %s: %d\n", s, status[s] }' \
  "$work/gradebook.csv" >&2

# The bundle's run_autograder on the reference, in a simulated /autograder (the judge is
# this build's: setup.sh's build step finds it up to date).
prefix=$work/gradescope/autograder
"$dgp" release autograder --out "$work/bundle.zip"
mkdir -p "$prefix/source" "$prefix/results"
unzip -q "$work/bundle.zip" -d "$prefix/source"
export DGP_AUTOGRADER_ROOT=$prefix DGP_AUTOGRADER_BUILD=$build
"$prefix/source/setup.sh" >/dev/null 2>&1
cp "$prefix/source/run_autograder" "$prefix/"
cp -r "$work/kinds/reference" "$prefix/submission"
start=$(now)
"$prefix/run_autograder" >"$work/autograder.log" 2>&1
wall=$(calc "$(now) - $start")
score=$(grep -o -m1 "\"score\" *: *[0-9.]*" "$prefix/results/results.json" | grep -o "[0-9.]*$")
say "run_autograder, the reference: $wall s, score $score;" \
  "Gradescope's default limit 600 s: a margin of $(calc "600 / $wall")x"
say "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
