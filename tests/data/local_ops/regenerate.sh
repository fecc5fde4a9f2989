#!/usr/bin/env bash
# Regenerates the expected meshes of the stored A1 cases (cases.txt) from the reference:
#   tests/data/local_ops/regenerate.sh path/to/dgp
# For each case it runs `dgp apply OP CASE_INPUT.in.off ... --track reference --checked`
# and writes CASE.expected.off; a refused case must exit 1 and writes nothing. Afterwards
# read every changed file and check its counts and faces against the contract by hand (see
# cases.txt): the test compares student meshes with these files.
set -euo pipefail
dgp=${1:?usage: regenerate.sh path/to/dgp}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

while read -r name input op target result _; do
  case "$name" in '' | '#'*) continue ;; esac
  if [[ $target == f* ]]; then where=(--face "${target#f}"); else where=(--between "${target%-*}" "${target#*-}"); fi
  status=0
  "$dgp" apply "$op" "$here/$input.in.off" "${where[@]}" --track reference --checked \
    -o "$scratch/$name.off" >"$scratch/log" || status=$?
  if [ "$result" = refused ]; then
    [ $status -eq 1 ] && grep -q refused "$scratch/log" ||
      { echo "$name: expected a refusal, got exit $status: $(cat "$scratch/log")"; exit 1; }
    rm -f "$here/$name.expected.off"
  else
    [ $status -eq 0 ] || { echo "$name: dgp apply failed (exit $status)"; exit 1; }
    cp "$scratch/$name.off" "$here/$name.expected.off"
  fi
  echo "$name: $(cat "$scratch/log")"
done <"$here/cases.txt"
