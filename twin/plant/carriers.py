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


def grip_rows(offsets: np.ndarray, angle: np.ndarray) -> np.ndarray:
    """Rows (k, 2m, 3) mapping a twist (v_x, v_y, ω) about the origin to each cell's velocity along, across it.

    `offsets` (m, 2): the cells' contact points from the origin [m]; `angle` (k, m) their drive
    directions [rad]. Row 2i is cell i's along its direction e = (cos, sin), e · (v + ω × r); row 2i + 1 across it.
    """
    c, s = np.cos(angle), np.sin(angle)
    rx, ry = offsets[:, 0], offsets[:, 1]
    rows = np.empty((*angle.shape, 2, 3))  # (k, m, along / across, 3), filled in place (np.stack costs more)
    rows[..., 0, 0], rows[..., 0, 1], rows[..., 0, 2] = c, s, s * rx - c * ry
    rows[..., 1, 0], rows[..., 1, 1], rows[..., 1, 2] = -s, c, c * rx + s * ry
    return rows.reshape(len(angle), -1, 3)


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
    belongs = (owner[None, :] == np.arange(len(own))[:, None]).astype(float)  # (n, m): the sums per parcel
    k, m = speed.shape
    held = grip.reshape(-1)  # (2m,) the gripped rows
    rows = grip_rows(offsets, angle) * held[None, :, None]  # (k, 2m, 3): free axes drop out
    target = np.zeros((k, 2 * m))
    target[:, 0::2] = speed
    target *= held
    both = np.repeat(belongs, 2, axis=1)  # (n, 2m): each cell's two rows
    outer = (rows[..., :, None] * rows[..., None, :]).reshape(k, 2 * m, 9)
    normal = (both @ outer).reshape(k, len(own), 3, 3) + PULL * np.eye(3)
    rhs = both @ (rows * target[..., None]) + PULL * own
    return np.linalg.solve(normal, rhs[..., None])[..., 0]
