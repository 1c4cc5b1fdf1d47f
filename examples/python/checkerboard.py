#!/usr/bin/env python3
"""Parameterizes a mesh with the Python module and draws its checkerboard on the surface, with the
aligned feature edges on top (the renderer of scripts/pictures.py, imported from the repository).

  examples/python/checkerboard.py [MESH] [OUT.png] [--squares N] [--features auto|none]

MESH defaults to CGAL's meshes/fandisk.off, OUT.png to <mesh stem>_checker.png. Needs the module on
PYTHONPATH (build/python, or an installed prefix's site-packages) and Debian's python3-numpy and
python3-matplotlib (in /usr/bin/python3)."""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import pictures  # noqa: E402  (scripts/pictures.py)

import penner_parameterization as pp  # noqa: E402


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("mesh", nargs="?", default=pp.data_file_path("meshes/fandisk.off"))
    parser.add_argument("out", nargs="?")
    parser.add_argument("--squares", type=int, default=30)
    parser.add_argument("--features", default="auto", choices=["auto", "none"])
    args = parser.parse_args(argv)
    out = args.out or os.path.splitext(os.path.basename(args.mesh))[0] + "_checker.png"

    V, F = pp.read_mesh(args.mesh)
    result = pp.parameterize(V, F, features=args.features)
    quality = result.report["quality"]
    print("%s: %s, %d faces, symmetric Dirichlet p99 %.3g, %d hard edges on iso-lines"
          % (args.mesh, result.status, len(result.F), quality["symmetric_dirichlet_p99"], len(result.hard_edges)))
    # the layout pictures.read_obj() gives: vertices, uvs, faces, face uvs, feature lines by kind
    obj = (result.V.tolist(), result.UV.tolist(), result.F.tolist(), result.FUV.tolist(),
           {"hard": result.hard_edges.tolist(), "soft": result.soft_edges.tolist()})
    pictures.render_checker(out, obj, args.squares, azimuth=35., elevation=25., size=800)
    print("checkerboard written to", out)


if __name__ == "__main__":
    main()
