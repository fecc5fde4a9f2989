#!/usr/bin/env python3
"""Prints the tables of the local-operation benchmarks from Google Benchmark JSON.

Usage: summarize_local_ops.py RESULTS.json
Benchmarks are named task/side/dataset (see local_ops.cpp, local_ops_journal.cpp). Each
figure is the median over the repetitions of the per-repetition median iteration
(counters median_ns for wall-clock time, cpu_ns for this thread's CPU time). Targets are
judged on CPU time, which other processes on the machine do not inflate; wall-clock time
is printed beside it.
Exit status: 0 when every target is met, 1 when a target is missed or a benchmark failed.
"""
import json
import sys

OPS = ["flip", "split", "collapse", "triangulate"]
SMALL, LARGE, SPREAD = "grid10k", "grid1M", "grid1M-spread"
PATCH_SMALL, PATCH_LARGE = "grid10k-patch", "grid1M-patch"
# dataset -> the 10k dataset its "vs 10k" ratio divides by, and that ratio's target (None:
# informational). grid1M-spread's edges are spread over 70 MB, so it adds memory latency.
SCALE = {LARGE: (SMALL, 1.5), PATCH_LARGE: (PATCH_SMALL, 1.5), SPREAD: (SMALL, None)}


def key_of(entry):
    parts = entry.get("run_name", entry["name"]).split("/")
    return tuple(parts[:3]) if len(parts) >= 3 else None


def collect(benchmarks):
    """(task, side, dataset) -> the median aggregate (or the single run)."""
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


def get(found, key, counter):
    entry = found.get(key)
    return None if entry is None or counter not in entry else float(entry[counter])


def ns(x):
    return "-" if x is None else ("%.0f ns" % x if x < 1e5 else "%.1f ms" % (x / 1e6))


def ratio(a, b):
    return None if a is None or not b else a / b


def fmt_ratio(r):
    return "-" if r is None else "%.2f" % r


def verdict(r, target):
    return "-" if r is None else ("yes" if r <= target else "NO")


def print_table(header, rows):
    widths = [max(len(r[i]) for r in rows + [header]) for i in range(len(header))]
    line = lambda r: "  ".join(c.ljust(w) if i == 0 else c.rjust(w)
                               for i, (c, w) in enumerate(zip(r, widths)))
    print(line(header))
    print(line(["-" * w for w in widths]))
    for r in rows:
        print(line(r))
    print()


def op_rows(found):
    """Per operation: ours at 10k and 1M (CPU), the 1M/10k ratio, OpenMesh beside it."""
    rows, missed = [], False
    for op in OPS:
        for dataset in (SMALL, LARGE, PATCH_SMALL, PATCH_LARGE, SPREAD):
            ours = get(found, (op, "ours", dataset), "cpu_ns")
            if ours is None:
                continue  # grid1M-spread runs only with DGP_BENCH_SPREAD=1
            wall = get(found, (op, "ours", dataset), "median_ns")
            om = get(found, (op, "openmesh", dataset), "cpu_ns")
            base, scale_target = SCALE.get(dataset, (None, None))
            scale = ratio(ours, get(found, (op, "ours", base), "cpu_ns")) if base else None
            om_scale = ratio(om, get(found, (op, "openmesh", base), "cpu_ns")) if base else None
            vs = ratio(ours, om)
            row = [op, dataset, ns(ours), ns(wall), ns(om), fmt_ratio(vs),
                   verdict(vs, 1.0) if om is not None else "-", fmt_ratio(scale),
                   verdict(scale, scale_target) if scale_target else "-", fmt_ratio(om_scale)]
            missed |= row[6] == "NO" or row[8] == "NO"
            rows.append(row)
    return rows, missed


def journal_rows(found):
    rows, missed = [], False
    for dataset in ("grid100k", "grid10k"):
        entry = found.get(("journal", "interleaved", dataset))
        if entry is None:
            continue
        r = float(entry["ratio_journal_raw"])
        target = dataset == "grid100k"
        rows.append(["interleaved, " + dataset, ns(float(entry["raw_cpu_ns"])),
                     ns(float(entry["ops_cpu_ns"])), ns(float(entry["journal_cpu_ns"])),
                     "%.2f" % float(entry["ratio_ops_raw"]), "%.2f" % r,
                     verdict(r, 2.0) if target else "-"])
        missed |= target and r > 2.0
    sides = [get(found, ("journal", s, "grid100k"), "cpu_ns") for s in ("raw", "ops", "ops_journal")]
    if sides[0] is not None:
        rows.append(["separate runs, grid100k", ns(sides[0]), ns(sides[1]), ns(sides[2]),
                     fmt_ratio(ratio(sides[1], sides[0])), fmt_ratio(ratio(sides[2], sides[0])), "-"])
    return rows, missed


def main(path):
    with open(path) as f:
        results = json.load(f)
    found, errors = collect(results.get("benchmarks", []))
    ctx = results.get("context", {})
    load = ctx.get("load_avg", [])
    reps = max([int(e.get("repetitions", 1)) for e in found.values()] or [1])
    print("medians of %d repetitions; %s CPUs, load average %s" % (
        reps, ctx.get("num_cpus", "?"), " ".join("%.2f" % x for x in load)))
    if load and load[0] > float(ctx.get("num_cpus", 1)):
        print("warning: the machine was busy; wall-clock figures are noisy, targets use CPU time")
    print()
    rows, missed = op_rows(found)
    print("Per operation (batches of 200 edges or faces; grid1M and grid10k draw them from "
          "5,000 vertices, -patch from one compact patch, grid1M-spread from the whole mesh)")
    print_table(["op", "dataset", "ours CPU", "ours wall", "OpenMesh CPU", "ours/OM",
                 "<= 1?", "vs 10k", "<= 1.5?", "OM vs 10k"], rows)
    jrows, jmissed = journal_rows(found)
    print("Journal: a random flip/split/collapse sequence of 10,000 operations, per operation")
    print_table(["run", "raw", "Ops", "Ops + journal", "Ops/raw", "journal/raw", "<= 2?"], jrows)
    seek_cpu = get(found, ("seek", "ours", "grid100k"), "cpu_ns")
    seek_wall = get(found, ("seek", "ours", "grid100k"), "median_ns")
    seek_ok = seek_cpu is not None and seek_cpu < 50e6
    if seek_cpu is not None:
        entry = found[("seek", "ours", "grid100k")]
        print("Seek 10,000 steps back to step 0 and forth again, grid100k: %s CPU, %s wall "
              "(target < 50 ms: %s); %.0f bytes per step" % (
                  ns(seek_cpu), ns(seek_wall), "yes" if seek_ok else "NO",
                  float(entry.get("bytes_per_step", 0))))
    for e in errors:
        print("FAILED " + e)
    return 1 if missed or jmissed or not seek_ok or errors else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
