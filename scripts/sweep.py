#!/usr/bin/env python3
"""Sweep of a mesh folder (CGAL's data set by default) with penner_parameterize.

Runs the tool on every mesh with at most --max-faces faces, once per feature mode, with a per-run
timeout, and records for each run the exit status, the wall time and the layout checks of the tool's
JSON report, one JSON line per run. Then prints a Markdown summary: per feature mode the counts by
exit status, and every run that ended with anything but 0 (a map) or 2 (invalid input), with its
reason. Uses the Python standard library only.

Usage: scripts/sweep.py [--tool PATH] [--data DIR] [--modes auto,none] [--max-faces N]
                        [--timeout S] [--jobs N] [--out FILE.jsonl] [--summary FILE.md]
"""
import argparse
import concurrent.futures
import json
import os
import struct
import subprocess
import sys
import tempfile
import time

EXIT_NAMES = {0: "map", 1: "usage", 2: "invalid input", 3: "failure", 4: "map above tolerance"}


def face_count(path):
    """Number of faces from the file header (OFF, PLY, STL) or by counting (OBJ); None if unknown."""
    ext = os.path.splitext(path)[1].lower()
    try:
        if ext == ".off":
            with open(path, "r", errors="replace") as f:
                tokens = []
                for line in f:
                    line = line.split("#")[0]
                    tokens += line.split()
                    if len(tokens) >= 4:
                        break
            # OFF may put the counts on the first line
            start = 1 if tokens[0].upper().endswith("OFF") else 0
            return int(tokens[start + 1])
        if ext == ".ply":
            with open(path, "rb") as f:
                for raw in f:
                    line = raw.decode("ascii", "replace").strip()
                    if line.startswith("element face"):
                        return int(line.split()[2])
                    if line == "end_header":
                        break
            return None
        if ext == ".stl":
            with open(path, "rb") as f:
                head = f.read(84)
                rest = f.read()
            if head[:5] == b"solid" and b"facet" in rest[:1000]:
                return (head + rest).count(b"facet normal")
            return struct.unpack("<I", head[80:84])[0]
        if ext == ".obj":
            with open(path, "r", errors="replace") as f:
                return sum(1 for line in f if line.startswith("f "))
    except (OSError, ValueError, IndexError, struct.error):
        return None
    return None


def run_one(tool, mesh, mode, timeout):
    with tempfile.TemporaryDirectory() as tmp:
        report_path = os.path.join(tmp, "report.json")
        output_path = os.path.join(tmp, "map.obj")
        command = [tool, mesh, "--features", mode, "-o", output_path, "--report", report_path, "-q"]
        start = time.monotonic()
        record = {"mesh": os.path.basename(mesh), "features": mode}
        try:
            done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, timeout=timeout, text=True)
            record["exit"] = done.returncode
            record["stderr"] = done.stderr.strip().splitlines()[-1] if done.stderr.strip() else ""
        except subprocess.TimeoutExpired:
            record["exit"] = "timeout"
            record["stderr"] = "no result after %g s" % timeout
        record["seconds"] = round(time.monotonic() - start, 3)
        record["output_written"] = os.path.exists(output_path)
        if os.path.exists(report_path):
            with open(report_path) as f:
                report = json.load(f)
            layout = report.get("layout", {})
            record["status"] = report.get("status")
            record["faces"] = report.get("input", {}).get("faces")
            for key in ("inverted", "max_seam_error", "max_cone_error", "hard_max_error", "soft_met",
                        "soft_misaligned", "used_high_precision"):
                if key in layout:
                    record[key] = layout[key]
        return record


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tool", default=os.path.join(root, "build", "src", "penner_parameterize"))
    parser.add_argument("--data", default=os.path.join(root, "data", "meshes"))
    parser.add_argument("--modes", default="auto,none")
    parser.add_argument("--max-faces", type=int, default=100000)
    parser.add_argument("--timeout", type=float, default=900.)
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--out", default="sweep.jsonl")
    parser.add_argument("--summary", default="")
    args = parser.parse_args()

    meshes = []
    skipped = []
    for name in sorted(os.listdir(args.data)):
        path = os.path.join(args.data, name)
        if not os.path.isfile(path) or os.path.splitext(name)[1].lower() not in (".off", ".obj", ".ply", ".stl"):
            continue
        n = face_count(path)
        if n is not None and n > args.max_faces:
            skipped.append(name)
            continue
        meshes.append(path)
    modes = [m for m in args.modes.split(",") if m]
    runs = [(m, mode) for mode in modes for m in meshes]
    print("sweep: %d meshes (%d above %d faces left out), modes %s, %d runs" %
          (len(meshes), len(skipped), args.max_faces, ",".join(modes), len(runs)), flush=True)

    records = []
    with open(args.out, "w") as out, concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_one, args.tool, m, mode, args.timeout) for m, mode in runs]
        for k, future in enumerate(concurrent.futures.as_completed(futures)):
            record = future.result()
            records.append(record)
            out.write(json.dumps(record) + "\n")
            out.flush()
            print("[%d/%d] %s --features %s: exit %s, %.1f s" %
                  (k + 1, len(runs), record["mesh"], record["features"], record["exit"], record["seconds"]), flush=True)

    lines = ["# Sweep of %s" % args.data, "",
             "%d meshes with at most %d faces (%d larger left out); per-run timeout %g s." %
             (len(meshes), args.max_faces, len(skipped), args.timeout), ""]
    for mode in modes:
        mine = [r for r in records if r["features"] == mode]
        counts = {}
        for r in mine:
            counts[r["exit"]] = counts.get(r["exit"], 0) + 1
        lines.append("## --features %s" % mode)
        lines.append("")
        lines.append("| exit | meaning | runs |")
        lines.append("|---|---|---|")
        for code in sorted(counts, key=str):
            lines.append("| %s | %s | %d |" % (code, EXIT_NAMES.get(code, str(code)), counts[code]))
        lines.append("")
        others = sorted((r for r in mine if r["exit"] not in (0, 2)), key=lambda r: r["mesh"])
        if others:
            lines.append("| mesh | exit | seconds | reason |")
            lines.append("|---|---|---|---|")
            for r in others:
                lines.append("| %s | %s | %.1f | %s |" % (r["mesh"], r["exit"], r["seconds"], r.get("stderr", "").replace("|", "/")))
            lines.append("")
        times = sorted(r["seconds"] for r in mine)
        if times:
            lines.append("Time per run: median %.2f s, max %.2f s, total %.0f s." %
                         (times[len(times) // 2], times[-1], sum(times)))
            lines.append("")
    text = "\n".join(lines)
    print(text)
    if args.summary:
        with open(args.summary, "w") as f:
            f.write(text + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
