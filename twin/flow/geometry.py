"""Footprints in the plane: where a parcel's outline is at a pose, and how far apart two outlines are.

Over many rows at once (times or pairs), compiled: the planner checks whole planned trajectories
against each other, and the flow loop measures the clearance of every pair on the surface every step.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from twin.compiled import arg, jit, warm_with


def footprints_at(footprint: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """The body-frame polygon `footprint` (k, 2) placed at `poses` (T, 3): world outlines (T, k, 2) [m]."""
    poses = arg(np.atleast_2d(poses))
    out = np.empty((len(poses), len(footprint), 2))
    _place(arg(footprint), poses, out)
    return out


@jit
def _place(footprint, poses, out):
    """`footprints_at`'s loop, the vectorised arithmetic term for term (in numpy: 10 µs a parcel and flow step)."""
    for t in range(len(poses)):
        c, s = np.cos(poses[t, 2]), np.sin(poses[t, 2])
        for v in range(len(footprint)):
            fx, fy = footprint[v, 0], footprint[v, 1]
            out[t, v, 0] = poses[t, 0] + c * fx - s * fy
            out[t, v, 1] = poses[t, 1] + s * fx + c * fy


def edge_normals(poly: np.ndarray) -> np.ndarray:
    """Unit edge normals (T, k, 2) of polygons (T, k, 2)."""
    edges = np.roll(poly, -1, axis=-2) - poly
    normals = np.stack([edges[..., 1], -edges[..., 0]], axis=-1)
    return normals / np.linalg.norm(normals, axis=-1, keepdims=True)


@jit
def _apart_along(poly, a, b):
    """Whether one of convex polygon `poly`'s edge normals separates polygons a (k, 2) and b (m, 2)."""
    k = len(poly)
    for i in range(k):
        nx = poly[(i + 1) % k, 1] - poly[i, 1]
        ny = poly[i, 0] - poly[(i + 1) % k, 0]
        size = np.sqrt(nx * nx + ny * ny)
        if size == 0.0:  # a repeated vertex: no edge, no axis (numpy's NaN normal separated nothing either)
            continue
        nx, ny = nx / size, ny / size
        a_lo, a_hi, b_lo, b_hi = np.inf, -np.inf, np.inf, -np.inf
        for v in range(len(a)):
            d = nx * a[v, 0] + ny * a[v, 1]
            a_lo, a_hi = min(a_lo, d), max(a_hi, d)
        for v in range(len(b)):
            d = nx * b[v, 0] + ny * b[v, 1]
            b_lo, b_hi = min(b_lo, d), max(b_hi, d)
        if a_hi <= b_lo or b_hi <= a_lo:
            return True
    return False


@jit
def _overlap(a, b):
    """Whether convex polygons a (k, 2) and b (m, 2) overlap: no edge normal of either separates them."""
    return not (_apart_along(a, a, b) or _apart_along(b, a, b))


@jit
def _vertex_edge(points, poly):
    """Least squared distance from any of `points` (k, 2) to any edge of polygon `poly` (m, 2)."""
    m, least = len(poly), np.inf
    for e in range(m):
        sx, sy = poly[e, 0], poly[e, 1]
        ex, ey = poly[(e + 1) % m, 0] - sx, poly[(e + 1) % m, 1] - sy
        length = max(ex * ex + ey * ey, 1e-300)
        for v in range(len(points)):
            rx, ry = points[v, 0] - sx, points[v, 1] - sy
            t = min(max((rx * ex + ry * ey) / length, 0.0), 1.0)
            gx, gy = rx - t * ex, ry - t * ey
            least = min(least, gx * gx + gy * gy)
    return least


@jit
def _distance(a, b):
    """The distance between convex polygons a (k, 2) and b (m, 2); 0 where they overlap.

    Apart, the closest points are a vertex of one and an edge of the other, so the least
    vertex-to-edge distance both ways is exact.
    """
    if _overlap(a, b):
        return 0.0
    return np.sqrt(min(_vertex_edge(a, b), _vertex_edge(b, a)))


@jit
def _overlaps(a, b):
    """Per row of polygons a (T, k, 2) and b (T, m, 2): whether they overlap."""
    out = np.empty(len(a), dtype=np.bool_)
    for t in range(len(a)):
        out[t] = _overlap(a[t], b[t])
    return out


@jit
def _distances(a, b):
    """Per row of polygons a (T, k, 2) and b (T, m, 2): their distance."""
    out = np.empty(len(a))
    for t in range(len(a)):
        out[t] = _distance(a[t], b[t])
    return out


@jit
def _least(points, starts):
    """The least distance between two of the polygons packed in `points` (polygon i: rows starts[i]:starts[i+1])."""
    least = np.inf
    for i in range(len(starts) - 1):
        for j in range(i + 1, len(starts) - 1):
            d = _distance(points[starts[i] : starts[i + 1]], points[starts[j] : starts[j + 1]])
            least = min(least, d)
    return least


def _pairs(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """a and b as the kernels' arguments, refused unless they hold as many polygons (rows T) each."""
    a, b = arg(a), arg(b)
    if a.ndim != 3 or b.ndim != 3 or len(a) != len(b):
        raise ValueError(f"polygons (T, k, 2) and (T, m, 2) pair by row; got shapes {a.shape} and {b.shape}")
    return a, b


def overlapping(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether convex polygons a (T, k, 2) and b (T, m, 2) overlap, per row (T,): no separating edge normal."""
    return _overlaps(*_pairs(a, b))


def distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distance (T,) between convex polygons a (T, k, 2) and b (T, m, 2); 0 where they overlap."""
    return _distances(*_pairs(a, b))


def least_distance(outlines: Sequence[np.ndarray]) -> float:
    """The least distance between two of the convex polygons `outlines` (each (k_i, 2)); inf for fewer than two."""
    counts = np.array([len(o) for o in outlines], dtype=np.int64)
    starts = np.concatenate([np.zeros(1, np.int64), np.cumsum(counts)])
    packed = np.concatenate(outlines) if len(outlines) else np.zeros((0, 2))
    return float(_least(arg(packed), starts))


_SQUARE = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
warm_with(lambda: _place(_SQUARE, np.zeros((1, 3)), np.empty((1, 4, 2))))
warm_with(lambda: _overlaps(_SQUARE[None], _SQUARE[None]))
warm_with(lambda: _distances(_SQUARE[None], _SQUARE[None]))
warm_with(lambda: _least(_SQUARE, np.array([0, 2, 4], dtype=np.int64)))
