#!/usr/bin/env python3
"""Prints the side-by-side table of the foundation benchmarks from Google Benchmark JSON.

Usage: summarize.py RESULTS.json
Benchmarks are named task/side/dataset (see foundation.cpp). Times are medians over the
repetitions; ratio is ours / OpenMesh (below 1 means ours is faster or smaller).
Exit status: 0 when every target is met, 1 when a target is missed or a benchmark failed.
"""
import json
import sys

# (label, task, our side, OpenMesh side, value, target ratio or None)
ROWS = [
    ("build from soup (OpenMesh: add loops)", "build", "ours", "openmesh", "time", None),
    ("build from soup (OpenMesh: reserve + add loops)", "build", "ours", "openmesh_reserve", "time", None),
    ("validate(ours) vs one OpenMesh traversal", "validate", "ours", None, "time", 3.0),
    ("traversal: voh/outgoing + fv/vertices", "traverse", "ours", "openmesh", "time", None),
    ("garbage_collection (~10% faces deleted)", "gc", "ours", "openmesh", "time", None),
    ("bytes/face, formula (OpenMesh no status)", "memory", "ours", "openmesh", "bytes_per_face_formula", None),
    ("bytes/face, formula (OpenMesh + status)", "memory", "ours", "openmesh_status", "bytes_per_face_formula", None),
    ("bytes/face, heap    (OpenMesh no status)", "memory", "ours", "openmesh", "bytes_per_face_heap", None),
    ("bytes/face, heap    (OpenMesh + status)", "memory", "ours", "openmesh_status", "bytes_per_face_heap", None),
]


def key_of(entry):
    parts = entry.get("run_name", entry["name"]).split("/")
    return tuple(parts[:3]) if len(parts) >= 3 else None


def collect(benchmarks):
    """(task, side, dataset) -> entry: the median aggregate, or the single run."""
    found, errors = {}, []
    for entry in benchmarks:
        key = key_of(entry)
        if key is None:
            continue
        if entry.get("error_occurred"):
            errors.append("%s: %s" % ("/".join(key), entry.get("error_message", "failed")))
            continue
        if entry.get("run_type") == "aggregate" and entry.get("aggregate_name") != "median":
            continue
        if entry.get("run_type") == "aggregate" or key not in found:
            found[key] = entry
    return found, errors


def value(entry, what):
    if entry is None:
        return None
    if what == "time":
        return float(entry["real_time"])  # median, in the benchmark's unit (ms)
    return float(entry[what]) if what in entry else None


def cpu_ratio(ours, om, task):
    """Ours / OpenMesh in CPU time: steadier than wall time on a busy machine. Only for the
    benchmarks timed by real time (manual-time ones count their setup as CPU time)."""
    if task not in ("validate", "traverse") or ours is None or om is None:
        return "-"
    return "%.2f" % (float(ours["cpu_time"]) / float(om["cpu_time"]))


def fmt(x, what):
    if x is None:
        return "-"
    return "%.1f ms" % x if what == "time" else "%.1f B" % x


def table_rows(found, dataset):
    missed = False
    for label, task, ours_side, om_side, what, target in ROWS:
        ours = value(found.get((task, ours_side, dataset)), what)
        # The validator is compared with OpenMesh's traversal of the same mesh.
        om_key = (task, om_side, dataset) if om_side else ("traverse", "openmesh", dataset)
        om = value(found.get(om_key), what)
        ratio = ours / om if ours is not None and om else None
        cpu = cpu_ratio(found.get((task, ours_side, dataset)), found.get(om_key), task)
        met = "-"
        if target is not None and ratio is not None:
            met = "yes" if ratio <= target else "NO"
            missed |= ratio > target
        yield [label, dataset, fmt(ours, what), fmt(om, what),
               "-" if ratio is None else "%.2f" % ratio, cpu,
               "-" if target is None else "<= %.1fx" % target, met], missed


def main(path):
    with open(path) as f:
        results = json.load(f)
    found, errors = collect(results.get("benchmarks", []))
    datasets = sorted({k[2] for k in found}, key=lambda d: (d != "grid1M", d))
    header = ["benchmark", "dataset", "ours", "OpenMesh", "ratio", "ratio (CPU)", "target", "met?"]
    rows, missed = [], False
    for dataset in datasets:
        for row, row_missed in table_rows(found, dataset):
            rows.append(row)
            missed |= row_missed
    widths = [max(len(r[i]) for r in rows + [header]) for i in range(len(header))]
    line = lambda r: "  ".join(c.ljust(w) if i < 2 else c.rjust(w)
                               for i, (c, w) in enumerate(zip(r, widths)))
    ctx = results.get("context", {})
    load = ctx.get("load_avg", [])
    reps = max([int(e.get("repetitions", 1)) for e in found.values()] or [1])
    print("medians of %d repetitions (wall-clock); %s CPUs, load average %s" % (
        reps, ctx.get("num_cpus", "?"), " ".join("%.2f" % x for x in load)))
    if load and load[0] > float(ctx.get("num_cpus", 1)):
        print("warning: the machine was busy; wall-clock figures are noisy, see ratio (CPU)")
    print(line(header))
    print(line(["-" * w for w in widths]))
    for r in rows:
        print(line(r))
    for e in errors:
        print("FAILED " + e)
    return 1 if missed or errors else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
