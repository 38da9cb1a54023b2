"""Separation constraints (`flow.coordination = "mpc"`): each parcel's MPC keeps clear of its neighbours' footprints.

Over its horizon a parcel keeps to one side of a line between its footprint and each higher-priority
neighbour's predicted footprint (the coordinator's priority, arrival order, decides who yields: the
later parcel). The line is the separating axis of the two footprints at the poses predicted last
(the edge normal of either box that leaves the widest gap), held fixed for the solve, so that the
constraint is linear in the parcel's predicted centre p_i:

    n_iᵀ p_i ≥ max_B(n_iᵀ b) − min_A(n_iᵀ (a − p̂_i)) + margin − s,    s ≥ 0 (one slack per neighbour)

(A the parcel's footprint corners at its previous heading, B the neighbour's). The slack, weighed
heavily in the cost, keeps the QP feasible when noise has already pushed the two closer.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from twin.flow.geometry import footprints_at


@dataclass(frozen=True)
class SeparationRows:
    """Rows n_kᵀ p_{stage_k} ≥ bound_k − s_{group_k}: normals (m, 2), bounds (m,), stages (m,) in 1..H, groups (m,)."""

    normals: np.ndarray
    bounds: np.ndarray
    stages: np.ndarray
    groups: np.ndarray
    n_groups: int


def _axes(corners: np.ndarray) -> np.ndarray:
    """Unit edge normals (T, k, 2) of convex polygons (T, k, 2), both senses left to the caller."""
    edges = np.roll(corners, -1, axis=1) - corners
    normal = np.stack([edges[..., 1], -edges[..., 0]], axis=-1)
    return normal / np.maximum(np.linalg.norm(normal, axis=-1, keepdims=True), 1e-12)


def separation_rows(
    own: np.ndarray, footprint: np.ndarray, others: list[tuple[np.ndarray, np.ndarray]], margin: float
) -> SeparationRows:
    """Rows keeping a parcel near poses `own` (H, 3) `margin` [m] from each of `others` [(poses (H, 3), footprint)].

    `own` and the others' poses are stages 1..H of the horizon; footprints are corners (k, 2) in the parcel frame.
    """
    h = len(own)
    mine = footprints_at(footprint, own)  # (H, k, 2)
    normals, bounds, stages, groups = [], [], [], []
    for g, (poses, fp) in enumerate(others):
        theirs = footprints_at(fp, poses[:h])
        axes = np.concatenate([_axes(mine), _axes(theirs)], axis=1)
        axes = np.concatenate([axes, -axes], axis=1)  # (H, c, 2): each candidate, both senses
        lo_mine = np.min(np.einsum("tcd,tkd->tck", axes, mine), axis=2)
        hi_theirs = np.max(np.einsum("tcd,tkd->tck", axes, theirs), axis=2)
        best = np.argmax(lo_mine - hi_theirs, axis=1)  # the axis with the widest gap (least overlap)
        n = axes[np.arange(h), best]
        extent = np.min(np.einsum("td,tkd->tk", n, mine - own[:, None, :2]), axis=1)  # ≤ 0: corner behind centre
        normals.append(n)
        bounds.append(hi_theirs[np.arange(h), best] - extent + margin)
        stages.append(np.arange(1, h + 1))
        groups.append(np.full(h, g))
    if not others:
        empty = np.zeros(0)
        return SeparationRows(np.zeros((0, 2)), empty, empty.astype(int), empty.astype(int), 0)
    return SeparationRows(
        np.concatenate(normals), np.concatenate(bounds), np.concatenate(stages), np.concatenate(groups), len(others)
    )
