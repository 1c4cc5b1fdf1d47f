#!/usr/bin/env python3
"""Batch run of penner_parameterize over a list of meshes or a folder, one JSON line per mesh.

Usage: scripts/batch.py LIST|FOLDER [--jobs N] [--timeout S] [--memory MB] [--max-faces N]
                        [--out RESULTS.jsonl] [--keep DIR] [--tool PATH] [-- TOOL OPTIONS]

LIST is a text file with one mesh path per line (relative paths are taken from the list's folder;
'#' starts a comment); FOLDER takes every .off, .obj, .ply and .stl file in it. Each mesh runs in its
own process, N at a time (default: the core count), with a wall-clock timeout and an address-space
cap, and gives one JSON line in RESULTS: the mesh, the tool options, the exit status (or "timeout"),
the wall time, the peak resident memory, the last line the tool printed to stderr, and the tool's own
JSON report. A mesh already in RESULTS with the same options is skipped, so a rerun resumes where
the last one stopped; one mesh's failure never stops the batch. The lines of several RESULTS files
(from lists split across machines, say with GNU parallel or a Slurm array) can simply be
concatenated. With --keep DIR, the uv map of each mesh is kept as DIR/<stem>.obj.

scripts/summarize.py turns RESULTS into the tables and plots. Uses the Python standard library only.
"""
import argparse
import json
import os
import resource
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time

MESH_EXTENSIONS = (".off", ".obj", ".ply", ".stl")


def face_count(path):
    """Number of faces from the file header (OFF, PLY, STL) or by counting (OBJ); None if unknown."""
    ext = os.path.splitext(path)[1].lower()
    try:
        if ext == ".off":
            with open(path, "r", errors="replace") as f:
                tokens = []
                for line in f:
                    tokens += line.split("#")[0].split()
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


def list_meshes(source):
    """The mesh paths of a list file or a folder, in order."""
    if os.path.isdir(source):
        return [os.path.join(source, name) for name in sorted(os.listdir(source))
                if os.path.isfile(os.path.join(source, name)) and os.path.splitext(name)[1].lower() in MESH_EXTENSIONS]
    base = os.path.dirname(os.path.abspath(source))
    meshes = []
    with open(source) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line:
                meshes.append(line if os.path.isabs(line) else os.path.join(base, line))
    return meshes


def run_one(tool, mesh, options, timeout, memory_mb, keep):
    """Runs the tool on one mesh and returns its result record."""
    record = {"mesh": mesh, "name": os.path.basename(mesh), "options": options}
    with tempfile.TemporaryDirectory() as tmp:
        stem = os.path.splitext(os.path.basename(mesh))[0]
        report_path = os.path.join(tmp, "report.json")
        output_path = os.path.join(keep, stem + ".obj") if keep else os.path.join(tmp, "map.obj")
        command = [tool, mesh, "-o", output_path, "--report", report_path, "-q"] + options
        stderr_path = os.path.join(tmp, "stderr.txt")

        def limit():
            if memory_mb:
                cap = int(memory_mb) * 1024 * 1024
                resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
            os.setsid()  # its own process group, so that a timeout ends all of it

        start = time.monotonic()
        with open(stderr_path, "w") as err:
            process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=err, preexec_fn=limit)
            # os.wait4 gives the peak memory of this child alone (the batch runs several at once)
            status, usage, timed_out = None, None, False
            while True:
                pid, status, usage = os.wait4(process.pid, os.WNOHANG)
                if pid != 0:
                    break
                if time.monotonic() - start > timeout:
                    timed_out = True
                    try:
                        os.killpg(process.pid, signal.SIGKILL)
                    except ProcessLookupError:
                        pass
                    pid, status, usage = os.wait4(process.pid, 0)
                    break
                time.sleep(0.02)
            process.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
        record["seconds"] = round(time.monotonic() - start, 3)
        record["peak_memory_mb"] = round(usage.ru_maxrss / 1024., 1)  # ru_maxrss is in KiB on Linux
        record["timed_out"] = timed_out
        record["exit"] = "timeout" if timed_out else process.returncode
        with open(stderr_path, errors="replace") as err:
            lines = [line.strip() for line in err if line.strip()]
        record["message"] = ("no result after %g s" % timeout) if timed_out else (lines[-1] if lines else "")
        record["faces"] = face_count(mesh)
        record["output_written"] = os.path.exists(output_path)
        if os.path.exists(report_path):
            try:
                with open(report_path) as f:
                    record["report"] = json.load(f)
            except ValueError as e:
                record["report_error"] = str(e)
    return record


def record_key(mesh, options):
    return os.path.abspath(mesh) + "\0" + "\0".join(options)


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    tool_options = []
    if "--" in argv:
        split = argv.index("--")
        argv, tool_options = argv[:split], argv[split + 1:]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("source", help="a list file (one mesh path per line) or a folder of meshes")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="meshes at a time (default: the core count)")
    parser.add_argument("--timeout", type=float, default=900., help="seconds per mesh (default 900)")
    parser.add_argument("--memory", type=float, default=8192., help="address-space cap per mesh in MB, 0: none (default 8192)")
    parser.add_argument("--max-faces", type=int, default=0, help="skip meshes with more faces (0: no limit)")
    parser.add_argument("--out", default="results.jsonl", help="the results file, appended to (default results.jsonl)")
    parser.add_argument("--keep", default="", help="folder in which to keep each uv map as <stem>.obj")
    parser.add_argument("--tool", default=os.path.join(root, "build", "src", "penner_parameterize"))
    args = parser.parse_args(argv)
    if not os.path.exists(args.tool):
        print("batch: error: no tool at %s (build it, or give --tool)" % args.tool, file=sys.stderr)
        return 1
    try:
        meshes = list_meshes(args.source)
    except OSError as e:
        print("batch: error: %s" % e, file=sys.stderr)
        return 1
    if args.max_faces > 0:
        kept = [m for m in meshes if (face_count(m) or 0) <= args.max_faces]
        print("batch: %d meshes above %d faces left out" % (len(meshes) - len(kept), args.max_faces), flush=True)
        meshes = kept
    if args.keep:
        os.makedirs(args.keep, exist_ok=True)

    done = set()
    if os.path.exists(args.out):
        with open(args.out) as f:
            for line in f:
                try:
                    r = json.loads(line)
                    done.add(record_key(r["mesh"], r.get("options", [])))
                except (ValueError, KeyError):
                    pass  # a line cut by an interrupted run: that mesh runs again
    todo = [m for m in meshes if record_key(m, tool_options) not in done]
    print("batch: %d meshes, %d already in %s, %d to run, %d at a time" %
          (len(meshes), len(meshes) - len(todo), args.out, len(todo), args.jobs), flush=True)

    lock = threading.Lock()
    queue = list(reversed(todo))
    finished = [0]

    def worker(out):
        while True:
            with lock:
                if not queue:
                    return
                mesh = queue.pop()
            try:
                record = run_one(args.tool, mesh, tool_options, args.timeout, args.memory, args.keep)
            except OSError as e:  # the tool could not start: record it and go on
                record = {"mesh": mesh, "name": os.path.basename(mesh), "options": tool_options, "exit": "error",
                          "message": str(e), "seconds": 0., "timed_out": False}
            with lock:
                out.write(json.dumps(record) + "\n")
                out.flush()
                finished[0] += 1
                print("[%d/%d] %s: exit %s, %.1f s, %.0f MB%s" %
                      (finished[0], len(todo), record["name"], record["exit"], record["seconds"],
                       record.get("peak_memory_mb", 0), (" (" + record["message"] + ")") if record["exit"] not in (0,) and
                       record.get("message") else ""), flush=True)

    with open(args.out, "a") as out:
        threads = [threading.Thread(target=worker, args=(out,)) for _ in range(max(1, args.jobs))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    return 0


if __name__ == "__main__":
    sys.exit(main())
