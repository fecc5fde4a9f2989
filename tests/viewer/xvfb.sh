#!/usr/bin/env bash
# One Xvfb server for the viewer's pixel tests (the CTest fixture "viewer_display"):
#
#   xvfb.sh start STATE_DIR   start Xvfb on a free display; STATE_DIR/display gets its
#                             number once it accepts connections, STATE_DIR/pid its pid
#   xvfb.sh stop STATE_DIR    stop it
#
# Xvfb picks the display itself (-displayfd, under its own lock file), so two checkouts
# testing at once get two servers. A watchdog stops the server when the process that ran
# `start` (ctest) exits, so an interrupted run leaves no server behind.
set -euo pipefail

usage() { echo "usage: xvfb.sh start|stop STATE_DIR" >&2; exit 2; }
[ $# -eq 2 ] || usage
state=$2

# The pid in STATE_DIR/pid, if that process is still our Xvfb (pids are reused).
running_pid() {
  local pid
  pid=$(cat "$state/pid" 2>/dev/null) || return 1
  [ -n "$pid" ] && tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null | grep -q '^Xvfb '
  echo "$pid"
}

stop_server() {
  local pid i
  pid=$(running_pid) || return 1
  kill "$pid" 2>/dev/null || true
  for i in $(seq 50); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.1
  done
  kill -9 "$pid" 2>/dev/null || true
}

start() {
  command -v Xvfb >/dev/null || { echo "xvfb.sh: Xvfb not found (Debian package xvfb)" >&2; exit 1; }
  mkdir -p "$state"
  stop_server || true  # a server left by an earlier run of this build tree
  rm -f "$state/display" "$state/display.new" "$state/pid"
  Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp \
    </dev/null >"$state/xvfb.log" 2>&1 3>"$state/display.new" &
  local pid=$! i
  echo "$pid" >"$state/pid"
  # -displayfd writes the number (and a newline) once the server accepts connections.
  for i in $(seq 100); do
    if grep -q '^[0-9]\+$' "$state/display.new" 2>/dev/null; then
      mv "$state/display.new" "$state/display"
      local owner=$PPID
      ( while kill -0 "$owner" 2>/dev/null && kill -0 "$pid" 2>/dev/null; do sleep 2; done
        kill -0 "$owner" 2>/dev/null || kill "$pid" 2>/dev/null ) </dev/null >/dev/null 2>&1 &
      echo "xvfb.sh: Xvfb (pid $pid) on display :$(cat "$state/display")"
      return 0
    fi
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  echo "xvfb.sh: Xvfb did not start within 10 s; its log:" >&2
  cat "$state/xvfb.log" >&2
  kill "$pid" 2>/dev/null || true
  exit 1
}

stop() {
  if stop_server; then
    echo "xvfb.sh: Xvfb stopped"
  else
    # The tests that needed it have failed already; say why here too.
    echo "xvfb.sh: no Xvfb was running (did it crash? its log:)" >&2
    cat "$state/xvfb.log" >&2 2>/dev/null || true
    exit 1
  fi
  rm -f "$state/display" "$state/pid"
}

case $1 in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac
