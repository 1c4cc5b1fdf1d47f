#!/usr/bin/env python3
"""Tests of scripts/batch.py, scripts/summarize.py and scripts/pictures.py against the tool.

Usage: test_scripts.py Batch|Summary|Pictures --tool PATH --data DIR
"""
import argparse
import contextlib
import io
import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

SCRIPTS = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "scripts")
sys.path.insert(0, SCRIPTS)
import batch  # noqa: E402
import pictures  # noqa: E402
import summarize  # noqa: E402

TOOL, DATA = "", ""
SANITIZED = os.environ.get("CGAL_PENNER_SANITIZE", "").upper() in ("ON", "1", "TRUE", "YES")
CUBE = ("OFF\n8 12 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
        "3 0 2 1\n3 0 3 2\n3 4 5 6\n3 4 6 7\n3 0 1 5\n3 0 5 4\n3 1 2 6\n3 1 6 5\n3 2 3 7\n3 2 7 6\n3 3 0 4\n3 3 4 7\n")


def quiet(function, *args):
    with contextlib.redirect_stdout(io.StringIO()):
        return function(*args)


def has_modules(*names):
    try:
        for name in names:
            __import__(name)
        return True
    except ImportError:
        return False


class Batch(unittest.TestCase):
    def test_four_meshes_one_invalid_one_timed_out_and_a_rerun_adds_nothing(self):
        with tempfile.TemporaryDirectory() as tmp:
            broken = os.path.join(tmp, "broken.off")
            with open(broken, "w") as f:
                f.write("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 5\n")
            quick = os.path.join(tmp, "quick.txt")
            with open(quick, "w") as f:
                f.write("# two small meshes and a broken one\n%s\n%s\nbroken.off\n" %
                        (os.path.join(DATA, "meshes", "sphere.off"), os.path.join(DATA, "meshes", "eight.off")))
            slow = os.path.join(tmp, "slow.txt")
            with open(slow, "w") as f:
                f.write(os.path.join(DATA, "meshes", "cheese.off") + "\n")
            results = os.path.join(tmp, "results.jsonl")
            # ASan reserves terabytes of address space: no address-space cap under the sanitizers
            memory = "0" if SANITIZED else "4096"
            common = ["--out", results, "--tool", TOOL, "--memory", memory, "--jobs", "2"]
            runs = [[quick, "--timeout", "300"] + common, [slow, "--timeout", "1"] + common]
            for run in runs:
                self.assertEqual(quiet(batch.main, run), 0)
            with open(results) as f:
                records = {r["name"]: r for r in map(json.loads, f)}
            self.assertEqual(sorted(records), ["broken.off", "cheese.off", "eight.off", "sphere.off"])
            for name in ("sphere.off", "eight.off"):
                r = records[name]
                self.assertEqual(r["exit"], 0, r.get("message"))
                self.assertEqual(r["report"]["status"], "parameterized")
                self.assertTrue(r["output_written"])
                self.assertGreater(r["peak_memory_mb"], 0)
                self.assertLessEqual(r["report"]["layout"]["max_seam_error"], 1e-10)
            self.assertEqual(records["broken.off"]["exit"], 2)
            self.assertIn("uses vertex index 5 out of range", records["broken.off"]["message"])
            self.assertEqual(records["broken.off"]["report"]["status"], "failed")
            self.assertEqual(records["cheese.off"]["exit"], "timeout")
            self.assertTrue(records["cheese.off"]["timed_out"])
            self.assertNotIn("report", records["cheese.off"])
            self.assertLess(records["cheese.off"]["seconds"], 30)
            # the rerun finds every mesh in the results and adds nothing
            for run in runs:
                self.assertEqual(quiet(batch.main, run), 0)
            with open(results) as f:
                self.assertEqual(len(f.readlines()), 4)
            # other tool options are another run of the same meshes
            self.assertEqual(quiet(batch.main, [quick, "--timeout", "300"] + common + ["--", "--features", "none"]), 0)
            with open(results) as f:
                self.assertEqual(len(f.readlines()), 7)


class Summary(unittest.TestCase):
    def test_counts_of_a_hand_written_results_file(self):
        def record(name, exit_code, seconds, memory, solves=None, soft_error=None, soft_misaligned=0, fallbacks=0):
            r = {"mesh": "/d/" + name, "name": name, "options": [], "exit": exit_code, "seconds": seconds,
                 "peak_memory_mb": memory, "faces": 100, "message": "" if exit_code == 0 else "problem"}
            if solves is not None:
                r["report"] = {"solve": {"linear_solves": solves, "fallbacks": ["reduced_forest"] * fallbacks},
                               "layout": {"soft_misaligned": soft_misaligned, "soft_max_error": soft_error or 0.}}
            return r
        records = [record("a.off", 0, 1.0, 100., 10, 0.),
                   record("b.off", 0, 2.0, 200., 20, 1e-12),
                   record("c.off", 0, 3.0, 300., 30, 0.05, soft_misaligned=2, fallbacks=1),
                   record("d.off", 4, 4.0, 400., 40, 1e-3, soft_misaligned=1),
                   record("e.off", 2, 0.1, 10.),
                   record("f.off", "timeout", 900.0, 50.)]
        with tempfile.TemporaryDirectory() as tmp:
            results = os.path.join(tmp, "results.jsonl")
            with open(results, "w") as f:
                for r in records:
                    f.write(json.dumps(r) + "\n")
                f.write("{cut off by an interrupted run\n")
                f.write(json.dumps(dict(records[0], seconds=1.5)) + "\n")  # a rerun of a.off: the last one counts
            loaded = summarize.load([results])
            self.assertEqual(len(loaded), 6)
            t = summarize.paper_table(loaded)
            self.assertEqual(t["meshes"], 6)
            self.assertEqual(t["success"], 3)
            self.assertEqual(t["map_above_tolerance"], 1)
            self.assertEqual(t["all_soft_met"], 2)
            self.assertEqual(t["soft_error_above_0.01"], 1)
            self.assertEqual(t["fallbacks"], 1)
            self.assertAlmostEqual(t["mean_linear_solves"], 25.)
            self.assertAlmostEqual(t["median_seconds"], 2.5)  # of 0.1, 1.5, 2, 3, 4, 900
            self.assertAlmostEqual(t["max_seconds"], 900.)
            self.assertAlmostEqual(t["max_peak_memory_mb"], 400.)
            out = os.path.join(tmp, "summary")
            with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
                self.assertEqual(summarize.main([results, "--out", out]), 0)
            with open(os.path.join(out, "summary.md")) as f:
                text = f.read()
            self.assertIn("| 0 | map | 3 |", text)
            self.assertIn("| timeout | timed out | 1 |", text)
            self.assertIn("| 6 | 3 (50.0%) | 2 | 1 | 1 | 25 | 2.50 | 900.00 |", text)
            self.assertIn("| d.off | 4 | 4.00 | problem |", text)
            self.assertEqual(len(re.findall(r"^\| [a-f]\.off \| 100 \|", text, re.M)), 6)


class Pictures(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        cube = os.path.join(self.tmp.name, "cube.off")
        with open(cube, "w") as f:
            f.write(CUBE)
        self.obj = os.path.join(self.tmp.name, "cube.obj")
        done = subprocess.run([TOOL, cube, "-o", self.obj, "-q"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.assertEqual(done.returncode, 0, done.stderr)

    def tearDown(self):
        self.tmp.cleanup()

    def test_svg_of_the_cube(self):
        faces = sum(1 for line in open(self.obj) if line.startswith("f "))
        vertices, uvs, obj_faces, face_uvs, lines = pictures.read_obj(self.obj)
        self.assertEqual(len(obj_faces), faces)
        # the cube's 12 edges are features: a spanning forest of its 8 corners is hard, the rest soft
        self.assertEqual(len(lines["hard"]), 7)
        self.assertEqual(len(lines["soft"]), 5)
        svg = os.path.join(self.tmp.name, "cube.svg")
        self.assertEqual(quiet(pictures.main, ["layout", self.obj, svg]), 0)
        with open(svg) as f:
            text = f.read()
        self.assertEqual(text.count("<polygon"), faces)

        def lines_in(group):
            match = re.search(r'<g class="%s"[^>]*>(.*?)</g>' % group, text, re.S)
            return match.group(1).count("<line") if match else 0
        # every feature edge borders two charts: drawn once on each side
        self.assertEqual(lines_in("hard"), 14)
        self.assertEqual(lines_in("soft"), 10)
        self.assertIn('stroke="%s"' % pictures.HARD, re.search(r'<g class="hard"[^>]*>', text).group(0))
        # the 8 corners are cones of 3 pi/2
        self.assertEqual(text.count("<circle"), 8)
        self.assertEqual(text.count(">3π/2</text>"), 8)

    @unittest.skipUnless(has_modules("numpy", "matplotlib"), "needs python3-numpy and python3-matplotlib")
    def test_png_layout_and_checkerboard(self):
        import matplotlib.image
        for command, name in (("layout", "layout.png"), ("checker", "checker.png")):
            path = os.path.join(self.tmp.name, name)
            self.assertEqual(quiet(pictures.main, [command, self.obj, path]), 0)
            image = matplotlib.image.imread(path)
            self.assertGreater(image.shape[0], 100)
            # not blank: the picture has both light and dark pixels
            self.assertLess(image[..., :3].min(), 0.5)
            self.assertGreater(image[..., :3].max(), 0.8)

    @staticmethod
    def thin_square(height=1.):
        """A flat 1 x `height` rectangle in the xz-plane split into long thin triangles (a strip between
        60 evenly spaced points on its bottom side and 60 unevenly spaced ones on its top side), with
        the exact map uv = (x, z): the obj tuple of pictures.read_obj()"""
        n = 60
        bottom = [(i / (n - 1), 0., 0.) for i in range(n)]
        top = [((j / (n - 1)) ** 2, 0., height) for j in range(n)]
        faces, i, j = [], 0, 0
        while i < n - 1 or j < n - 1:
            if j == n - 1 or (i < n - 1 and bottom[i + 1][0] <= top[j + 1][0]):
                faces.append((i, i + 1, n + j))
                i += 1
            else:
                faces.append((i, n + j + 1, n + j))
                j += 1
        vertices = bottom + top
        return vertices, [(p[0], p[2]) for p in vertices], faces, faces, {"hard": [], "soft": []}

    @unittest.skipUnless(has_modules("numpy", "matplotlib"), "needs python3-numpy and python3-matplotlib")
    def test_checkerboard_of_an_exact_map_is_the_analytic_one(self):
        """Viewed head-on, the checkerboard of an exact map on thin, badly shaped triangles is the
        analytic checkerboard at every pixel centre but those on its lines"""
        import matplotlib.image
        import numpy as np
        squares, size = 8, 400
        path = os.path.join(self.tmp.name, "square.png")
        pictures.render_checker(path, self.thin_square(), squares, 0., 0., size)
        image = matplotlib.image.imread(path)[..., :3]
        self.assertEqual(image.shape[:2], (size, size))
        pixel = size - 20.  # the square spans the frame but its 10-pixel margin
        rows, cols = np.mgrid[0:size, 0:size]
        x, z = (cols + 0.5 - 10) / pixel, 1 - (rows + 0.5 - 10) / pixel
        inside = (x > 0) & (x < 1) & (z > 0) & (z < 1)
        light = (np.floor(x * squares) + np.floor(z * squares)) % 2 == 1
        mismatch = inside & ((image.sum(axis=2) > 1.5) != light)
        share = mismatch.sum() / inside.sum()
        print("pixels unlike the analytic checkerboard: %d of %d (%.3f%%)" % (mismatch.sum(), inside.sum(), 100 * share))
        self.assertLess(share, 0.01)
        # none of the background shows through the triangles
        self.assertFalse((inside & (image.min(axis=2) > 0.99)).any())

    @unittest.skipUnless(has_modules("numpy", "matplotlib"), "needs python3-numpy and python3-matplotlib")
    def test_a_tall_model_fills_its_frame(self):
        import matplotlib.image
        import numpy as np
        path = os.path.join(self.tmp.name, "tall.png")
        pictures.render_checker(path, self.thin_square(height=3.), 8, 0., 0., 600)
        image = matplotlib.image.imread(path)[..., :3]
        drawn = np.nonzero((image.min(axis=2) < 0.99).any(axis=0))[0]
        print("frame", image.shape[:2], "drawn columns", drawn.min(), "to", drawn.max())
        self.assertEqual(image.shape[0], 600)
        self.assertLess(abs(image.shape[1] - (600 - 20) / 3 - 20), 2)
        # the model spans the frame but its 10-pixel margins (a frame 600 wide left it in its left third)
        self.assertLessEqual(drawn.min(), 11)
        self.assertGreaterEqual(drawn.max(), image.shape[1] - 12)

    def test_seams_are_the_edges_with_two_uvs(self):
        faces = [(0, 1, 2), (0, 2, 3), (0, 3, 4)]
        # the corners of vertex 0 and 3 differ across edge (0, 3), not across (0, 2)
        face_uvs = [(0, 1, 2), (0, 2, 3), (4, 5, 6)]
        self.assertEqual(pictures.seam_edges(faces, face_uvs), [(0, 3)])
        faces_obj = pictures.read_obj(self.obj)
        seams = pictures.seam_edges(faces_obj[2], faces_obj[3])
        # the cube's map is cut along its hard and soft feature edges at least
        self.assertGreaterEqual(len(seams), 1)


def main():
    global TOOL, DATA
    parser = argparse.ArgumentParser()
    parser.add_argument("suite", choices=["Batch", "Summary", "Pictures"])
    parser.add_argument("--tool", required=True)
    parser.add_argument("--data", required=True)
    args = parser.parse_args()
    TOOL, DATA = args.tool, args.data
    suite = unittest.defaultTestLoader.loadTestsFromTestCase(globals()[args.suite])
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    return 0 if result.wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
