#!/usr/bin/env bash
# Renders the handouts' figures: runs every handouts/figures/*.txt script in dgp-view's
# headless mode (under xvfb-run when there is no display) and writes its screenshots into
# handouts/figures/. `./lab figures` builds dgp-view and runs this.
#   handouts/figures/render.sh [DGP-VIEW]     (default build/release/src/viewer/dgp-view)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
cd "$root"
view=${1:-build/release/src/viewer/dgp-view}
[ -x "$view" ] || { echo "render.sh: no dgp-view at $view (./lab figures builds it)" >&2; exit 2; }
display=()
[ -n "${DISPLAY:-}" ] || display=(xvfb-run -a)
for script in handouts/figures/*.txt; do
  echo "render.sh: $script" >&2
  "${display[@]}" "$view" --script "$script" --screenshot-dir handouts/figures
done
