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

from twin.flow.geometry import edge_normals, footprints_at

SLACK_MAX = 1e3  # [m] upper bound of a separation slack in either MPC: far beyond any surface, so never binding


@dataclass(frozen=True)
class SeparationRows:
    """Rows n_kᵀ p_{stage_k} ≥ bound_k − s_{group_k}: normals (m, 2), bounds (m,), stages (m,) in 1..H, groups (m,).

    `edges` (m,): where the footprint itself must stay beyond, n_kᵀ v ≥ edge_k for its corners v: the
    line the parcel keeps to (drawn in a flow's recording).
    """

    normals: np.ndarray
    bounds: np.ndarray
    stages: np.ndarray
    groups: np.ndarray
    n_groups: int
    edges: np.ndarray

    def lines(self, centre: np.ndarray, half_length: float = 0.2) -> np.ndarray:
        """The first stage's lines as segments (g, 2, 2) [m] centred where `centre` (2,) projects onto each."""
        first = self.stages == 1
        n, edge = self.normals[first], self.edges[first]
        foot = centre[None, :2] + (edge - n @ centre[:2])[:, None] * n
        along = np.column_stack([-n[:, 1], n[:, 0]]) * half_length
        return np.stack([foot - along, foot + along], axis=1)


def separation_rows(
    own: np.ndarray, footprint: np.ndarray, others: list[tuple[np.ndarray, np.ndarray]], margin: float
) -> SeparationRows:
    """Rows keeping a parcel near poses `own` (H, 3) `margin` [m] from each of `others` [(poses (H, 3), footprint)].

    `own` and the others' poses are stages 1..H of the horizon; footprints are corners (k, 2) in the
    parcel frame. Neighbours with footprints of as many corners are measured at once.
    """
    h, m = len(own), len(others)
    if not m:
        empty = np.zeros(0)
        return SeparationRows(np.zeros((0, 2)), empty, empty.astype(int), empty.astype(int), 0, empty)
    mine = footprints_at(footprint, own)  # (H, k, 2)
    normals, bounds, edges = np.zeros((m, h, 2)), np.zeros((m, h)), np.zeros((m, h))
    by_size: dict[int, list[int]] = {}
    for g, (_, fp) in enumerate(others):
        by_size.setdefault(len(fp), []).append(g)
    own_axes = edge_normals(mine)
    for members in by_size.values():
        theirs = np.stack([footprints_at(others[g][1], others[g][0][:h]) for g in members])  # (g, H, k, 2)
        mine_axes = np.broadcast_to(own_axes, (len(members), *own_axes.shape))
        axes = np.concatenate([mine_axes, edge_normals(theirs)], axis=2)
        axes = np.concatenate([axes, -axes], axis=2)  # (g, H, c, 2): each candidate, both senses
        lo_mine = (axes @ mine.swapaxes(-1, -2)).min(axis=3)  # (g, H, c): projections of the corners
        hi_theirs = (axes @ theirs.swapaxes(-1, -2)).max(axis=3)
        best = np.argmax(lo_mine - hi_theirs, axis=2)[..., None]  # the axis with the widest gap (least overlap)
        n = np.take_along_axis(axes, best[..., None], axis=2)[:, :, 0]  # (g, H, 2)
        extent = (n[:, :, None, :] @ (mine - own[:, None, :2]).swapaxes(-1, -2)).min(axis=(2, 3))  # ≤ 0: behind
        normals[members] = n
        edges[members] = np.take_along_axis(hi_theirs, best, axis=2)[..., 0] + margin
        bounds[members] = edges[members] - extent
    stages = np.tile(np.arange(1, h + 1), m)
    groups = np.repeat(np.arange(m), h)
    return SeparationRows(normals.reshape(-1, 2), bounds.reshape(-1), stages, groups, m, edges.reshape(-1))
