#!/usr/bin/env python3
"""The Python module's overhead against the tool (issue acceptance of the manual's section
PennerPython): each mesh run by penner_parameterize (a process: reading, the run, the OBJ) and right
after it by the module in this process (pp.read_mesh, pp.parameterize, pp.write_obj), REPEAT times,
alternating; one JSON line per run pair on stdout (wall seconds of both, their ratio, whether the two
OBJ files are byte-identical), then a summary line with the median ratio per mesh.

  PYTHONPATH=build/python /usr/bin/python3 benchmark/Penner_parameterization/python_overhead.py \\
      --tool build/src/penner_parameterize [--repeat 3] [MESH...]   (default: CGAL's fandisk and bunny00)
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import penner_parameterization as pp


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("meshes", nargs="*")
    parser.add_argument("--tool", required=True)
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    meshes = args.meshes or [pp.data_file_path("meshes/fandisk.off"), pp.data_file_path("meshes/bunny00.off")]
    summary = {}
    with tempfile.TemporaryDirectory() as folder:
        tool_obj, module_obj = os.path.join(folder, "tool.obj"), os.path.join(folder, "module.obj")
        for path in meshes:
            ratios = []
            for rep in range(args.repeat):
                start = time.perf_counter()
                subprocess.run([args.tool, path, "-q", "-o", tool_obj], check=True)
                tool_seconds = time.perf_counter() - start
                start = time.perf_counter()
                V, F = pp.read_mesh(path)
                result = pp.parameterize(V, F)
                pp.write_obj(module_obj, result)
                module_seconds = time.perf_counter() - start
                with open(tool_obj, "rb") as a, open(module_obj, "rb") as b:
                    same = a.read() == b.read()
                ratios.append(module_seconds / tool_seconds)
                print(json.dumps({"mesh": os.path.basename(path), "repeat": rep, "tool_seconds": tool_seconds,
                                  "module_seconds": module_seconds, "ratio": ratios[-1], "same_obj": same}), flush=True)
            summary[os.path.basename(path)] = statistics.median(ratios)
    print(json.dumps({"median_ratio": summary}))


if __name__ == "__main__":
    main()
