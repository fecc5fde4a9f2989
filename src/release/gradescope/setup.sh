#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder's image (the bundle is
# unpacked in /autograder/source): installs the Debian packages that ./lab lists, builds
# the judge (dgp) and the runner it links submissions into, in release mode, and makes
# reference/ (the solutions and the hidden tests) unreadable to the sandbox's users.
#   DGP_AUTOGRADER_ROOT   Gradescope's /autograder (the default); a test gives a prefix
#   DGP_AUTOGRADER_BUILD  the build folder (default: source/build/release). One that is
#                         configured already is only brought up to date.
set -euo pipefail

root=${DGP_AUTOGRADER_ROOT:-/autograder}
source_dir=$root/source
build=${DGP_AUTOGRADER_BUILD:-$source_dir/build/release}
say() { printf 'setup.sh: %s\n' "$*" >&2; }

say "packages"
"$source_dir/lab" deps

say "building the judge and the runner in $build"
if [ ! -f "$build/CMakeCache.txt" ]; then
  # The release preset; no tests, viewer or cross-check: the judge does not need them.
  (cd "$source_dir" && cmake --preset release -B "$build" -DDGP_BUILD_TESTS=OFF \
    -DDGP_BUILD_VIEWER=OFF -DDGP_BUILD_CROSSCHECK=OFF >/dev/null)
fi
cmake --build "$build" --target grading -j "$(nproc)"
"$build/src/cli/dgp" grade --list >/dev/null

# The judge runs as root; a submission is compiled and run as an unprivileged sandbox uid.
# Where the sandbox hides the file system by permissions only (no bubblewrap, as in
# Gradescope's container), this keeps the reference's text out of a submission's #include.
chmod -R go-rwx "$source_dir/reference"
say "done"
