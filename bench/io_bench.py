#!/usr/bin/env python3
"""Whole-process mesh I/O benchmark, ours beside OpenMesh (run by bench/io_run.sh).

usage: io_bench.py BUILD_DIR DATA_DIR [RUNS]

For each format (OFF, OBJ, binary PLY) of DATA_DIR/grid1M.*, it runs each pair of commands
RUNS times (default 5) in turn, ours then OpenMesh's, and prints the medians of wall time,
CPU time (user + system) and peak resident memory, each from the process's own rusage, and
the medians of the per-run ratios (ours / OpenMesh). The targets are checked on the
`dgp validate` and `dgp convert` rows, the time target on CPU time:
on a machine shared with other jobs, wall time mostly measures the load. Exit status 1 when
a command failed or a target was missed.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

TIME_RATIO_TARGET = 0.5  # dgp validate vs OpenMesh read + build, dgp convert vs read + write
MEMORY_RATIO_TARGET = 1.3


def measure(command):
    """(wall seconds, CPU seconds, peak KiB) of one run; raises when the command fails."""
    start = time.perf_counter()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    stderr = child.stderr.read()
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    if os.waitstatus_to_exitcode(status) != 0:
        raise RuntimeError(f"{' '.join(command)} failed: {stderr.decode().strip()}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss


def paired(ours, theirs, runs):
    """Medians of both sides and of the run-by-run ratios, after one warm-up of each."""
    measure(ours)
    measure(theirs)
    rows = [(measure(ours), measure(theirs)) for _ in range(runs)]
    med = statistics.median
    return {
        "ours": [med(a[i] for a, _ in rows) for i in range(3)],
        "theirs": [med(b[i] for _, b in rows) for i in range(3)],
        "ratio": [med(a[i] / max(b[i], 1e-3) for a, b in rows) for i in range(3)],
    }


def main():
    build, data = sys.argv[1], sys.argv[2]
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    dgp = os.path.join(build, "src", "cli", "dgp")
    ours_read = os.path.join(build, "bench", "dgp_bench_io_ours")
    openmesh = os.path.join(build, "bench", "dgp_bench_io_openmesh")
    formats = [("OFF", "grid1M.off"), ("OBJ", "grid1M.obj"), ("PLY binary", "grid1M.ply")]
    load = os.getloadavg()[0]
    print(f"{runs} runs of each command in turn after a warm-up; load average {load:.1f} "
          f"on {os.cpu_count()} CPUs")
    print()
    print("| format | what | ours wall (s) | OpenMesh wall (s) | wall ratio | ours CPU (s) "
          "| OpenMesh CPU (s) | CPU ratio | ours (MB) | OpenMesh (MB) | memory ratio |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    status = 0
    with tempfile.TemporaryDirectory() as out_dir:
        for name, file in formats:
            path = os.path.join(data, file)
            out = os.path.join(out_dir, "out" + os.path.splitext(file)[1])
            cases = [
                ("read + build", [ours_read, path], [openmesh, path], False),
                ("`dgp validate`", [dgp, "validate", path], [openmesh, path], True),
                ("`dgp convert` from PLY",
                 [dgp, "convert", os.path.join(data, "grid1M.ply"), out],
                 [openmesh, os.path.join(data, "grid1M.ply"), out], True),
            ]
            for what, ours, theirs, is_target in cases:
                r = paired(ours, theirs, runs)
                mark = ""
                if is_target and (r["ratio"][1] > TIME_RATIO_TARGET or
                                  r["ratio"][2] > MEMORY_RATIO_TARGET):
                    mark = " (target missed)"
                    status = 1
                print(f"| {name} | {what} | {r['ours'][0]:.3f} | {r['theirs'][0]:.3f} | "
                      f"{r['ratio'][0]:.2f}x | {r['ours'][1]:.3f} | {r['theirs'][1]:.3f} | "
                      f"{r['ratio'][1]:.2f}x | {r['ours'][2] / 1024:.0f} | "
                      f"{r['theirs'][2] / 1024:.0f} | {r['ratio'][2]:.2f}x{mark} |")
    print()
    print(f"load average {os.getloadavg()[0]:.1f} at the end")
    return status


if __name__ == "__main__":
    sys.exit(main())
