"""Roller allocation by a QP: the surface velocities of a parcel's rollers that best deliver its commanded twist.

The rigid field v_Q = V + ω ẑ × (Q − P) is exact only when every roller can deliver it. A seized
roller (a zero under the parcel), one stuck at a steer angle, or a speed limit leaves the parcel
short of its command; the other rollers can make up for it, which is what this stage solves for.

The parcel moves with the weighted least-squares fit of its rollers' velocities w_i (world frame):
with J_i = [[1, 0, −r_i,y], [0, 1, r_i,x]], r_i = Q_i − P, and footprint weights α_i,

    t = (V_x, V_y, ω) = M w,        M = (Σ α_i J_iᵀJ_i)⁻¹ [α_1 J_1ᵀ … α_m J_mᵀ].

The QP over the free variables z (w = E z: two per free roller, the speed along its direction for
a stuck one, none for a dead one) is

    min m ‖S (M w − t_cmd)‖² + λ_change ‖w − w_prev‖² + λ_rigid ‖w − w_rigid‖²
    s.t. the inscribed speed octagon on every free roller, |s_i| ≤ speed_max on every stuck one,

with S = diag(1, 1, k) (k the footprint's radius of gyration, so ω counts as the rim speed it
causes and every term is in m/s) and w_rigid = J t_cmd. The fit term is counted once per roller
(m, the number of rollers given) because that is its curvature's scale: a common shift u of all
m rollers moves the fit by u but each regulariser by m|u|². So weighted, λ weighs a roller's
mean squared deviation against the twist error whatever the number of rollers under a parcel.
The defaults (1e-2, 1e-3) are small so that the fit dominates: a deliverable command is missed
by ~(λ_change + λ_rigid) of what the regularisers' targets miss it by (after a change of command,
the twist trails it by ~1 %; the plain sum, without the factor m, would trail by ~13 % at
m = 15), yet the QP is strictly convex, w_rigid picks the unshearing solution where the fit
leaves freedom, and w_prev keeps the rollers from hopping between equally good solutions.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from twin.control.qp import make_backend
from twin.models import scale_into

RIDGE = 1e-10  # relative Tikhonov ridge on Σ α JᵀJ: invisible unless fewer than two distinct points carry weight
_EDGE = math.cos(math.pi / 8)  # an inscribed regular octagon's apothem over its circumradius
# The octagon's diagonal rows n_k, k = 1, 3, 5, 7; rows k = 0, 2, 4, 6 are box bounds on (w_x, w_y).
_DIAGONALS = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]]) / math.sqrt(2.0)


@dataclass(frozen=True)
class AllocationResult:
    """The rollers' surface velocities and how far the twist they fit falls short of the command."""

    velocity: np.ndarray  # (m, 2) surface velocity of every roller given, world frame [m/s] (dead: 0)
    residual: float  # ‖S (M w − t_cmd)‖ [m/s]: what the rollers cannot deliver (0 when the command is deliverable)
    ok: bool  # False: the QP failed and the clipped rigid field was used
    solve_ms: float  # the backend's solve time [ms] (0 when every roller is dead: nothing to solve)


def _jacobians(rel: np.ndarray) -> np.ndarray:
    """[J_1ᵀ … J_mᵀ] (3, 2m) for rollers at `rel` (m, 2) from the parcel centre: rigid velocities are twist @ it."""
    jt = np.zeros((3, 2 * len(rel)))
    jt[0, 0::2] = 1.0
    jt[1, 1::2] = 1.0
    jt[2, 0::2] = -rel[:, 1]
    jt[2, 1::2] = rel[:, 0]
    return jt


def _fit_matrix(jt: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """M (3, 2m), the weighted least-squares twist of the rollers' velocities.

    Σ α JᵀJ = [[a, 0, −c], [0, a, d], [−c, d, f]] with a = Σα, (d, c) = Σα r, f = Σα|r|² is inverted
    by its adjugate in plain floats (a numpy 3×3 solve costs several times more at this size). It
    is singular when fewer than two distinct points carry weight (one point fixes V but not ω): a
    ridge of RIDGE × its mean diagonal then picks, of the twists that fit, the one least in |V|² + ω²
    (a tie-break, so mixed units do no harm); with all weights zero, M = 0 (the rollers move nothing).
    """
    weighted = jt * np.repeat(weights, 2)
    (a, _, minus_c), (_, _, d), (_, _, f) = (weighted @ jt.T).tolist()
    c = -minus_c
    ridge = RIDGE * ((2.0 * a + f) / 3.0 or 1.0)
    a, f = a + ridge, f + ridge
    det = a * (a * f - c * c - d * d)
    inverse = [[(a * f - d * d) / det, -c * d / det, a * c / det], [-c * d / det, (a * f - c * c) / det, -a * d / det]]
    return np.array([*inverse, [a * c / det, -a * d / det, a * a / det]]) @ weighted


def _sliding_fit(jt: np.ndarray, weights: np.ndarray, angle: np.ndarray, slides: np.ndarray) -> np.ndarray:
    """M (3, 2m) when the rollers in `slides` (m,) hold the parcel along their `angle` (m,) only.

    An omni-wheel's passive rollers let the parcel slide across its drive direction d, so only
    d · w enters the fit: M = (Σ α JᵀP J)⁻¹ [α JᵀP … ] with P = d dᵀ for those and I for the rest
    (`_fit_matrix` is the closed form of P = I), with the same ridge.
    """
    m = len(weights)
    projector = np.tile(np.eye(2), (m, 1, 1))
    d = np.column_stack([np.cos(angle[slides]), np.sin(angle[slides])])
    projector[slides] = d[:, :, None] * d[:, None, :]
    weighted = np.einsum("kmi,mij->kmj", jt.reshape(3, m, 2), projector).reshape(3, 2 * m) * np.repeat(weights, 2)
    normal = weighted @ jt.T
    normal += RIDGE * (np.trace(normal) / 3.0 or 1.0) * np.eye(3)
    return np.linalg.solve(normal, weighted)


@functools.cache
def _octagon(m: int) -> np.ndarray:
    """The diagonal octagon rows (4m, 2m) on the velocities of m rollers, block-diagonal (built once per m)."""
    rows = np.kron(np.eye(m), _DIAGONALS)
    rows.flags.writeable = False
    return rows


def _parametrisation(
    m: int, dead: np.ndarray | None, stuck_angle: np.ndarray | None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """E (2m, n) with w = E z, the variables' speed bounds over speed_max (n,), and which rollers are free (m,).

    Every roller not dead has its w_x column in z; a free one also its w_y column, a stuck one's
    column turns to its direction (its variable is the speed along it), a dead one has none.
    """
    if dead is None and stuck_angle is None:  # the common case, every roller free: E = I
        return np.eye(2 * m), np.full(2 * m, _EDGE), np.ones(m, bool)
    alive = np.ones(m, bool) if dead is None else ~dead
    angle = np.full(m, np.nan) if stuck_angle is None else stuck_angle
    free = alive & np.isnan(angle)
    stuck = np.flatnonzero(alive & ~free)
    e, bound = np.eye(2 * m), np.full(2 * m, _EDGE)
    e.flat[2 * stuck * (2 * m + 1)] = np.cos(angle[stuck])  # E[2i, 2i]
    e.flat[(2 * stuck + 1) * 2 * m + 2 * stuck] = np.sin(angle[stuck])  # E[2i + 1, 2i]
    bound[2 * stuck] = 1.0  # a stuck roller's speed is bounded exactly; a free one's box is the octagon's
    keep = np.repeat(alive, 2)
    keep[1::2] = free
    return e[:, keep], bound[keep], free


class QpAllocator:
    """Roller surface velocities from a parcel's commanded twist by a QP, with known faults and a speed limit.

    It keeps its backend between calls: a persistent piqp is updated in place while the number of
    variables and rows stays the same and set up again when rollers enter, leave or fail (measured,
    a set-up costs about what an update does: the interior-point iterations dominate).
    """

    def __init__(
        self,
        *,
        speed_max: float = math.inf,
        change_weight: float = 1e-2,
        rigid_weight: float = 1e-3,
        solver: str = "piqp",
    ) -> None:
        if not speed_max >= 0.0:
            raise ValueError(f"speed_max must be ≥ 0, not {speed_max}")
        if not (change_weight >= 0.0 and rigid_weight >= 0.0 and change_weight + rigid_weight > 0.0):
            # a zero sum leaves the QP without curvature where the fit has none: the solution is not unique
            raise ValueError(f"the weights must be ≥ 0 with a positive sum, not {change_weight}, {rigid_weight}")
        self.speed_max = speed_max
        self.change_weight = change_weight
        self.rigid_weight = rigid_weight
        self._backend = make_backend(solver)

    def allocate(
        self,
        points: np.ndarray,
        center: np.ndarray,
        weights: np.ndarray,
        twist: np.ndarray,
        gyration: float,
        *,
        dead: np.ndarray | None = None,
        stuck_angle: np.ndarray | None = None,
        slides: np.ndarray | None = None,
        previous: np.ndarray | None = None,
    ) -> AllocationResult:
        """Surface velocities for rollers at `points` (m, 2) under a parcel at `center` commanded to world `twist`.

        `weights` (m,) are the footprint weights α, `gyration` the footprint's radius of gyration [m]
        (> 0). `dead` (m,) marks seized rollers (held at 0, still in the fit), `stuck_angle` (m,) the
        steer angle of rollers that cannot steer (NaN where they can; a dead one stays dead).
        `slides` (m,) marks rollers that hold the parcel along their `stuck_angle` only (omni-wheels).
        `previous` (m, 2) are these rollers' last velocities; where None or NaN, the rigid field.
        """
        if not gyration > 0.0:
            raise ValueError(f"the radius of gyration must be > 0, not {gyration}")
        m = len(points)
        jt = _jacobians(points - center)
        if slides is not None and slides.any():
            fit = _sliding_fit(jt, weights, stuck_angle, slides)
        else:
            fit = _fit_matrix(jt, weights)
        scale = np.array([1.0, 1.0, gyration])
        rigid = twist @ jt
        last = rigid if previous is None else np.where(np.isnan(previous.reshape(-1)), rigid, previous.reshape(-1))
        e, bound, free = _parametrisation(m, dead, stuck_angle)
        if e.shape[1] == 0:  # every roller is dead (or none is given): nothing to choose
            velocity, ok, ms = np.zeros((m, 2)), True, 0.0
        else:
            z, ms = self._solve((scale[:, None] * fit) @ e, scale * twist, rigid @ e, last @ e, bound, free, e)
            ok = z is not None
            # on failure, the rigid field as far as the faults let it be delivered (its projection on E)
            velocity = scale_into((e @ (z if ok else rigid @ e)).reshape(-1, 2), self.speed_max)  # stuck stay stuck
        residual = float(np.linalg.norm(scale * (fit @ velocity.reshape(-1) - twist)))
        return AllocationResult(velocity=velocity, residual=residual, ok=ok, solve_ms=ms)

    def _solve(
        self,
        ke: np.ndarray,
        goal: np.ndarray,
        rigid: np.ndarray,
        last: np.ndarray,
        bound: np.ndarray,
        free: np.ndarray,
        e: np.ndarray,
    ) -> tuple[np.ndarray | None, float]:
        """The QP in z for K E = S M E (3, n), S t_cmd = `goal`, Eᵀ w_rigid = `rigid`, Eᵀ w_prev = `last`.

        E's columns are orthonormal (each picks one roller's component or a unit direction), so the
        regularisers' Hessian is a multiple of I and their pull on z is Eᵀ w: the QP is built in
        closed form. The octagon's diagonal rows act on the free rollers' velocities, G = G_w E.
        The objective goes to the solver divided by λ_change + λ_rigid: the Hessian's smallest
        eigenvalue is then 2, and piqp's tolerances (absolute, 1e-8) leave ~1e-7 m/s in w; at the
        objective's own scale its solutions differed from daqp's by up to ~5e-6 m/s.
        """
        n, m = len(rigid), len(free)
        total = self.change_weight + self.rigid_weight
        change, keep = self.change_weight / total, self.rigid_weight / total
        hessian = (2.0 * m / total) * (ke.T @ ke)
        hessian.flat[:: n + 1] += 2.0
        linear = -2.0 * ((m / total) * (goal @ ke) + change * last + keep * rigid)
        g = h = None
        if math.isfinite(self.speed_max) and free.any():
            g = _octagon(m)[np.repeat(free, 4)] @ e
            h = np.full(len(g), _EDGE * self.speed_max)
        return self._backend.solve(hessian, linear, -self.speed_max * bound, self.speed_max * bound, last, g, h)
