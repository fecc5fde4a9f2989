#!/usr/bin/env bash
# Runs every test case of a test binary built on the student stubs, one process each, and
# checks that each one either passes (it does not touch the track) or fails with the
# stub's NotImplemented message. A crash, a signal, a hang or any other failure is an error.
set -u
binary=$1
mapfile -t cases < <("$binary" --list-test-names-only | sed '/^$/d')
[ ${#cases[@]} -gt 0 ] || { echo "no test cases in $binary"; exit 1; }
not_implemented=0 bad=0
for name in "${cases[@]}"; do
  # Catch reads ',' as a filter separator and '[' as a tag: escape them (and '\\').
  spec=${name//\\/\\\\}
  spec=${spec//,/\\,}
  spec=${spec//[/\\[}
  output=$(timeout 60 "$binary" "$spec" 2>&1)
  status=$?
  # A filter that matches nothing must not pass for a passing case.
  if ! grep -qE "in 1 test case|test cases: +1 " <<<"$output"; then
    echo "DID NOT RUN (exit $status): $name"; bad=$((bad + 1)); continue
  fi
  if [ $status -eq 0 ]; then continue; fi
  if [ $status -ge 124 ] || grep -q "FATAL ERROR" <<<"$output"; then
    echo "CRASH (exit $status): $name"; bad=$((bad + 1))
  elif grep -q "is not implemented yet (handout" <<<"$output"; then
    not_implemented=$((not_implemented + 1))
  else
    echo "FAILED WITHOUT NotImplemented: $name"; grep -m3 -E "FAILED|with message|due to" <<<"$output"
    bad=$((bad + 1))
  fi
done
echo "${#cases[@]} cases: $not_implemented fail with NotImplemented, $bad bad"
[ $bad -eq 0 ] && [ $not_implemented -gt 0 ]
