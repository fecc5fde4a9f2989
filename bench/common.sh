# Sourced by the bench scripts: sets root and build (build/bench), and bench_build
# [TARGET...] configures that tree (Release, unchecked, no tests) and builds the targets.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build="$root/build/bench"

bench_build() {
  local generator=()
  [ -f "$build/CMakeCache.txt" ] || generator=(-G Ninja)
  cmake -S "$root" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DDGP_BUILD_BENCH=ON -DDGP_BUILD_TESTS=OFF -DDGP_CHECKED=OFF -DDGP_SANITIZE=OFF \
    -DDGP_WERROR=ON >/dev/null
  [ $# -eq 0 ] || cmake --build "$build" -j "$(nproc)" --target "$@"
}
