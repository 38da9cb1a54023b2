"""Footprints in the plane: where a parcel's outline is at a pose, and how far apart two outlines are.

Vectorised over time (or pairs): the planner checks whole planned trajectories against each other,
and the flow loop measures the clearance of every pair on the surface every step.
"""

from __future__ import annotations

import numpy as np


def footprints_at(footprint: np.ndarray, poses: np.ndarray) -> np.ndarray:
    """The body-frame polygon `footprint` (k, 2) placed at `poses` (T, 3): world outlines (T, k, 2) [m]."""
    poses = np.atleast_2d(poses)
    c, s = np.cos(poses[:, 2])[:, None], np.sin(poses[:, 2])[:, None]
    fx, fy = footprint[:, 0], footprint[:, 1]
    return np.stack([poses[:, :1] + c * fx - s * fy, poses[:, 1:2] + s * fx + c * fy], axis=-1)


def edge_normals(poly: np.ndarray) -> np.ndarray:
    """Unit edge normals (T, k, 2) of polygons (T, k, 2)."""
    edges = np.roll(poly, -1, axis=-2) - poly
    normals = np.stack([edges[..., 1], -edges[..., 0]], axis=-1)
    return normals / np.linalg.norm(normals, axis=-1, keepdims=True)


def overlapping(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether convex polygons a (T, k, 2) and b (T, m, 2) overlap, per row (T,): no separating edge normal."""
    axes = np.concatenate([edge_normals(a), edge_normals(b)], axis=-2)  # (T, k + m, 2)
    pa = np.einsum("tad,tvd->tav", axes, a)
    pb = np.einsum("tad,tvd->tav", axes, b)
    apart = (pa.max(axis=-1) <= pb.min(axis=-1)) | (pb.max(axis=-1) <= pa.min(axis=-1))
    return ~apart.any(axis=-1)


def _point_segment(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Least distance (T,) from any of `points` (T, k, 2) to any edge of polygons `poly` (T, m, 2)."""
    start = poly[:, None, :, :]
    edge = (np.roll(poly, -1, axis=-2) - poly)[:, None, :, :]
    rel = points[:, :, None, :] - start
    t = np.clip(np.sum(rel * edge, axis=-1) / np.maximum(np.sum(edge * edge, axis=-1), 1e-300), 0.0, 1.0)
    gap = rel - t[..., None] * edge
    return np.sqrt(np.min(np.sum(gap * gap, axis=-1), axis=(1, 2)))


def distance(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Euclidean distance (T,) between convex polygons a (T, k, 2) and b (T, m, 2); 0 where they overlap.

    Apart, the closest points are a vertex of one and an edge of the other, so the least
    vertex-to-edge distance both ways is exact.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    gap = np.minimum(_point_segment(a, b), _point_segment(b, a))
    return np.where(overlapping(a, b), 0.0, gap)
