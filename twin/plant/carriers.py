"""The rigid field a parcel's cells move it at: what the surface plant's carrier under the parcel moves with.

A parcel rests on several cells, each moving its contact point at its own surface velocity and
holding it only along the axes it grips (a roller along and across its direction; an omni-wheel
along its drive direction alone; a free-wheeling dead cell not along the way it rolls). MuJoCo's
friction is a soft constraint: below the cone, a contact's friction force grows with its slip,
each contact alike. So on the contact plant a parcel on cells that disagree (a seized cell among
driven ones, a saturated allocation, steering still turning) slips on all of them in proportion,
and settles at the twist that leaves the least squared slip over the gripped axes — the least
squares fit of the cells' velocities, solved here per parcel and time. Where the cells agree (a
rigid allocation, settled cells) it is their own field. Along directions no cell grips the
parcel keeps its own twist (a small pull towards it keeps every solve regular).

Measured against the contact plant (`conveyor`, 10 % seized rollers, seeds 0–3): 3.3–5.3 mm RMS
against 2.3–14.5 mm; the least total slip (Coulomb's rule for rigid friction, where the agreeing
cells hold the parcel and a seized one slides under it) gave 1.3–1.4 mm, as if nothing were seized.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from twin.compiled import arg, jit, warm_with

if TYPE_CHECKING:
    from twin.cells.base import Drives

PULL = 1e-6  # weight of the parcel's own twist against one gripping axis


def cell_grip(drives: Drives, freewheel: np.ndarray) -> np.ndarray:
    """(n, 2) 1 where each cell holds a parcel along / across its drive direction, else 0.

    Along: every cell but a free-wheeling dead one (`freewheel`); across: every cell but one that
    lets a parcel slide that way (an omni-wheel's passive rollers, `drives.slides`).
    """
    slides = np.zeros(len(freewheel), dtype=bool) if drives.slides is None else drives.slides
    return np.column_stack([~freewheel, ~slides]).astype(float)


def carried_twist(
    offsets: np.ndarray, angle: np.ndarray, speed: np.ndarray, grip: np.ndarray, own: np.ndarray
) -> np.ndarray:
    """The twists (k, 3) about the origin the cells move the parcel at, one per time of `angle`/`speed` (k, m).

    `speed` [m/s] along each cell's direction (nothing across it); `grip` (m, 2) 1 where a cell holds
    the parcel along / across its direction, else 0; `own` (3,) the parcel's twist about the origin.
    """
    return carried_twists(offsets, np.zeros(len(offsets), dtype=int), angle, speed, grip, own[None])[:, 0]


def carried_twists(
    offsets: np.ndarray, owner: np.ndarray, angle: np.ndarray, speed: np.ndarray, grip: np.ndarray, own: np.ndarray
) -> np.ndarray:
    """`carried_twist` for several parcels at once: the twists (k, n, 3), each about its own parcel's origin.

    `owner` (m,) which of the n parcels (`own` (n, 3)) each cell is under; `offsets` (m, 2) from that
    parcel's origin. A parcel with no cells keeps its own twist.
    """
    out = np.empty((speed.shape[0], len(own), 3))
    _fit(
        arg(offsets),
        arg(owner, np.int64),
        arg(angle),
        arg(speed),
        arg(grip),
        arg(own),
        out,
    )
    return out


@jit
def _fit(offsets, owner, angle, speed, grip, own, out):
    """`carried_twists`' normal equations, per time and parcel a 3 × 3 solve (Cholesky: it is positive definite).

    Compiled: in numpy the same fit cost 0.13 ms a control step, a tenth of the surface plant's step.
    """
    k, m = speed.shape
    n = own.shape[0]
    for t in range(k):
        for p in range(n):
            a = np.zeros((3, 3))
            b = np.zeros(3)
            for d in range(3):
                a[d, d] = PULL
                b[d] = PULL * own[p, d]
            for i in range(m):
                if owner[i] != p:
                    continue
                c, s = np.cos(angle[t, i]), np.sin(angle[t, i])
                rx, ry = offsets[i, 0], offsets[i, 1]
                # a twist's velocity at the cell's point, v + ω ẑ × r, along its direction e and across it
                along = (c, s, s * rx - c * ry)
                across = (-s, c, c * rx + s * ry)
                for r in range(3):
                    for q in range(3):
                        a[r, q] += grip[i, 0] * along[r] * along[q] + grip[i, 1] * across[r] * across[q]
                    b[r] += grip[i, 0] * speed[t, i] * along[r]
            # Cholesky: a = L Lᵀ, then L y = b, Lᵀ x = y
            for r in range(3):
                for q in range(r + 1):
                    acc = a[r, q]
                    for c2 in range(q):
                        acc -= a[r, c2] * a[q, c2]
                    a[r, q] = np.sqrt(acc) if r == q else acc / a[q, q]
            for r in range(3):
                acc = b[r]
                for c2 in range(r):
                    acc -= a[r, c2] * b[c2]
                b[r] = acc / a[r, r]
            for r in range(2, -1, -1):
                acc = b[r]
                for c2 in range(r + 1, 3):
                    acc -= a[c2, r] * b[c2]
                b[r] = acc / a[r, r]
            out[t, p] = b


warm_with(
    lambda: carried_twists(
        np.zeros((1, 2)), np.zeros(1, int), np.zeros((1, 1)), np.zeros((1, 1)), np.ones((1, 2)), np.zeros((1, 3))
    )
)
