#!/usr/bin/env bash
# Extracts large benchmark models from the data archive of Debian's libcgal-demo package
# into a directory. They are fetched at benchmark time and never committed.
#
#   scenes/fetch-large.sh DIR [MODEL ...]   extract MODEL.off (default: the benchmark set)
#   scenes/fetch-large.sh --list            list every mesh in the archive with its size
#
# MODEL is a file name under data/meshes/ in the archive, with or without ".off".
# If the package is missing it is installed with apt-get when running as root; otherwise
# the script prints the apt-get command to run and exits with status 1.
set -euo pipefail

readonly archive=/usr/share/doc/libcgal-demo/data.tar.gz
readonly default_models=(fandisk fandisk_large bunny00 armadillo refined_elephant diplodocus man bear
                         camel turbine cheese lion-head mannequin-devil ChineseDragon-10kv)

die() { echo "fetch-large.sh: $*" >&2; exit "${2:-2}"; }

ensure_archive() {
  [[ -r "$archive" ]] && return
  if dpkg-query -W -f='${Status}' libcgal-demo 2>/dev/null | grep -q 'ok installed'; then
    die "libcgal-demo is installed but $archive is missing (excluded by a dpkg path-exclude" \
        "rule?); reinstall it without the exclusion" 1
  fi
  if [[ $(id -u) -eq 0 ]]; then
    apt-get update && apt-get install -y --no-install-recommends libcgal-demo
  else
    echo "fetch-large.sh: libcgal-demo is not installed; run:" >&2
    echo "  sudo apt-get install libcgal-demo" >&2
    exit 1
  fi
  [[ -r "$archive" ]] || die "$archive still missing after installing libcgal-demo" 1
}

list_models() {
  tar -tzvf "$archive" | awk '$6 ~ /^data\/meshes\/.*\.(off|ply|obj)$/ {
    sub("data/meshes/", "", $6); printf "%10d  %s\n", $3, $6 }' | sort -k2
}

extract() {  # extract NAME DIR: one model, written under a temporary name then renamed
  local name=$1 dir=$2 member
  [[ "$name" == *.* ]] || name="$name.off"
  [[ "$name" != */* ]] || die "model names have no directory part: $name"
  member="data/meshes/$name"
  grep -qxF "$member" <<<"$members" || die "no model '$name' in $archive (see --list)"
  tar -xzOf "$archive" "$member" >"$dir/$name.part"
  mv -f "$dir/$name.part" "$dir/$name"
  echo "$dir/$name"
}

main() {
  [[ $# -ge 1 ]] || die "usage: fetch-large.sh DIR [MODEL ...] | --list"
  ensure_archive
  if [[ "$1" == --list ]]; then list_models; return; fi
  local dir=$1
  shift
  mkdir -p "$dir"
  members=$(tar -tzf "$archive")
  local models=("$@")
  [[ ${#models[@]} -gt 0 ]] || models=("${default_models[@]}")
  for model in "${models[@]}"; do extract "$model" "$dir"; done
}

main "$@"
