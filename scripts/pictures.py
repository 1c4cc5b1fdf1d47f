#!/usr/bin/env python3
"""Pictures of one uv map written by penner_parameterize (its OBJ: v, vt, f v/vt, and l lines for the
aligned features, hard ones after '# hard feature edges', met soft ones after '# soft feature ...').

  scripts/pictures.py layout MAP.obj OUT.svg|OUT.png [--misaligned FILE] [--size PX]
      the uv layout: every triangle, the seams, hard features in red, met soft features in green,
      misaligned soft features (the tool's --misaligned file) in orange, cones marked by their angle.
      SVG needs only Python; PNG needs matplotlib.
  scripts/pictures.py quads QUADS.obj OUT.png [--azimuth DEG] [--elevation DEG] [--size PX]
      a quad mesh (penner_parameterize --quads): the shaded surface with its quad edges, the feature
      edges in red and the irregular vertices as dots (valence 3 blue, 5 orange, other purple).
  scripts/pictures.py checker MAP.obj OUT.png [--squares N] [--azimuth DEG] [--elevation DEG] [--size PX]
      the surface from a fixed view, textured with a checkerboard through the uv map and shaded,
      with the seams (light blue: the squares jump there by the seam's translation and quarter
      turns) and the aligned features drawn on it (numpy and matplotlib, for the PNG only; headless).

numpy and matplotlib are Debian's python3-numpy and python3-matplotlib, which import in
/usr/bin/python3: the script re-runs itself there when the Python that started it lacks them.
"""
import argparse
import math
import sys

HARD, SOFT, MISALIGNED, SEAM = "#d62728", "#2ca02c", "#ff7f0e", "#1f77b4"


def read_obj(path):
    """(vertices, uvs, faces [(v0,v1,v2)], face_uvs [(t0,t1,t2)], lines {'hard': [...], 'soft': [...]}), 0-based."""
    vertices, uvs, faces, face_uvs = [], [], [], []
    lines = {"hard": [], "soft": []}
    group = "hard"
    with open(path) as f:
        for line in f:
            if line.startswith("# hard"):
                group = "hard"
            elif line.startswith("# soft"):
                group = "soft"
            elif line.startswith("# feature edges"):
                group = "hard"
            words = line.split()
            if not words:
                continue
            if words[0] == "v":
                vertices.append(tuple(float(x) for x in words[1:4]))
            elif words[0] == "vt":
                uvs.append(tuple(float(x) for x in words[1:3]))
            elif words[0] == "f":
                corners = [w.split("/") for w in words[1:]]
                if len(corners) != 3 or any(len(c) < 2 or not c[1] for c in corners):
                    raise ValueError("%s: only triangles with texture coordinates are drawn: %s" % (path, line.strip()))
                faces.append(tuple(int(c[0]) - 1 for c in corners))
                face_uvs.append(tuple(int(c[1]) - 1 for c in corners))
            elif words[0] == "l":
                ids = [int(w.split("/")[0]) - 1 for w in words[1:]]
                lines[group] += list(zip(ids, ids[1:]))
    return vertices, uvs, faces, face_uvs, lines


def read_misaligned(path):
    """vertex pairs (0-based) of the tool's --misaligned file."""
    pairs = []
    with open(path) as f:
        for line in f:
            words = line.split("#")[0].split()
            if len(words) >= 3:
                pairs.append((int(words[1]), int(words[2])))
    return pairs


def quarter_turn_label(angle):
    k = angle / (math.pi / 2)
    if abs(k - round(k)) < 1e-6:
        k = int(round(k))
        return "π/2" if k == 1 else "%dπ/2" % k
    return "%.3gπ" % (angle / math.pi)


def chart_offsets(faces, face_uvs, uvs):
    """A translation per face that sets the uv charts (faces joined across edges whose two sides have
    the same uv) side by side in rows, for the picture only: the charts of a feature-aligned map are
    placed in one plane where they overlap."""
    parent = list(range(len(faces)))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    first_side = {}
    for f, (tri, tex) in enumerate(zip(faces, face_uvs)):
        for k in range(3):
            a, b = tri[k], tri[(k + 1) % 3]
            ua, ub = uvs[tex[k]], uvs[tex[(k + 1) % 3]]
            key, side = (min(a, b), max(a, b)), ((ua, ub) if a < b else (ub, ua))
            if key in first_side:
                g, other = first_side[key]
                if other == side:
                    parent[find(f)] = find(g)
            else:
                first_side[key] = (f, side)
    boxes = {}
    for f, tex in enumerate(face_uvs):
        r = find(f)
        xs, ys = [uvs[t][0] for t in tex], [uvs[t][1] for t in tex]
        b = boxes.get(r, [min(xs), min(ys), max(xs), max(ys)])
        boxes[r] = [min(b[0], *xs), min(b[1], *ys), max(b[2], *xs), max(b[3], *ys)]
    if len(boxes) < 2:
        return [(0., 0.)] * len(faces)
    gap = 0.03 * max(max(b[2] - b[0], b[3] - b[1]) for b in boxes.values())
    row_width = math.sqrt(sum((b[2] - b[0] + gap) * (b[3] - b[1] + gap) for b in boxes.values())) * 1.3
    shift, x, y, row_height = {}, 0., 0., 0.
    for r, b in sorted(boxes.items(), key=lambda item: -(item[1][3] - item[1][1])):
        w, h = b[2] - b[0], b[3] - b[1]
        if x > 0 and x + w > row_width:
            x, y, row_height = 0., y - row_height - gap, 0.
        shift[r] = (x - b[0], y - h - b[1])
        x += w + gap
        row_height = max(row_height, h)
    return [shift[find(f)] for f in range(len(faces))]


def layout_primitives(obj, misaligned=(), pack=True):
    """What the layout shows: triangles (uv corner triples), coloured uv segments and cone markers;
    with `pack`, each chart moved apart from the others (chart_offsets)."""
    vertices, uvs, faces, face_uvs, lines = obj
    if pack:
        offsets = chart_offsets(faces, face_uvs, uvs)
        moved, moved_tex = [], []
        for (dx, dy), tex in zip(offsets, face_uvs):
            moved_tex.append(tuple(range(len(moved), len(moved) + 3)))
            moved += [(uvs[t][0] + dx, uvs[t][1] + dy) for t in tex]
        uvs, face_uvs = moved, moved_tex
    triangles = [tuple(uvs[t] for t in tri) for tri in face_uvs]
    # the sides of each undirected edge: (face, uv of its ends in that face)
    sides = {}
    for f, (tri, tex) in enumerate(zip(faces, face_uvs)):
        for k in range(3):
            a, b = tri[k], tri[(k + 1) % 3]
            ua, ub = uvs[tex[k]], uvs[tex[(k + 1) % 3]]
            key = (min(a, b), max(a, b))
            sides.setdefault(key, []).append((ua, ub) if a < b else (ub, ua))
    segments = []  # (colour, width, (p, q))
    for key, ss in sides.items():
        if len(ss) == 2 and ss[0] != ss[1]:
            segments += [(SEAM, 1.0, s) for s in ss]
    drawn_misaligned = 0
    for colour, pairs in ((HARD, lines["hard"]), (SOFT, lines["soft"]), (MISALIGNED, misaligned)):
        for a, b in pairs:
            ss = sides.get((min(a, b), max(a, b)), [])
            segments += [(colour, 2.0, s) for s in ss]
            if colour == MISALIGNED and ss:
                drawn_misaligned += 1
    # cones: the uv angle sum at each vertex against 2 pi (pi on the boundary)
    total = [0.] * len(vertices)
    where = [None] * len(vertices)
    for tri, tex in zip(faces, face_uvs):
        for k in range(3):
            p, q, r = uvs[tex[k]], uvs[tex[(k + 1) % 3]], uvs[tex[(k + 2) % 3]]
            ax, ay, bx, by = q[0] - p[0], q[1] - p[1], r[0] - p[0], r[1] - p[1]
            total[tri[k]] += math.atan2(abs(ax * by - ay * bx), ax * bx + ay * by)
            if where[tri[k]] is None:
                where[tri[k]] = p
    boundary = set()
    for key, ss in sides.items():
        if len(ss) == 1:
            boundary.update(key)
    cones = []
    for v, angle in enumerate(total):
        if where[v] is None:
            continue
        target = math.pi if v in boundary else 2 * math.pi
        if abs(angle - target) > 1e-6:
            cones.append((where[v], angle, angle < target))
    return triangles, segments, cones, drawn_misaligned


def bounds(triangles):
    xs = [p[0] for t in triangles for p in t]
    ys = [p[1] for t in triangles for p in t]
    return min(xs), min(ys), max(xs), max(ys)


def write_layout_svg(path, primitives, size):
    triangles, segments, cones, _ = primitives
    x0, y0, x1, y1 = bounds(triangles)
    extent = max(x1 - x0, y1 - y0) or 1.
    scale = size / extent
    margin = 10

    def point(p):
        return "%.2f,%.2f" % (margin + (p[0] - x0) * scale, margin + (y1 - p[1]) * scale)

    width, height = (x1 - x0) * scale + 2 * margin, (y1 - y0) * scale + 2 * margin
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%.0f" height="%.0f" viewBox="0 0 %.2f %.2f">' %
           (width, height, width, height),
           '<rect width="100%" height="100%" fill="white"/>',
           '<g class="triangles" fill="#eef2f7" stroke="#9aa5b1" stroke-width="0.3">']
    out += ['<polygon points="%s %s %s"/>' % tuple(point(p) for p in t) for t in triangles]
    out.append("</g>")
    for colour in (SEAM, SOFT, MISALIGNED, HARD):
        mine = [s for s in segments if s[0] == colour]
        if not mine:
            continue
        out.append('<g class="%s" stroke="%s" stroke-width="%.1f" stroke-linecap="round">' %
                   ({SEAM: "seams", HARD: "hard", SOFT: "soft", MISALIGNED: "misaligned"}[colour], colour, mine[0][1]))
        for _, _, (p, q) in mine:
            a, b = point(p).split(","), point(q).split(",")
            out.append('<line x1="%s" y1="%s" x2="%s" y2="%s"/>' % (a[0], a[1], b[0], b[1]))
        out.append("</g>")
    out.append('<g class="cones" font-family="sans-serif" font-size="11">')
    for p, angle, positive in cones:
        x, y = point(p).split(",")
        colour = "#6a3d9a" if positive else "#17becf"
        out.append('<circle cx="%s" cy="%s" r="4" fill="%s"/>' % (x, y, colour))
        out.append('<text x="%.2f" y="%.2f" fill="%s">%s</text>' % (float(x) + 5, float(y) - 5, colour, quarter_turn_label(angle)))
    out.append("</g></svg>")
    with open(path, "w") as f:
        f.write("\n".join(out) + "\n")


def write_layout_png(path, primitives, size):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection
    triangles, segments, cones, _ = primitives
    x0, y0, x1, y1 = bounds(triangles)
    aspect = (y1 - y0) / max(x1 - x0, 1e-300)  # of the picture, padding aside
    fig = plt.figure(figsize=(size / 100., max(2., size / 100. * aspect)), dpi=100)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.add_collection(PolyCollection(triangles, facecolors="#eef2f7", edgecolors="#9aa5b1", linewidths=0.2))
    for colour in (SEAM, SOFT, MISALIGNED, HARD):
        mine = [s for s in segments if s[0] == colour]
        if mine:
            ax.add_collection(LineCollection([s[2] for s in mine], colors=colour, linewidths=mine[0][1] * 0.6))
    for p, angle, positive in cones:
        colour = "#6a3d9a" if positive else "#17becf"
        ax.plot([p[0]], [p[1]], "o", color=colour, markersize=4)
        ax.annotate(quarter_turn_label(angle), p, xytext=(3, 3), textcoords="offset points", fontsize=7, color=colour)
    pad = 0.02 * max(x1 - x0, y1 - y0)  # room for the cone markers on the border
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad, y1 + pad)
    ax.set_aspect("equal")
    ax.axis("off")
    fig.savefig(path, dpi=100, facecolor="white")
    plt.close(fig)


class _OrthographicView:
    """An orthographic view of 3D points: rotated about z by the azimuth, tilted by the elevation,
    looking along -z'; pixel coordinates X, Y and depth Z per point, a z-buffer and a colour image."""

    def __init__(self, vertices, azimuth, elevation, size):
        import numpy as np
        self.np = np
        V = np.asarray(vertices, dtype=float)
        a, e = math.radians(azimuth), math.radians(elevation)
        Rz = np.array([[math.cos(a), -math.sin(a), 0], [math.sin(a), math.cos(a), 0], [0, 0, 1]])
        Rx = np.array([[1, 0, 0], [0, math.cos(e), -math.sin(e)], [0, math.sin(e), math.cos(e)]])
        self.P = (V - V.mean(axis=0)) @ (Rx @ np.array([[1, 0, 0], [0, 0, 1], [0, -1, 0]]) @ Rz).T
        P = self.P
        self.span = max(np.ptp(P[:, 0]), np.ptp(P[:, 1])) or 1.
        pixel = (size - 20) / self.span
        self.X = (P[:, 0] - P[:, 0].min()) * pixel + 10
        self.Y = (P[:, 1].max() - P[:, 1]) * pixel + 10
        self.Z = P[:, 2]
        # the frame is the view's bounding box with its margin: `size` pixels along its longer side
        # (a frame `size` wide left a model taller than wide in its left part)
        self.width = int(math.ceil(self.X.max() + 10))
        self.height = int(math.ceil(self.Y.max() + 10))
        self.depth = np.full((self.height, self.width), -np.inf)
        self.colour = np.ones((self.height, self.width, 3))

    def shade(self, i):
        """0.35 to 1 by how much triangle i (three point indices) faces the viewer."""
        np, P = self.np, self.P
        n = np.cross(P[i[1]] - P[i[0]], P[i[2]] - P[i[0]])
        length = np.linalg.norm(n)
        return 0.35 + 0.65 * (abs(n[2]) / length if length > 0 else 1.)

    def fill(self, i):
        """The pixels of triangle i nearer than the z-buffer, which gets their depth: (rows, cols,
        barycentric weights w0, w1, w2), or None."""
        np, X, Y, Z = self.np, self.X, self.Y, self.Z
        xs, ys = X[i], Y[i]
        xmin, xmax = int(max(0, math.floor(xs.min()))), int(min(self.width - 1, math.ceil(xs.max())))
        ymin, ymax = int(max(0, math.floor(ys.min()))), int(min(self.height - 1, math.ceil(ys.max())))
        if xmax < xmin or ymax < ymin:
            return None
        gx, gy = np.meshgrid(np.arange(xmin, xmax + 1) + 0.5, np.arange(ymin, ymax + 1) + 0.5)
        d = (ys[1] - ys[2]) * (xs[0] - xs[2]) + (xs[2] - xs[1]) * (ys[0] - ys[2])
        if abs(d) < 1e-12:
            return None
        w0 = ((ys[1] - ys[2]) * (gx - xs[2]) + (xs[2] - xs[1]) * (gy - ys[2])) / d
        w1 = ((ys[2] - ys[0]) * (gx - xs[2]) + (xs[0] - xs[2]) * (gy - ys[2])) / d
        w2 = 1 - w0 - w1
        inside = (w0 >= 0) & (w1 >= 0) & (w2 >= 0)
        if not inside.any():
            return None
        z = (w0 * Z[i[0]] + w1 * Z[i[1]] + w2 * Z[i[2]])[inside]
        rows, cols = gy[inside].astype(int), gx[inside].astype(int)
        closer = z > self.depth[rows, cols]
        if not closer.any():
            return None
        rows, cols = rows[closer], cols[closer]
        self.depth[rows, cols] = z[closer]
        return rows, cols, w0[inside][closer], w1[inside][closer], w2[inside][closer]

    def segment(self, a, b, rgb, tolerance):
        """The segment between points a and b where it is not hidden (by more than `tolerance` times
        the view's span)."""
        np, X, Y, Z = self.np, self.X, self.Y, self.Z
        n = int(max(2, 2 * math.hypot(X[b] - X[a], Y[b] - Y[a])))
        t = np.linspace(0, 1, n)
        xs, ys = X[a] + t * (X[b] - X[a]), Y[a] + t * (Y[b] - Y[a])
        zs = Z[a] + t * (Z[b] - Z[a])
        c, r = xs.astype(int), ys.astype(int)
        ok = (c >= 0) & (c < self.width) & (r >= 0) & (r < self.height)
        c, r, zs = c[ok], r[ok], zs[ok]
        visible = zs >= self.depth[r, c] - tolerance * self.span
        self.colour[r[visible], c[visible]] = rgb

    def save(self, path):
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        plt.imsave(path, self.np.clip(self.colour, 0, 1))


def seam_edges(faces, face_uvs):
    """The edges (a, b) between two faces whose corners at a or at b have different uv indices
    (the OBJ's vt: one per distinct (vertex, uv) pair)."""
    corners = {}
    for face, uv in zip(faces, face_uvs):
        for k in range(3):
            a_, b_ = face[k], face[(k + 1) % 3]
            corners.setdefault((min(a_, b_), max(a_, b_)), []).append({face[k]: uv[k], face[(k + 1) % 3]: uv[(k + 1) % 3]})
    return [edge for edge, sides in corners.items() if len(sides) == 2 and sides[0] != sides[1]]


def render_checker(path, obj, squares, azimuth, elevation, size):
    """A z-buffered orthographic rendering of the surface, checkerboard through the uv map."""
    import numpy as np
    vertices, uvs, faces, face_uvs, lines = obj
    F = np.asarray(faces, dtype=np.int64)
    T = np.asarray(uvs, dtype=float)[np.asarray(face_uvs, dtype=np.int64)]  # (m, 3, 2)
    # the uv scale is free: squares across the larger side of the uv bounding box
    extent = max(np.ptp(T[:, :, 0]), np.ptp(T[:, :, 1])) or 1.
    period = extent / squares
    view = _OrthographicView(vertices, azimuth, elevation, size)
    for f in range(len(F)):
        pixels = view.fill(F[f])
        if pixels is None:
            continue
        rows, cols, b0, b1, b2 = pixels
        u = b0 * T[f, 0, 0] + b1 * T[f, 1, 0] + b2 * T[f, 2, 0]
        v = b0 * T[f, 0, 1] + b1 * T[f, 1, 1] + b2 * T[f, 2, 1]
        odd = (np.floor(u / period) + np.floor(v / period)) % 2 == 1
        base = np.where(odd[:, None], np.array([0.93, 0.93, 0.93]), np.array([0.25, 0.35, 0.55]))
        view.colour[rows, cols] = base * view.shade(F[f])
    # The seams: across one the squares jump by its translation and turn by its quarter turns
    # (a quarter turn also swaps the two colours), which a seamless map allows; drawn, so that such
    # a jump is seen to be a seam and not a tear of the map
    for a_, b_ in seam_edges(faces, face_uvs):
        view.segment(a_, b_, (0.45, 0.7, 0.95), 0.01)
    # the aligned features on top, where they are not hidden
    for group, rgb in (("soft", (0.17, 0.63, 0.17)), ("hard", (0.84, 0.15, 0.16))):
        for a_, b_ in lines[group]:
            view.segment(a_, b_, rgb, 0.01)
    view.save(path)


def read_polygon_obj(path):
    """(vertices, faces [(v0, ..., vk)], feature edges [(a, b)]), 0-based: a polygon mesh's OBJ."""
    vertices, faces, features = [], [], []
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0] == "v":
                vertices.append(tuple(float(x) for x in words[1:4]))
            elif words[0] == "f":
                faces.append(tuple(int(w.split("/")[0]) - 1 for w in words[1:]))
            elif words[0] == "l":
                ids = [int(w.split("/")[0]) - 1 for w in words[1:]]
                features += list(zip(ids, ids[1:]))
    return vertices, faces, features


def render_quads(path, mesh, azimuth, elevation, size):
    """A z-buffered orthographic rendering of a quad mesh: shaded faces, the quad edges in grey, the
    feature edges in red, and the irregular vertices as dots (valence 3 blue, 5 orange, other purple)."""
    import numpy as np
    vertices, faces, features = mesh
    view = _OrthographicView(vertices, azimuth, elevation, size)
    V, X, Y, Z, depth, colour, height, span = view.P, view.X, view.Y, view.Z, view.depth, view.colour, view.height, view.span
    for i in [(f[0], f[k], f[k + 1]) for f in faces for k in range(1, len(f) - 1)]:
        i = list(i)
        pixels = view.fill(i)
        if pixels is not None:
            colour[pixels[0], pixels[1]] = np.array([0.78, 0.82, 0.9]) * view.shade(i)

    def draw(a_, b_, rgb):
        view.segment(a_, b_, rgb, 0.005)
    edges = {}
    for f in faces:
        for k in range(len(f)):
            key = tuple(sorted((f[k], f[(k + 1) % len(f)])))
            edges[key] = edges.get(key, 0) + 1
    for a_, b_ in edges:
        draw(a_, b_, (0.25, 0.25, 0.3))
    for a_, b_ in features:
        draw(a_, b_, (0.84, 0.15, 0.16))
    valence = [0] * len(V)
    border = [False] * len(V)
    for (a_, b_), count in edges.items():
        valence[a_] += 1
        valence[b_] += 1
        if count == 1:
            border[a_] = border[b_] = True
    irregular = 0
    for v in range(len(V)):
        regular = 3 if border[v] else 4
        if valence[v] == regular or valence[v] == 0:
            continue
        irregular += 1
        rgb = (0.12, 0.47, 0.71) if valence[v] == regular - 1 else (1.0, 0.5, 0.05) if valence[v] == regular + 1 else (0.58, 0.4, 0.74)
        r0, c0 = int(Y[v]), int(X[v])
        if not (0 <= r0 < height and 0 <= c0 < view.width) or Z[v] < depth[r0, c0] - 0.005 * span:
            continue
        rr, cc = np.meshgrid(np.arange(-3, 4), np.arange(-3, 4))
        disk = rr ** 2 + cc ** 2 <= 9
        rows, cols = (r0 + rr[disk]).clip(0, height - 1), (c0 + cc[disk]).clip(0, view.width - 1)
        colour[rows, cols] = rgb
    view.save(path)
    return len(faces), irregular, len(features)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    layout = sub.add_parser("layout", help="the uv layout as SVG or PNG")
    layout.add_argument("obj")
    layout.add_argument("out")
    layout.add_argument("--misaligned", default="")
    layout.add_argument("--size", type=int, default=900)
    checker = sub.add_parser("checker", help="a checkerboard rendering of the surface as PNG")
    checker.add_argument("obj")
    checker.add_argument("out")
    checker.add_argument("--squares", type=float, default=40)
    checker.add_argument("--azimuth", type=float, default=35)
    checker.add_argument("--elevation", type=float, default=25)
    checker.add_argument("--size", type=int, default=800)
    quads = sub.add_parser("quads", help="a rendering of a quad mesh (penner_parameterize --quads) as PNG")
    quads.add_argument("obj")
    quads.add_argument("out")
    quads.add_argument("--azimuth", type=float, default=35)
    quads.add_argument("--elevation", type=float, default=25)
    quads.add_argument("--size", type=int, default=800)
    args = parser.parse_args(argv)
    if args.command == "quads":
        try:
            mesh = read_polygon_obj(args.obj)
        except (OSError, ValueError) as e:
            print("pictures: error: %s" % e, file=sys.stderr)
            return 2
        if not mesh[1]:
            print("pictures: error: %s has no faces" % args.obj, file=sys.stderr)
            return 2
        faces, irregular, features = render_quads(args.out, mesh, args.azimuth, args.elevation, args.size)
        print("pictures: %d faces, %d irregular vertices, %d feature edges written to %s" % (faces, irregular, features, args.out))
        return 0
    try:
        obj = read_obj(args.obj)
    except (OSError, ValueError) as e:
        print("pictures: error: %s" % e, file=sys.stderr)
        return 2
    if not obj[2]:
        print("pictures: error: %s has no faces" % args.obj, file=sys.stderr)
        return 2
    if args.command == "layout":
        misaligned = read_misaligned(args.misaligned) if args.misaligned else []
        primitives = layout_primitives(obj, misaligned)
        if args.out.lower().endswith(".svg"):
            write_layout_svg(args.out, primitives, args.size)
        else:
            write_layout_png(args.out, primitives, args.size)
        print("pictures: layout of %d triangles, %d cones, %d hard and %d soft feature edges%s written to %s" %
              (len(primitives[0]), len(primitives[2]), len(obj[4]["hard"]), len(obj[4]["soft"]),
               (", %d of %d misaligned" % (primitives[3], len(misaligned))) if misaligned else "", args.out))
    else:
        render_checker(args.out, obj, args.squares, args.azimuth, args.elevation, args.size)
        print("pictures: checkerboard rendering written to %s" % args.out)
    return 0


if __name__ == "__main__":
    wants_png = len(sys.argv) > 3 and (sys.argv[1] in ("checker", "quads") or not sys.argv[3].lower().endswith(".svg"))
    if wants_png:
        from system_python import rerun_with_system_python
        rerun_with_system_python(["numpy", "matplotlib"] if sys.argv[1] in ("checker", "quads") else ["matplotlib"])
    sys.exit(main())
