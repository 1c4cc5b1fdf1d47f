"""Tests of the Python module penner_parameterization (manual, section PennerPython), run by ctest with
pytest: the module's map of fandisk checked with numpy alone, its errors, its report and OBJ against
the tool's, the progress callback, features and cones given as arrays, and the README's example.

Environment (set by test/python/CMakeLists.txt): PYTHONPATH has the module, PENNER_TOOL is the
tool, CGAL_DATA_DIR CGAL's data set, PENNER_README the README."""
import json
import math
import os
import re
import subprocess
import sys
import threading

import numpy as np
import pytest

import penner_parameterization as pp

DATA = os.environ.get("CGAL_DATA_DIR", "")
TOOL = os.environ.get("PENNER_TOOL", "")


def mesh_path(name):
    return os.path.join(DATA, "meshes", name)


@pytest.fixture(scope="module")
def fandisk():
    V, F = pp.read_mesh(mesh_path("fandisk.off"))
    return V, F, pp.parameterize(V, F)


def corner_uv(result):
    """(m, 3, 2): the uv of each corner, face by face"""
    return result.UV[result.FUV]


def test_read_mesh_gives_the_file_as_arrays(fandisk):
    V, F, _ = fandisk
    assert V.shape == (6475, 3) and V.dtype == np.float64
    assert F.shape == (12946, 3) and F.dtype == np.int64
    assert F.min() == 0 and F.max() == len(V) - 1


def test_every_uv_triangle_is_positive(fandisk):
    _, _, r = fandisk
    assert r.status == "parameterized"
    T = corner_uv(r)
    area = (T[:, 1, 0] - T[:, 0, 0]) * (T[:, 2, 1] - T[:, 0, 1]) - (T[:, 2, 0] - T[:, 0, 0]) * (T[:, 1, 1] - T[:, 0, 1])
    print("smallest uv area", area.min(), "of", len(area), "triangles")
    assert np.all(area > 0)


def test_seam_transitions_are_quarter_turns(fandisk):
    """Across every edge the uv of its two ends in one face map to those in the other by a rotation by
    k pi/2 and one translation (the corners of an edge not on a seam have equal uv)."""
    _, _, r = fandisk
    T = corner_uv(r)
    faces_of = {}
    for f, face in enumerate(r.F):
        for k in range(3):
            a, b = int(face[k]), int(face[(k + 1) % 3])
            faces_of.setdefault((min(a, b), max(a, b)), []).append(f)
    worst, seams = 0., 0
    scale = np.ptp(r.UV, axis=0).max()

    def uv(f, v):
        return complex(*T[f, list(r.F[f]).index(v)])

    for (a, b), faces in faces_of.items():
        if len(faces) != 2:
            continue
        f, g = faces
        rotation = (uv(g, b) - uv(g, a)) / (uv(f, b) - uv(f, a))
        k = round(math.atan2(rotation.imag, rotation.real) / (math.pi / 2)) % 4
        expected = 1j ** k
        worst = max(worst, abs(rotation - expected))
        translation_a = uv(g, a) - expected * uv(f, a)
        translation_b = uv(g, b) - expected * uv(f, b)
        worst = max(worst, abs(translation_a - translation_b) / scale)
        seams += int(uv(g, a) != uv(f, a) or uv(g, b) != uv(f, b))
    print("edges on seams", seams, "largest transition error", worst)
    assert seams > 0
    assert worst < 1e-9


def test_hard_feature_edges_are_on_iso_lines(fandisk):
    _, _, r = fandisk
    T = corner_uv(r)
    corners = {}
    for f, face in enumerate(r.F):
        for k in range(3):
            corners.setdefault(int(face[k]), []).append((f, k))
    worst = 0.
    for a, b in r.hard_edges:
        faces_a = {f: k for f, k in corners[int(a)]}
        shared = [(f, faces_a[f], k) for f, k in corners[int(b)] if f in faces_a]
        assert len(shared) == 2
        for f, ka, kb in shared:
            d = T[f, kb] - T[f, ka]
            worst = max(worst, min(abs(d[0]), abs(d[1])) / np.linalg.norm(d))
    print(len(r.hard_edges), "hard edges, largest relative distance from an axis", worst)
    assert len(r.hard_edges) > 0
    assert worst <= 1e-10


def test_face_map_names_input_faces(fandisk):
    _, F, r = fandisk
    assert r.face_map.shape == (len(r.F),)
    assert r.face_map.min() >= 0 and r.face_map.max() < len(F)


def strip(report):
    """the report without what depends on the machine and the file name: timings, the tool's peak
    memory, and every member with "seconds" in its name"""
    if isinstance(report, dict):
        return {k: strip(v) for k, v in report.items()
                if k not in ("timings", "peak_memory_mb", "input_file") and "seconds" not in k}
    if isinstance(report, list):
        return [strip(v) for v in report]
    return report


@pytest.mark.skipif(not TOOL, reason="PENNER_TOOL not set")
def test_report_and_obj_equal_the_tools(fandisk, tmp_path):
    V, F, r = fandisk
    obj, report = tmp_path / "tool.obj", tmp_path / "tool.json"
    subprocess.run([TOOL, mesh_path("fandisk.off"), "-q", "-o", str(obj), "--report", str(report)], check=True)
    with open(report) as f:
        tool_report = json.load(f)
    assert strip(r.report) == strip(tool_report)
    # the tool's peak memory is its own process's; the module runs inside Python's
    assert r.report.keys() - {"input_file"} == tool_report.keys() - {"input_file", "peak_memory_mb"}
    mine = tmp_path / "module.obj"
    pp.write_obj(str(mine), r)
    assert mine.read_bytes() == obj.read_bytes()


@pytest.mark.parametrize("change, message", [
    (lambda V, F: (np.where(np.arange(len(V))[:, None] == 7, np.nan, V), F), "vertex 7 has a non-finite coordinate"),
    (lambda V, F: (V, np.where(np.arange(len(F))[:, None] == 3, len(V), F)), "face 3 uses vertex index %d out of range"),
    (lambda V, F: (V, np.where(np.arange(len(F))[:, None] == 3, -1, F)), "face 3 uses vertex index -1 out of range"),
    (lambda V, F: (V[:, :2], F), "V must be an (n, 3) array"),
    (lambda V, F: (V, F[:, :2]), "F must be an (m, 3) array"),
    (lambda V, F: (V, F.astype(float)), "F must hold integers"),
    (lambda V, F: (V.astype(str), F), "V must hold real numbers"),
    (lambda V, F: (V, F[:0]), "the mesh contains no faces"),
    (lambda V, F: (V, np.vstack([F, F[:1]])), "non-manifold edge"),
])
def test_bad_arrays_raise_value_error(change, message):
    V, F = pp.read_mesh(mesh_path("cube.off"))
    bad_V, bad_F = change(V, F)
    if "%d" in message:
        message = message % len(V)
    with pytest.raises(ValueError, match=re.escape(message)):
        pp.parameterize(bad_V, bad_F)


def test_bad_options_raise_value_error():
    V, F = pp.read_mesh(mesh_path("cube.off"))
    with pytest.raises(ValueError, match="precision"):
        pp.parameterize(V, F, precision="quad")
    with pytest.raises(ValueError, match="features must be"):
        pp.parameterize(V, F, features="sharp")
    with pytest.raises(ValueError, match="not joined by an edge"):
        pp.parameterize(V, F, features=np.array([[0, 0]]))
    with pytest.raises(ValueError, match="cones prescribes the angles of a mesh without features"):
        pp.parameterize(V, F, cones=np.full(len(V), 2 * math.pi))
    with pytest.raises(ValueError, match="cones must be a 1-D array"):
        pp.parameterize(V, F, features=None, cones=np.full(len(V) + 1, 2 * math.pi))
    with pytest.raises(ValueError, match="not a positive multiple of pi/2"):
        pp.parameterize(V, F, features=None, cones=np.full(len(V), 1.0))


def test_repair_welds_an_unwelded_soup(tmp_path):
    """each triangle of the cube with its own corners, apart by 1e-12: welded back to its corners"""
    V, F = pp.read_mesh(mesh_path("cube.off"))
    rng = np.random.default_rng(1)
    soup_V = V[F].reshape(-1, 3) + rng.uniform(-1e-12, 1e-12, (3 * len(F), 3))
    soup_F = np.arange(3 * len(F)).reshape(-1, 3)
    result = pp.parameterize(soup_V, soup_F, repair=True, optimize=False)
    assert result.report["input"]["vertices"] == len(V)
    assert result.report["input"]["repair"]["welded_points"] == 3 * len(F) - len(V)
    path = tmp_path / "soup.off"
    with open(path, "w") as off:
        off.write("OFF\n%d %d 0\n" % (len(soup_V), len(soup_F)))
        off.writelines("%.17g %.17g %.17g\n" % tuple(p) for p in soup_V)
        off.writelines("3 %d %d %d\n" % tuple(f) for f in soup_F)
    assert len(pp.read_mesh(str(path), repair=True)[0]) == len(V)
    assert len(pp.read_mesh(str(path), repair=True, weld_tolerance=0)[0]) == len(soup_V)
    with pytest.raises(ValueError, match="weld_tolerance"):
        pp.parameterize(soup_V, soup_F, repair=True, weld_tolerance=-1)


def test_missing_file_raises_value_error(tmp_path):
    with pytest.raises(ValueError, match="cannot open"):
        pp.read_mesh(str(tmp_path / "missing.off"))


def test_progress_reports_the_stages_and_can_cancel():
    V, F = pp.read_mesh(mesh_path("cube.off"))
    stages = []
    pp.parameterize(V, F, progress=lambda stage, step: stages.append((stage, step)))
    names = [s for s, step in stages if step is None]
    print("stages", names, "solver steps", sum(1 for s, step in stages if step is not None))
    assert names[0] == "features" and "solve" in names and "layout" in names

    def stop_at_solve(stage, step):
        return stage != "solve"

    with pytest.raises(pp.ParameterizationError, match="cancelled by the progress callback in stage solve") as caught:
        pp.parameterize(V, F, progress=stop_at_solve)
    assert caught.value.report["status"] == "failed"
    assert "cancelled" in caught.value.report["error"]
    assert "features" in caught.value.report


def test_the_gil_is_released_during_the_run(fandisk):
    """Python code runs in another thread while the map is computed: held, the GIL would stop it
    until the run ends."""
    V, F, _ = fandisk
    done = threading.Event()
    worker = threading.Thread(target=lambda: (pp.parameterize(V, F, optimize=False), done.set()))
    worker.start()
    ticks = 0
    while not done.is_set():
        ticks += 1
    worker.join()
    print("main-thread iterations during the run", ticks)
    assert ticks > 2000000  # 25 million here; held, the GIL would leave only the ~5 ms before the call (about 1e5)


def test_an_exception_in_the_callback_reaches_the_caller():
    V, F = pp.read_mesh(mesh_path("cube.off"))

    class Stop(Exception):
        pass

    def fail(stage, step):
        if stage == "field":
            raise Stop("from the callback")

    with pytest.raises(Stop, match="from the callback"):
        pp.parameterize(V, F, progress=fail)


def test_features_as_an_array_are_taken_as_given(fandisk, tmp_path):
    """The hard edges of fandisk's map, given back as features of its input: the same as the tool with
    them in a feature file."""
    V, F, _ = fandisk
    # the input's own sharp edges: those of the map's feature edges that are input edges
    first = pp.parameterize(V, F, optimize=False)
    input_edges = {(min(a, b), max(a, b)) for face in F.tolist() for a, b in zip(face, face[1:] + face[:1])}
    edges = np.array([e for e in np.vstack([first.hard_edges, first.soft_edges]).tolist() if (min(e), max(e)) in input_edges])
    assert len(edges) > 100
    r = pp.parameterize(V, F, features=edges, optimize=False)
    assert r.report["features"]["detected"] == len(edges)
    if TOOL:
        path = tmp_path / "features.txt"
        np.savetxt(path, edges, fmt="%d")
        obj = tmp_path / "tool.obj"
        subprocess.run([TOOL, mesh_path("fandisk.off"), "-q", "--no-optimize", "--features", str(path), "-o", str(obj)], check=True)
        mine = tmp_path / "module.obj"
        pp.write_obj(str(mine), r)
        assert mine.read_bytes() == obj.read_bytes()


def test_prescribed_cones():
    """The cube without features, with its eight corners as cones of 3 pi/2: the map has them."""
    V, F = pp.read_mesh(mesh_path("cube.off"))
    degree = np.bincount(F.ravel(), minlength=len(V))
    corners = np.argsort(degree)[:8] if len(V) > 8 else np.arange(8)
    cones = np.full(len(V), 2 * math.pi)
    cones[corners] = 1.5 * math.pi
    r = pp.parameterize(V, F, features=None, cones=cones)
    assert r.status == "parameterized"
    print("cones", r.report["field"]["cone_angles"])
    assert r.report["field"]["cones"] == 8 and r.report["field"]["cone_angles"] == {"3pi/2": 8}


@pytest.mark.skipif(not hasattr(pp, "QuadMesh"), reason="no quad stage")
def test_quads(tmp_path):
    V, F = pp.read_mesh(mesh_path("cube.off"))
    r = pp.parameterize(V, F, quads=True)
    q = r.quads
    assert q is not None and r.report["quads"]["valid"]
    assert q.F.shape[1] == 4 and len(q.F) == r.report["quads"]["quads"]
    assert q.FUV.shape == q.F.shape and q.face_map.shape == (len(q.F),)
    # every quad a unit square of the integer grid
    T = q.UV[q.FUV]
    area = 0.5 * np.abs(np.sum(T[:, :, 0] * np.roll(T[:, :, 1], -1, axis=1) - np.roll(T[:, :, 0], -1, axis=1) * T[:, :, 1], axis=1))
    assert np.allclose(area, 1.)
    if TOOL:
        obj = tmp_path / "tool.obj"
        subprocess.run([TOOL, mesh_path("cube.off"), "-q", "--quads", "-o", str(obj)], check=True)
        mine = tmp_path / "module.obj"
        pp.write_obj(str(mine), q)
        assert mine.read_bytes() == obj.read_bytes()


@pytest.mark.skipif(not os.environ.get("PENNER_README"), reason="PENNER_README not set")
def test_readme_example_runs(tmp_path, monkeypatch):
    with open(os.environ["PENNER_README"]) as f:
        text = f.read()
    blocks = re.findall(r"```python\n(.*?)```", text, re.S)
    assert blocks, "the README has no python example"
    monkeypatch.chdir(tmp_path)
    exec(compile(blocks[0], "README.md", "exec"), {})


def test_checkerboard_example_draws_a_png(tmp_path):
    pytest.importorskip("matplotlib")
    example = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "python", "checkerboard.py")
    out = tmp_path / "cube.png"
    run = subprocess.run([sys.executable, example, mesh_path("cube.off"), str(out), "--squares", "8"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "hard edges on iso-lines" in run.stdout
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
