#!/usr/bin/env python3
"""The table of the noisy-sphere benchmark (noisy_spheres.sh) from scripts/batch.py results.

Usage: noisy_spheres_table.py RESULTS.jsonl

One Markdown row per mesh, in file order: faces, noise, seed, exit status, feature edges (hard, soft),
cones, targets below their minimum and how they were resolved (by a correction, by dropping a feature
edge), soft edges met, p99 symmetric Dirichlet, the map's validity (inverted triangles, largest hard
feature error), seconds and peak MB; then how many exited 0. Standard library only.
"""
import re
import sys

from report_table import fmt, get, read_results


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 1
    rows = read_results(argv[1])
    print("| faces | noise | seed | exit | feature edges (hard, soft) | cones | below min: corrected, dropped, left |"
          " soft met | p99 | inverted | hard error | s | MB |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    mapped = 0
    for r in rows:
        m = re.search(r"noisy_sphere_(\d+)_([\d.]+)pct_seed(\d+)", r.get("name", r.get("mesh", "")))
        faces, noise, seed = (m.group(1), m.group(2) + "%", m.group(3)) if m else (r.get("faces"), "?", "?")
        mapped += r.get("exit") == 0
        soft_met = get(r, "layout", "soft_met")
        print("| %s | %s | %s | %s | %s (%s, %s) | %s | %s: %s, %s, %s | %s | %s | %s | %s | %s | %s |" % (
            faces, noise, seed, r.get("exit"), fmt(get(r, "features", "feature_edges")), fmt(get(r, "features", "hard")),
            fmt(get(r, "features", "soft")), fmt(get(r, "field", "cones")), fmt(get(r, "field", "below_minimum")),
            fmt(get(r, "field", "resolved_by_correction")), fmt(get(r, "field", "resolved_by_dropping")),
            fmt(get(r, "field", "unresolved")), fmt(soft_met), fmt(get(r, "quality", "symmetric_dirichlet_p99")),
            fmt(get(r, "layout", "inverted")), fmt(get(r, "layout", "hard_max_error")), fmt(r.get("seconds")),
            fmt(r.get("peak_memory_mb"))))
    print("\n%d of %d exited 0" % (mapped, len(rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
