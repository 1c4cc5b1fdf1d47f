#!/usr/bin/env python3
"""The tables of the scale benchmark (scale.sh) from scripts/batch.py results.

Usage: scale_table.py RESULTS.jsonl

One Markdown row per mesh, in file order: faces, feature edges, exit status, whether the run on the
refined input happened (and was kept), faces out, p99 symmetric Dirichlet, the map's validity
(inverted triangles, largest hard feature error), linear solves, wall seconds and peak MB (measured
by batch.py); then one row per mesh with the seconds of each stage and the peak memory at its end
(the tool's `timings` and `peak_memory_mb`); then, per source mesh, how the time and the memory grow
with the faces between consecutive sizes (the exponent a of cost ~ faces^a). Standard library only.
"""
import math
import re
import sys

from report_table import fmt, get, read_results

STAGES = ("input", "features", "field", "solve", "layout", "stitching", "simplification", "validation", "optimization")


def name(record):
    path = record.get("mesh", record.get("name", "?"))
    return re.sub(r"\.(off|obj|ply|stl)$", "", path.split("/")[-1])


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 1
    rows = read_results(argv[1])
    print("| mesh | faces | feature edges | exit | refined run (kept) | faces out | p99 | inverted | hard error |"
          " linear solves | s | MB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        second = get(r, "input_refinement")
        solves = get(r, "solve", "linear_solves")
        print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            name(r), fmt(get(r, "input", "faces")), fmt(get(r, "features", "feature_edges")), r.get("exit"),
            "no" if second is None else "yes (%s)" % fmt(second.get("kept")), fmt(get(r, "layout", "faces")),
            fmt(get(r, "quality", "symmetric_dirichlet_p99")), fmt(get(r, "layout", "inverted")),
            fmt(get(r, "layout", "hard_max_error")), fmt(solves), fmt(r.get("seconds"), 4), fmt(r.get("peak_memory_mb"), 4)))
    print("\nSeconds of each stage / peak MB at its end (the run on the refined input included):\n")
    print("| mesh | " + " | ".join(STAGES) + " |")
    print("|---|" + "---|" * len(STAGES))
    for r in rows:
        cells = []
        for stage in STAGES:
            seconds, mb = get(r, "timings", stage), get(r, "peak_memory_mb", stage)
            cells.append("-" if seconds is None and mb is None else "%s / %s" % (fmt(seconds), fmt(mb, 4)))
        print("| %s | %s |" % (name(r), " | ".join(cells)))
    print("\nGrowth between consecutive sizes of one source mesh (cost ~ faces^a):\n")
    print("| from | to | a (seconds) | a (peak MB) |")
    print("|---|---|---|---|")
    by_source = {}
    for r in rows:
        if r.get("exit") != 0 or not get(r, "input", "faces"):
            continue
        by_source.setdefault(re.sub(r"_x\d+$", "", name(r)), []).append(r)
    for source, runs in by_source.items():
        runs.sort(key=lambda r: get(r, "input", "faces"))
        for a, b in zip(runs, runs[1:]):
            ratio = math.log(get(b, "input", "faces") / get(a, "input", "faces"))
            growth = lambda key: math.log(b[key] / a[key]) / ratio if a.get(key) and b.get(key) else None
            print("| %s | %s | %s | %s |" % (name(a), name(b), fmt(growth("seconds")), fmt(growth("peak_memory_mb"))))
    print("\n%d of %d exited 0" % (sum(r.get("exit") == 0 for r in rows), len(rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
