#!/usr/bin/env python3
"""Summary of batch results (scripts/batch.py): the paper-style table, a per-mesh table and plots.

Usage: scripts/summarize.py RESULTS.jsonl [MORE.jsonl ...] [--out DIR] [--title TEXT]

Writes DIR/summary.md (default DIR: summary/ next to the first results file) with, for each set of
tool options in the results, the counts by exit status, the table of the paper's section 8 (meshes,
success, all soft constraints met at 1e-10, worst soft error above 0.01 rad, fallbacks taken, mean
linear solves, median and max time, peak memory) with the count of maps whose symmetric Dirichlet p99
is at most 10 (the pipeline's quality target), the slowest meshes and one row per mesh; and, when
matplotlib can be imported (Debian's python3-matplotlib, in /usr/bin/python3), the histograms
time_per_face_count.png, linear_solves.png, symmetric_dirichlet_p99.png and soft_alignment_error.png.
Several results files (a list split across machines) are read as one.
"""
import argparse
import json
import math
import os
import sys

EXIT_NAMES = {0: "map", 1: "usage", 2: "invalid input", 3: "failure", 4: "map above tolerance",
              "timeout": "timed out", "error": "tool did not start"}
SOFT_TOLERANCE = 1e-10
LARGE_SOFT_ERROR = 0.01
QUALITY_TARGET = 10.  # the pipeline's quality_target: symmetric Dirichlet p99 of a map good enough to keep


def load(paths):
    """The records of the results files; the last record of a (mesh, options) pair wins."""
    records = {}
    for path in paths:
        with open(path) as f:
            for number, line in enumerate(f, 1):
                line = line.strip()
                if not line:
                    continue
                try:
                    r = json.loads(line)
                except ValueError:
                    print("summarize: %s:%d: not a JSON line, skipped" % (path, number), file=sys.stderr)
                    continue
                records[(r.get("mesh"), tuple(r.get("options", [])))] = r
    return list(records.values())


def get(record, *keys):
    """record["report"][k0][k1]..., or None."""
    value = record.get("report")
    for k in keys:
        if not isinstance(value, dict) or k not in value:
            return None
        value = value[k]
    return value


def median(values):
    values = sorted(values)
    if not values:
        return None
    n = len(values)
    return values[n // 2] if n % 2 else 0.5 * (values[n // 2 - 1] + values[n // 2])


def seconds(value):
    return "%.2f" % value if isinstance(value, (int, float)) else "–"


def fmt(value, digits=3):
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value == 0:
            return "0"
        if math.isinf(value):
            return "inf"
        if abs(value) >= 1e4 or abs(value) < 1e-2:
            return "%.*g" % (digits, value)
        return "%.*g" % (max(digits, 3), value)
    return str(value)


def paper_table(records):
    """The counts and statistics of the paper's table, as a dict (also used by the tests)."""
    maps = [r for r in records if r.get("exit") == 0]
    soft_met = [r for r in maps if (get(r, "layout", "soft_misaligned") or 0) == 0 and
                not ((get(r, "layout", "soft_max_error") or 0) > SOFT_TOLERANCE)]
    large_soft = [r for r in records if (get(r, "layout", "soft_max_error") or 0) > LARGE_SOFT_ERROR]
    fallbacks = [r for r in records if get(r, "solve", "fallbacks")]
    solves = [get(r, "solve", "linear_solves") for r in records if get(r, "solve", "linear_solves") is not None]
    times = [r["seconds"] for r in records if isinstance(r.get("seconds"), (int, float))]
    memory = [r["peak_memory_mb"] for r in records if isinstance(r.get("peak_memory_mb"), (int, float))]
    return {
        "meshes": len(records),
        "success": len(maps),
        "map_above_tolerance": sum(1 for r in records if r.get("exit") == 4),
        "all_soft_met": len(soft_met),
        "soft_error_above_0.01": len(large_soft),
        "fallbacks": len(fallbacks),
        "mean_linear_solves": (sum(solves) / len(solves)) if solves else None,
        "median_seconds": median(times),
        "max_seconds": max(times) if times else None,
        "median_peak_memory_mb": median(memory),
        "max_peak_memory_mb": max(memory) if memory else None,
        "p99_at_most_target": sum(1 for r in maps if meets_quality_target(r)),
    }


def meets_quality_target(record):
    """Whether the run's map has a symmetric Dirichlet p99 of at most QUALITY_TARGET."""
    p99 = get(record, "quality", "symmetric_dirichlet_p99")
    return isinstance(p99, (int, float)) and p99 <= QUALITY_TARGET


def exit_counts(records):
    counts = {}
    for r in records:
        counts[r.get("exit")] = counts.get(r.get("exit"), 0) + 1
    return counts


def section(records, title, plot_dir, plot_prefix):
    lines = ["## %s" % title, ""]
    counts = exit_counts(records)
    lines += ["| exit | meaning | meshes |", "|---|---|---|"]
    for code in sorted(counts, key=str):
        lines.append("| %s | %s | %d |" % (code, EXIT_NAMES.get(code, str(code)), counts[code]))
    lines.append("")
    t = paper_table(records)
    lines += ["| meshes | success | all soft met (1e-10) | soft error > 0.01 | fallbacks | mean linear solves | "
              "median time (s) | max time (s) | peak memory (MB, median / max) | maps with p99 ≤ %g |" % QUALITY_TARGET,
              "|---|---|---|---|---|---|---|---|---|---|",
              "| %d | %d (%.1f%%) | %d | %d | %d | %s | %s | %s | %s / %s | %d |" % (
                  t["meshes"], t["success"], 100. * t["success"] / max(1, t["meshes"]), t["all_soft_met"],
                  t["soft_error_above_0.01"], t["fallbacks"], fmt(t["mean_linear_solves"]), seconds(t["median_seconds"]),
                  seconds(t["max_seconds"]), fmt(t["median_peak_memory_mb"]), fmt(t["max_peak_memory_mb"]),
                  t["p99_at_most_target"]), ""]

    others = sorted((r for r in records if r.get("exit") not in (0, 2)), key=lambda r: r.get("name", ""))
    if others:
        lines += ["Not mapped within tolerance (every exit but 0 and 2):", "",
                  "| mesh | exit | seconds | message |", "|---|---|---|---|"]
        for r in others:
            lines.append("| %s | %s | %s | %s |" % (r.get("name"), r.get("exit"), seconds(r.get("seconds")),
                                                   (r.get("message") or "").replace("|", "/")))
        lines.append("")
    slowest = sorted((r for r in records if isinstance(r.get("seconds"), (int, float))), key=lambda r: -r["seconds"])[:5]
    if slowest:
        lines += ["Slowest meshes: " + ", ".join("%s %s s (%s faces)" % (r.get("name"), seconds(r["seconds"]), fmt(r.get("faces")))
                                               for r in slowest), ""]

    lines += ["| mesh | faces | exit | seconds | MB | linear solves | fallbacks | seam error | cone error | hard error | "
              "soft met / misaligned | soft error | sym. Dirichlet p99 | min uv angle (°) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in sorted(records, key=lambda r: r.get("name", "")):
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r.get("name"), fmt(r.get("faces")), r.get("exit"), seconds(r.get("seconds")), fmt(r.get("peak_memory_mb")),
            fmt(get(r, "solve", "linear_solves")), len(get(r, "solve", "fallbacks") or []) or "–",
            fmt(get(r, "layout", "max_seam_error"), 2), fmt(get(r, "layout", "max_cone_error"), 2),
            fmt(get(r, "layout", "hard_max_error"), 2),
            "%s / %s" % (fmt(get(r, "layout", "soft_met")), fmt(get(r, "layout", "soft_misaligned"))),
            fmt(get(r, "layout", "soft_max_error"), 2), fmt(get(r, "quality", "symmetric_dirichlet_p99")),
            fmt(get(r, "quality", "min_uv_angle_degrees"), 2)))
    lines.append("")
    with_quads = [r for r in records if isinstance(get(r, "quads"), dict)]
    if with_quads:
        # the runs with --quads: the quad mesh's checks and shape (manual: section PennerQuadMesh)
        valid = sum(1 for r in with_quads if get(r, "quads", "valid"))
        lines += ["Quad meshes (`--quads`): %d of %d valid." % (valid, len(with_quads)), "",
                  "| mesh | faces | quads | valid | irregular (valence × count) | feature edges (hard) | Hausdorff / diagonal | "
                  "min corner angle (°) | aspect ratio p99 | integer-grid p99 | quads s |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in sorted(with_quads, key=lambda r: r.get("name", "")):
            by_valence = get(r, "quads", "irregular_by_valence") or {}
            lines.append("| %s | %s | %s | %s | %s | %s (%s) | %s | %s | %s | %s | %s |" % (
                r.get("name"), fmt(r.get("faces")), fmt(get(r, "quads", "quads")), "yes" if get(r, "quads", "valid") else "NO",
                ", ".join("%s × %s" % (k, n) for k, n in sorted(by_valence.items(), key=lambda x: int(x[0]))) or "–",
                fmt(get(r, "quads", "feature_edges")), fmt(get(r, "quads", "hard_edges")),
                fmt(get(r, "quads", "hausdorff_over_diagonal"), 2), fmt(get(r, "quads", "min_angle_degrees"), 2),
                fmt(get(r, "quads", "aspect_ratio_p99")), fmt(get(r, "integer_grid_map", "symmetric_dirichlet_p99")),
                seconds(get(r, "quads", "seconds"))))
        lines.append("")
    images = plots(records, plot_dir, plot_prefix)
    for name, caption in images:
        lines += ["![%s](%s)" % (caption, name), ""]
    return lines


def plots(records, folder, prefix):
    """The histograms as PNG files; [] without matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return []
    made = []

    def save(fig, name, caption):
        fig.tight_layout()
        path = os.path.join(folder, prefix + name)
        fig.savefig(path, dpi=100)
        plt.close(fig)
        made.append((os.path.basename(path), caption))

    timed = [(r["faces"], r["seconds"], r.get("exit")) for r in records
             if isinstance(r.get("faces"), int) and r["faces"] > 0 and isinstance(r.get("seconds"), (int, float))]
    if timed:
        fig, ax = plt.subplots(figsize=(6, 4))
        for code, colour in ((0, "tab:blue"), (4, "tab:orange"), (3, "tab:red"), ("timeout", "black"), (2, "tab:gray")):
            pts = [(f, s) for f, s, e in timed if e == code]
            if pts:
                ax.scatter([p[0] for p in pts], [max(p[1], 1e-3) for p in pts], s=12, c=colour,
                           label="%s (%d)" % (EXIT_NAMES.get(code, code), len(pts)))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("faces")
        ax.set_ylabel("wall time (s)")
        ax.legend(fontsize=8)
        ax.set_title("time per face count")
        save(fig, "time_per_face_count.png", "time per face count")

    def histogram(values, name, xlabel, title, log=False):
        values = [v for v in values if isinstance(v, (int, float)) and math.isfinite(v) and (v > 0 or not log)]
        if not values:
            return
        fig, ax = plt.subplots(figsize=(6, 4))
        if log:
            lo, hi = math.log10(min(values)), math.log10(max(values))
            bins = [10 ** (lo + (hi - lo + 1e-9) * k / 30) for k in range(31)]
            ax.set_xscale("log")
        else:
            bins = 30
        ax.hist(values, bins=bins, color="tab:blue")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("meshes")
        ax.set_title(title + " (%d meshes)" % len(values))
        save(fig, name, title)

    histogram([get(r, "solve", "linear_solves") for r in records], "linear_solves.png", "linear solves", "linear solves")
    histogram([get(r, "quality", "symmetric_dirichlet_p99") for r in records], "symmetric_dirichlet_p99.png",
              "symmetric Dirichlet energy, area-weighted 99th percentile (4: isometric)", "symmetric Dirichlet p99", log=True)
    histogram([get(r, "layout", "soft_max_error") for r in records], "soft_alignment_error.png",
              "largest soft-feature alignment error (rad), meshes with one above 0", "soft alignment error", log=True)
    return made


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("results", nargs="+")
    parser.add_argument("--out", default="")
    parser.add_argument("--title", default="Batch results")
    args = parser.parse_args(argv)
    records = load(args.results)
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.results[0])), "summary")
    os.makedirs(out, exist_ok=True)
    groups = {}
    for r in records:
        groups.setdefault(tuple(r.get("options", [])), []).append(r)
    lines = ["# %s" % args.title, "", "%d runs from %s." % (len(records), ", ".join(args.results)), ""]
    for k, (options, mine) in enumerate(sorted(groups.items())):
        title = "options: " + (" ".join(options) if options else "(defaults)")
        lines += section(mine, title, out, "" if len(groups) == 1 else "set%d_" % (k + 1))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write(text)
    print("summarize: %s written (%d runs, %d option sets)" % (os.path.join(out, "summary.md"), len(records), len(groups)))
    return 0


if __name__ == "__main__":
    from system_python import rerun_with_system_python
    rerun_with_system_python(["matplotlib"])
    sys.exit(main())
