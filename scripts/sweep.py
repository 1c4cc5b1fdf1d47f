#!/usr/bin/env python3
"""Sweep of a mesh folder (CGAL's data set by default): scripts/batch.py once per mode (a feature mode
of the tool's --features, or `quads`: --features auto --quads, the quad mesh), then
scripts/summarize.py, whose summary gives per mode the counts by exit status, the maps with
symmetric Dirichlet p99 at most 10, and every run that ended with anything but 0 (a map) or 2
(invalid input), with its reason. A rerun resumes the results file --out (the meshes already in it
are not run again) unless --fresh starts a new one.

Usage: scripts/sweep.py [--tool PATH] [--data DIR] [--modes auto,none,quads] [--max-faces N]
                        [--timeout S] [--jobs N] [--memory MB] [--out FILE.jsonl] [--fresh] [--summary DIR]
                        [--check [--min-good-maps MODE=N,...] [--invalid NAME,...]]

With --check the sweep is a regression test (CTest's label `sweep` runs it): it exits with status 1,
after listing what failed, unless every run of every mode ended either with exit 0 and a valid map
(report status `parameterized`, an output file, no inverted or degenerate triangle, seam, cone and
hard-feature errors within 1e-10; in mode `quads` a valid quad mesh too) or with exit 2 and a message (invalid input, report status
`failed`, no output). A signal, exit 3 or 4, a timeout or a missing report fails it. --min-good-maps
auto=100 also fails it when fewer than 100 maps of mode auto have p99 <= 10, and --invalid lists the
only meshes allowed to end with exit 2 (any other is a map lost).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch  # noqa: E402
import summarize  # noqa: E402

TOLERANCE = 1e-10  # the tool's: a map with a larger seam, cone or hard-feature error exits with 4


def mode_options(mode):
    """The tool's options of a sweep mode: a feature mode (auto, none, or a file), or `quads`, the
    default features taken on to the quad mesh (--quads)."""
    return ["--features", "auto", "--quads"] if mode == "quads" else ["--features", mode]


def run_problem(record, invalid_allowed, quads=False):
    """Why `record` (one batch run) is not a valid map nor a reported invalid input; None when it is.
    With `quads`, a map must come with a valid quad mesh too."""
    code = record.get("exit")
    report = record.get("report")
    if isinstance(code, int) and code < 0:
        return "killed by signal %d" % -code
    if code == 0:
        if not isinstance(report, dict):
            return "exit 0 without a report"
        if report.get("status") != "parameterized":
            return "exit 0 with report status %s" % report.get("status")
        if not record.get("output_written"):
            return "exit 0 without an output file"
        layout = report.get("layout", {})
        for key in ("inverted", "degenerate"):
            if layout.get(key) != 0:
                return "%s triangles: %s" % (key, layout.get(key))
        for key in ("max_seam_error", "max_cone_error", "hard_max_error"):
            value = layout.get(key)
            if not isinstance(value, (int, float)) or not value <= TOLERANCE:
                return "%s %s above %g" % (key, value, TOLERANCE)
        if quads and not (isinstance(report.get("quads"), dict) and report["quads"].get("valid")):
            return "exit 0 without a valid quad mesh"
        return None
    if code == 2:
        if invalid_allowed is not None and record.get("name") not in invalid_allowed:
            return "exit 2 (%s), not among the meshes expected to be invalid" % record.get("message")
        if not record.get("message"):
            return "exit 2 without a message"
        if not isinstance(report, dict) or report.get("status") != "failed":
            return "exit 2 without a failed report"
        if record.get("output_written"):
            return "exit 2 left an output file"
        return None
    return "exit %s: %s" % (code, record.get("message"))


def check(records, modes, min_good_maps, invalid_allowed):
    """Prints every run that failed the check and every floor missed; returns the count of both."""
    failures = 0
    for mode in modes:
        mine = [r for r in records if r.get("options") == mode_options(mode)]
        good = sum(1 for r in mine if r.get("exit") == 0 and summarize.meets_quality_target(r))
        print("sweep: %s: %d runs, %d maps (%d with p99 <= %g), %d invalid inputs" % (
            " ".join(mode_options(mode)), len(mine), sum(1 for r in mine if r.get("exit") == 0), good, summarize.QUALITY_TARGET,
            sum(1 for r in mine if r.get("exit") == 2)))
        for r in sorted(mine, key=lambda r: r.get("name", "")):
            problem = run_problem(r, invalid_allowed, quads=mode == "quads")
            if problem:
                print("sweep: FAILED %s %s: %s" % (" ".join(mode_options(mode)), r.get("name"), problem))
                failures += 1
        floor = min_good_maps.get(mode)
        if floor is not None and good < floor:
            print("sweep: FAILED %s: %d maps with p99 <= %g, below the floor of %d" % (
                " ".join(mode_options(mode)), good, summarize.QUALITY_TARGET, floor))
            failures += 1
        elif floor is not None and good > floor:
            print("sweep: %s: %d maps with p99 <= %g, above the floor of %d (raise it)" % (
                " ".join(mode_options(mode)), good, summarize.QUALITY_TARGET, floor))
    return failures


def main(argv=None):
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tool", default=os.path.join(root, "build", "src", "penner_parameterize"))
    parser.add_argument("--data", default=os.path.join(root, "data", "meshes"))
    parser.add_argument("--modes", default="auto,none,quads")
    parser.add_argument("--max-faces", type=int, default=100000)
    parser.add_argument("--timeout", type=float, default=900.)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--memory", type=float, default=8192., help="address-space cap per mesh in MB, 0: none")
    parser.add_argument("--out", default="sweep.jsonl")
    parser.add_argument("--summary", default="", help="folder of the summary (default: summary/ next to --out)")
    parser.add_argument("--fresh", action="store_true", help="remove --out first instead of resuming it")
    parser.add_argument("--check", action="store_true", help="exit 1 unless every run is a valid map or a reported invalid input")
    parser.add_argument("--min-good-maps", default="", help="with --check: MODE=N,... the floor of maps with p99 <= 10")
    parser.add_argument("--invalid", default=None, help="with --check: the only mesh names allowed to end with exit 2")
    args = parser.parse_args(argv)
    modes = [m for m in args.modes.split(",") if m]
    try:
        min_good_maps = {k: int(v) for k, v in (item.split("=") for item in args.min_good_maps.split(",") if item)}
    except ValueError:
        parser.error("--min-good-maps takes MODE=N,...")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    if args.fresh and os.path.exists(args.out):
        os.remove(args.out)
    for mode in modes:
        status = batch.main([args.data, "--max-faces", str(args.max_faces), "--timeout", str(args.timeout),
                             "--jobs", str(args.jobs), "--memory", str(args.memory), "--out", args.out,
                             "--tool", args.tool, "--"] + mode_options(mode))
        if status != 0:
            return status
    summary = ["--out", args.summary] if args.summary else []
    status = summarize.main([args.out, "--title", "Sweep of " + args.data] + summary)
    if status != 0 or not args.check:
        return status
    # only the meshes of this sweep: a results file may hold runs of other folders or face budgets
    meshes = set(os.path.abspath(m) for m in batch.list_meshes(args.data)
                 if args.max_faces <= 0 or (batch.face_count(m) or 0) <= args.max_faces)
    records = [r for r in summarize.load([args.out]) if os.path.abspath(r.get("mesh", "")) in meshes]
    invalid_allowed = None if args.invalid is None else set(n for n in args.invalid.split(",") if n)
    failures = check(records, modes, min_good_maps, invalid_allowed)
    print("sweep: check %s" % ("passed" if failures == 0 else "FAILED (%d problems)" % failures))
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    from system_python import rerun_with_system_python
    rerun_with_system_python(["matplotlib"])
    sys.exit(main())
