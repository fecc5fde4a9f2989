#!/usr/bin/env python3
"""Subdivision benchmark, the reference beside OpenMesh (run by bench/subdivision_run.sh).

usage: subdivision_bench.py BUILD_DIR MESH [RUNS]

For Loop and Catmull-Clark it runs, RUNS times (default 5) in turn after one warm-up of
each, one process per measurement: the reference through Ops without a journal, OpenMesh's
subdivider, and the reference with a journal attached. Each prints the scheme's own wall
and CPU time and the process's peak resident memory; the table shows their medians and
the medians of the run-by-run ratios to OpenMesh. Exit status 1 when a run failed, the
face counts differ, or a target was missed: for each scheme, the reference without a
journal at most 0.5x OpenMesh's CPU time and below its peak memory.
"""
import json
import os
import statistics
import subprocess
import sys

TIME_TARGET = 0.5  # the reference's CPU time / OpenMesh's, without a journal
MEMORY_TARGET = 1.0  # the same for peak memory (strictly below)


def measure(command):
    """The JSON line a benchmark program prints; raises when it fails."""
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed: {result.stderr.strip()}")
    return json.loads(result.stdout.strip().splitlines()[-1])


def main():
    build, mesh = sys.argv[1], sys.argv[2]
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    ours = os.path.join(build, "bench", "dgp_bench_subdivision_ours")
    openmesh = os.path.join(build, "bench", "dgp_bench_subdivision_openmesh")
    tunables = os.environ.get("GLIBC_TUNABLES")
    print(f"{runs} runs of each in turn after a warm-up; load average "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs"
          + (f"; GLIBC_TUNABLES={tunables}" if tunables else ""))
    print()
    print("| scheme | side | faces | wall (s) | CPU (s) | CPU / OpenMesh | peak (MB) "
          "| peak / OpenMesh |")
    print("| --- | --- | --- | ---: | ---: | ---: | ---: | ---: |")
    status = 0
    med = statistics.median
    for scheme, title in (("loop", "Loop"), ("catmull_clark", "Catmull-Clark")):
        sides = [("reference, Ops, no journal", [ours, scheme, mesh]),
                 ("OpenMesh", [openmesh, scheme, mesh]),
                 ("reference, Ops + journal", [ours, scheme, mesh, "--journal"])]
        for _, command in sides:
            measure(command)
        rows = [[measure(command) for _, command in sides] for _ in range(runs)]
        for i, (side, _) in enumerate(sides):
            runs_of = [row[i] for row in rows]
            cpu_ratio = med(r[i]["cpu_seconds"] / r[1]["cpu_seconds"] for r in rows)
            peak_ratio = med(r[i]["peak_kib"] / r[1]["peak_kib"] for r in rows)
            faces = {(r["faces_in"], r["faces_out"]) for r in runs_of}
            mark = ""
            if faces != {(rows[0][1]["faces_in"], rows[0][1]["faces_out"])}:
                mark = " (face counts differ from OpenMesh's)"
                status = 1
            if i == 0 and cpu_ratio > TIME_TARGET:
                mark += f" (time target {TIME_TARGET}x missed)"
                status = 1
            if i == 0 and peak_ratio >= MEMORY_TARGET:
                mark += " (memory not below OpenMesh's)"
                status = 1
            f_in, f_out = sorted(faces)[0]
            print(f"| {title} | {side} | {f_in:,} -> {f_out:,} | "
                  f"{med(r['seconds'] for r in runs_of):.3f} | "
                  f"{med(r['cpu_seconds'] for r in runs_of):.3f} | {cpu_ratio:.2f}x | "
                  f"{med(r['peak_kib'] for r in runs_of) / 1024:.0f} | {peak_ratio:.2f}x{mark} |")
    return status


if __name__ == "__main__":
    sys.exit(main())
