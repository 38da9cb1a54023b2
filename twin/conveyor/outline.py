"""The surface's outline (`conveyor.outline`): a simple polygon in the plane, pure numpy.

A real cellular conveyor is tiled into whatever shape the building needs (an L-shaped transfer,
a merge, a T); its outline says where there is surface at all. This module is the polygon
geometry every stage asks of it: validation (enough finite vertices, positive area, simple),
point-in-polygon, signed distance of points to the boundary (positive inside), and the signed
clearance of convex parcel footprints (how far each stays inside; negative: how far it leaves).
Vertices may be given in either winding; `outline_vertices` returns them counter-clockwise.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from twin.errors import ScenarioError

EDGE_SAMPLES = 16  # points per footprint edge where the depth of a footprint outside the outline is measured
_EPS = 1e-12


def signed_area(vertices: np.ndarray) -> float:
    """Shoelace area [m²] of a polygon (v, 2): positive when counter-clockwise."""
    x, y = vertices[:, 0], vertices[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _cross(o: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """z of (a − o) × (b − o), broadcast over leading axes."""
    return (a[..., 0] - o[..., 0]) * (b[..., 1] - o[..., 1]) - (a[..., 1] - o[..., 1]) * (b[..., 0] - o[..., 0])


def segments_intersect(p1: np.ndarray, p2: np.ndarray, q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Whether segments p1p2 and q1q2 (…, 2) share a point (touching and collinear overlap count), broadcast."""
    d1, d2 = _cross(q1, q2, p1), _cross(q1, q2, p2)
    d3, d4 = _cross(p1, p2, q1), _cross(p1, p2, q2)
    proper = (d1 * d2 < 0) & (d3 * d4 < 0)

    def on(a: np.ndarray, b: np.ndarray, p: np.ndarray, d: np.ndarray) -> np.ndarray:
        lo, hi = np.minimum(a, b), np.maximum(a, b)
        within = np.all((p >= lo - _EPS) & (p <= hi + _EPS), axis=-1)
        return (np.abs(d) <= _EPS) & within

    return proper | on(q1, q2, p1, d1) | on(q1, q2, p2, d2) | on(p1, p2, q1, d3) | on(p1, p2, q2, d4)


def _crossing(p1: np.ndarray, p2: np.ndarray, q1: np.ndarray, q2: np.ndarray) -> np.ndarray:
    """Whether segments p1p2 and q1q2 cross at one interior point of both (a proper crossing), broadcast."""
    d1, d2 = _cross(q1, q2, p1), _cross(q1, q2, p2)
    d3, d4 = _cross(p1, p2, q1), _cross(p1, p2, q2)
    return (d1 * d2 < -_EPS) & (d3 * d4 < -_EPS)


def outline_vertices(points: Sequence[Sequence[float]], where: str = "conveyor.outline") -> np.ndarray:
    """The validated outline (v, 2) [m], counter-clockwise; ScenarioError naming `where` if it is no simple polygon."""
    allowed = "allowed: [] (the rows × cols rectangle) or ≥ 3 distinct [x, y] vertices of a simple polygon"
    v = np.asarray(points, dtype=float).reshape(-1, 2) if len(points) else np.zeros((0, 2))
    if len(v) < 3:
        raise ScenarioError(f"{where}: {len(v)} vertices; {allowed}")
    if not np.all(np.isfinite(v)):
        i = int(np.argmax(~np.isfinite(v).all(axis=1)))
        raise ScenarioError(f"{where}[{i}] = {v[i].tolist()}: not finite; {allowed}")
    for i in range(len(v)):
        same = np.flatnonzero(np.all(np.abs(v[i + 1 :] - v[i]) <= _EPS, axis=1))
        if same.size:
            raise ScenarioError(
                f"{where}[{i + 1 + int(same[0])}] = {v[i].tolist()}: repeats vertex {i} (the ring closes by itself); "
                f"{allowed}"
            )
    scale = float(np.max(np.ptp(v, axis=0))) ** 2
    if float(np.max(np.abs(_cross(v[0], v[1], v)))) <= 1e-9 * scale:
        raise ScenarioError(f"{where}: its vertices enclose no area (all on one line); {allowed}")
    n = len(v)
    a, b = v, np.roll(v, -1, axis=0)
    for i in range(n):
        # edges that share no vertex with edge i must not touch it; a neighbour must not fold back onto it
        others = [j for j in range(n) if j not in (i, (i - 1) % n, (i + 1) % n)]
        if others:
            hit = segments_intersect(a[i], b[i], a[others], b[others])
            if hit.any():
                j = others[int(np.argmax(hit))]
                raise ScenarioError(
                    f"{where}: edge {i} ({v[i].tolist()} → {b[i].tolist()}) meets edge {j} ({v[j].tolist()} → "
                    f"{b[j].tolist()}), the polygon is not simple; {allowed}"
                )
        after = b[(i + 1) % n] - b[i]
        edge = b[i] - a[i]
        size = float(np.dot(edge, edge) + np.dot(after, after))
        parallel = abs(edge[0] * after[1] - edge[1] * after[0]) <= _EPS * size
        if parallel and float(np.dot(edge, after)) < 0:
            raise ScenarioError(
                f"{where}[{(i + 1) % n}] = {b[i].tolist()}: the outline turns back on itself there (a spike of zero "
                f"width), the polygon is not simple; {allowed}"
            )
    area = signed_area(v)
    if abs(area) <= 1e-9 * scale:
        raise ScenarioError(f"{where}: its vertices enclose no area (all on one line); {allowed}")
    return v if area > 0 else v[::-1].copy()


def outward_normals(vertices: np.ndarray) -> np.ndarray:
    """Unit normals (v, 2) of the edges v[i] → v[i+1] of a counter-clockwise polygon, pointing out (to the right)."""
    d = np.roll(vertices, -1, axis=0) - vertices
    return np.column_stack([d[:, 1], -d[:, 0]]) / np.hypot(d[:, 0], d[:, 1])[:, None]


def edge_at(vertices: np.ndarray, point: np.ndarray, tolerance: float) -> int | None:
    """The index i of the edge v[i] → v[i+1] that `point` (2,) lies on, within `tolerance` [m], or None."""
    d = np.roll(vertices, -1, axis=0) - vertices
    t = np.clip(np.sum((point - vertices) * d, axis=1) / np.sum(d * d, axis=1), 0.0, 1.0)
    gap = np.hypot(*(point - vertices - t[:, None] * d).T)
    i = int(np.argmin(gap))
    return i if gap[i] <= tolerance else None


def contains(vertices: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Whether `points` (…, 2) lie inside the polygon (v, 2) (even–odd rule; the boundary is undecided)."""
    p = np.asarray(points, dtype=float)[..., None, :]
    a, b = vertices, np.roll(vertices, -1, axis=0)
    straddles = (a[:, 1] > p[..., 1]) != (b[:, 1] > p[..., 1])
    dy = np.where(straddles, b[:, 1] - a[:, 1], 1.0)
    x_cross = a[:, 0] + (p[..., 1] - a[:, 1]) * (b[:, 0] - a[:, 0]) / dy
    return np.sum(straddles & (p[..., 0] < x_cross), axis=-1) % 2 == 1


def boundary_distance(vertices: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance [m] (…) of `points` (…, 2) to the nearest edge of the polygon (v, 2)."""
    p = np.asarray(points, dtype=float)[..., None, :]
    a = vertices
    edge = np.roll(vertices, -1, axis=0) - a
    rel = p - a
    t = np.clip(np.sum(rel * edge, axis=-1) / np.maximum(np.sum(edge * edge, axis=-1), _EPS), 0.0, 1.0)
    gap = rel - t[..., None] * edge
    return np.sqrt(np.min(np.sum(gap * gap, axis=-1), axis=-1))


def signed_distance(vertices: np.ndarray, points: np.ndarray) -> np.ndarray:
    """Distance [m] (…) of `points` (…, 2) to the polygon's boundary: positive inside, negative outside."""
    d = boundary_distance(vertices, points)
    return np.where(contains(vertices, points), d, -d)


def footprint_clearance(vertices: np.ndarray, footprints: np.ndarray) -> np.ndarray:
    """Signed clearance [m] (m,) of convex footprints (m, k, 2) in the polygon (v, 2).

    Inside: the least distance between the two boundaries (exact: it is reached at a vertex of one of
    them). A footprint that leaves the polygon (a vertex outside, an outline vertex poking into it,
    or edges crossing) gets minus how deep it leaves: the farthest of its edge points (EDGE_SAMPLES
    per edge) outside, or of the outline's vertices inside it.
    """
    f = np.asarray(footprints, dtype=float)
    m, k, _ = f.shape
    f_next = np.roll(f, -1, axis=1)
    t = np.arange(EDGE_SAMPLES) / EDGE_SAMPLES
    samples = (f[:, :, None, :] + t[:, None] * (f_next - f)[:, :, None, :]).reshape(m, k * EDGE_SAMPLES, 2)
    sd = signed_distance(vertices, samples)  # (m, k·S), the footprint's vertices at every S-th
    # the outline's vertices against each footprint: inside it (a reflex corner poking in), and how far
    pv = np.broadcast_to(vertices, (m, *vertices.shape))
    rel_a = f[:, None, :, :]  # (m, 1, k, 2)
    rel_b = f_next[:, None, :, :]
    straddles = (rel_a[..., 1] > pv[:, :, None, 1]) != (rel_b[..., 1] > pv[:, :, None, 1])
    dy = np.where(straddles, rel_b[..., 1] - rel_a[..., 1], 1.0)
    x_cross = rel_a[..., 0] + (pv[:, :, None, 1] - rel_a[..., 1]) * (rel_b[..., 0] - rel_a[..., 0]) / dy
    poking = np.sum(straddles & (pv[:, :, None, 0] < x_cross), axis=-1) % 2 == 1  # (m, v)
    edge = rel_b - rel_a
    rel = pv[:, :, None, :] - rel_a
    tt = np.clip(np.sum(rel * edge, axis=-1) / np.maximum(np.sum(edge * edge, axis=-1), _EPS), 0.0, 1.0)
    gap = rel - tt[..., None] * edge
    to_footprint = np.sqrt(np.min(np.sum(gap * gap, axis=-1), axis=-1))  # (m, v)
    a, b = vertices, np.roll(vertices, -1, axis=0)
    crossed = _crossing(f[:, :, None, :], f_next[:, :, None, :], a, b).any(axis=(1, 2))
    out = (sd < 0).any(axis=1) | poking.any(axis=1) | crossed
    inside = np.minimum(sd[:, ::EDGE_SAMPLES].min(axis=1), to_footprint.min(axis=1))
    depth = np.maximum(np.maximum(-sd, 0.0).max(axis=1), np.where(poking, to_footprint, 0.0).max(axis=1))
    return np.where(out, -depth, inside)


def triangulate(vertices: np.ndarray) -> np.ndarray:
    """Triangles (v − 2, 3) of vertex indices covering the counter-clockwise simple polygon (v, 2): ear clipping.

    For drawing the surface as one filled mesh; O(v³) at worst, and outlines have few vertices.
    """
    left = list(range(len(vertices)))
    triangles: list[tuple[int, int, int]] = []
    while len(left) > 3:
        for k in range(len(left)):
            i, j, m = left[k - 1], left[k], left[(k + 1) % len(left)]
            a, b, c = vertices[i], vertices[j], vertices[m]
            if float(_cross(a, b, c)) <= _EPS:  # a reflex (or straight) corner is no ear
                continue
            others = vertices[[p for p in left if p not in (i, j, m)]]
            inside = (_cross(a, b, others) >= 0) & (_cross(b, c, others) >= 0) & (_cross(c, a, others) >= 0)
            if not inside.any():
                triangles.append((i, j, m))
                del left[k]
                break
        else:  # only straight corners left (collinear vertices): the rest has no area
            break
    if len(left) == 3:
        triangles.append((left[0], left[1], left[2]))
    return np.array(triangles, dtype=np.int64).reshape(-1, 3)
