#!/usr/bin/env python3
"""Prints the side-by-side table of the query benchmarks from Google Benchmark JSON.

Usage: query_summarize.py RESULTS.json
Benchmarks are named task/side/dataset (see query.cpp). Times are medians over the
repetitions, wall clock; ratio is ours / CGAL (below 1 means ours is faster).
Targets: build no slower than CGAL's tree plus the kd-tree its nearest-point queries use,
nearest-point queries within 1.5x. Exit status 1 when a target is missed or a run failed.
"""
import json
import os
import sys

# (label, task, CGAL side, target ratio or None)
ROWS = [
    ("build: ours vs CGAL tree + kd-tree", "build", "cgal_tree_kd", 1.0),
    ("build: ours vs CGAL tree alone", "build", "cgal_tree", None),
    ("nearest point, points in the box", "closest_box", "cgal", 1.5),
    ("nearest point, points near the surface", "closest_surface", "cgal", 1.5),
]


def medians(benchmarks):
    found, errors = {}, []
    for entry in benchmarks:
        parts = entry.get("run_name", entry["name"]).split("/")
        if len(parts) < 3:
            continue
        key = tuple(parts[:3])
        if entry.get("error_occurred"):
            errors.append("%s: %s" % ("/".join(key), entry.get("error_message", "failed")))
        elif entry.get("aggregate_name", "median") == "median":
            found[key] = entry
    return found, errors


def main(path):
    with open(path) as f:
        data = json.load(f)
    found, errors = medians(data["benchmarks"])
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else 0.0
    cpus = data.get("context", {}).get("num_cpus", os.cpu_count() or 1)
    if load > cpus:
        print("warning: load average %.1f exceeds %d CPUs; wall-clock times are inflated" % (load, cpus))
    datasets = sorted({key[2] for key in found})
    ok = not errors
    print("%-42s %-10s %12s %12s %7s %8s %8s" % ("", "dataset", "ours ms", "CGAL ms", "ratio", "CPU rt", "target"))
    for dataset in datasets:
        for label, task, other, target in ROWS:
            ours, cgal = found.get((task, "ours", dataset)), found.get((task, other, dataset))
            if not ours or not cgal:
                continue
            ratio = ours["real_time"] / cgal["real_time"]
            cpu_ratio = ours["cpu_time"] / cgal["cpu_time"]
            missed = target is not None and ratio > target
            ok = ok and not missed
            print("%-42s %-10s %12.1f %12.1f %7.2f %8.2f %8s%s" % (
                label, dataset, ours["real_time"], cgal["real_time"], ratio, cpu_ratio,
                "-" if target is None else "<= %.1f" % target, "  MISSED" if missed else ""))
    for error in errors:
        print("error: " + error)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
