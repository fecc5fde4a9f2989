#!/usr/bin/env bash
# The grading step of .github/workflows/classroom.yml: builds the tree and grades the
# visible tests with `./lab grade`, which writes GitHub Classroom's autograding result to
# FILE, and hands that result (base64) to the reporter step as this step's output `result`.
# When the build fails there is no result to read, so it reports one test in error at 0.
#   bash .github/classroom/grade.sh FILE
set -uo pipefail
result=${1:?usage: grade.sh FILE}
: "${GITHUB_OUTPUT:?GITHUB_OUTPUT is not set: this runs as a GitHub Actions step}"

rm -f "$result"
./lab grade --classroom-json "$result"
status=$?
if [ ! -s "$result" ]; then
  printf '{"version":1,"status":"error","max_score":0,"tests":[{"name":"build","status":"error","score":0,"message":"./lab grade exited with status %d before grading: the log of the step \\"Build and grade the visible tests\\" shows why"}]}\n' "$status" >"$result"
fi
echo "result=$(base64 -w0 <"$result")" >>"$GITHUB_OUTPUT"
