#!/usr/bin/env python3
"""Sweep of a mesh folder (CGAL's data set by default): scripts/batch.py once per feature mode, then
scripts/summarize.py, whose summary gives per mode the counts by exit status and every run that ended
with anything but 0 (a map) or 2 (invalid input), with its reason.

Usage: scripts/sweep.py [--tool PATH] [--data DIR] [--modes auto,none] [--max-faces N]
                        [--timeout S] [--jobs N] [--out FILE.jsonl] [--summary DIR]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import batch  # noqa: E402
import summarize  # noqa: E402


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tool", default=os.path.join(root, "build", "src", "penner_parameterize"))
    parser.add_argument("--data", default=os.path.join(root, "data", "meshes"))
    parser.add_argument("--modes", default="auto,none")
    parser.add_argument("--max-faces", type=int, default=100000)
    parser.add_argument("--timeout", type=float, default=900.)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--out", default="sweep.jsonl")
    parser.add_argument("--summary", default="", help="folder of the summary (default: summary/ next to --out)")
    args = parser.parse_args()
    for mode in [m for m in args.modes.split(",") if m]:
        status = batch.main([args.data, "--max-faces", str(args.max_faces), "--timeout", str(args.timeout),
                             "--jobs", str(args.jobs), "--out", args.out, "--tool", args.tool, "--", "--features", mode])
        if status != 0:
            return status
    summary = ["--out", args.summary] if args.summary else []
    return summarize.main([args.out, "--title", "Sweep of " + args.data] + summary)


if __name__ == "__main__":
    from system_python import rerun_with_system_python
    rerun_with_system_python(["matplotlib"])
    sys.exit(main())
