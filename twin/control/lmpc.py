"""Linear MPC (paper Eq. 5) as a condensed QP, solved by a persistent piqp (default) or any qpsolvers backend.

All three formulations share one error model, a linear time-varying system in deviations
δ = x − x̄ from a nominal trajectory x̄ with inputs ũ = u − ū:

    δ(i+1) = A_i δ(i) + B_i ũ(i) + c_i,        c_i = F(x̄_i, ū_i) − x̄_{i+1}

- ``paper``: x̄ ≡ x_r, ū ≡ u_r, the pose and input of the previous iteration (the first step uses
  the current pose and u = 0), one (A_r, B_r) for the whole horizon, targets x_R(i) − x_r, R on
  u − u_r. The paper's Eq. 3 leaves out the drift c = Ts f(x_r, u_r); without it the model would
  predict a standing parcel at ũ = 0, so it is kept here.
- ``tracking``: x̄ = x_R, ū = u_R along the reference (the error model usual in unicycle MPC),
  targets 0, R on u − u_R.
- ``delta_u``: the tracking model with R replaced by a penalty on Δu (paper Sec. V).

The bounds G u ≤ b of Eq. 5 are box bounds on u itself (|v| ≤ v̄, |ω| ≤ ω̄), shifted into ũ.
Any other model (`twin.models.ParcelModel`) uses the same code: the holonomic model's speed bound
|(v_x, v_y)| ≤ v̄ is the inscribed regular octagon (8 rows per stage: never faster than v̄, at
least cos(π/8) v̄ ≈ 0.92 v̄ in any direction), and friction dynamics bound each input's change
from the parcel's twist, |u(i) − ν(i)| ≤ (a_max, α_max) Ts (the translation again as an octagon
for the holonomic model). These rows are affine in ũ through the prediction, so they condense
exactly into G ũ ≤ h. With friction dynamics the ``paper`` formulation is ``tracking`` (linearised
along the reference, R on u − u_ref): linearised at the previous point, the lag term
of the friction ramp made the input ring at half the control rate (conveyor, kinematic plant:
28.8 mm RMS against 2.5 mm along the reference).

The condensing (linearization, Γ, P, q) is written once as a CasADi expression and evaluated per
step through CasADi's buffer interface, which costs well under a microsecond: in plain numpy the
same build took ~50 µs, more than the solve (tests check it against the textbook recursion).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import casadi as ca
import numpy as np

from twin.control.base import ControlResult, model_state, outcome
from twin.control.qp import QPBackend, make_backend
from twin.control.separation import SLACK_MAX, SeparationRows
from twin.models import NX, ParcelModel
from twin.planar import wrap_scalar
from twin.scenario.schema import ControllerConfig


@dataclass(frozen=True)
class CondensedQP:
    """min ½ ũᵀPũ + qᵀũ s.t. lb ≤ ũ ≤ ub and G ũ ≤ h, plus what maps ũ back to inputs and predicted states."""

    P: np.ndarray
    q: np.ndarray
    lb: np.ndarray
    ub: np.ndarray
    u_nominal: np.ndarray  # ū (nu·H,): u = ũ + ū
    free: np.ndarray  # predicted states (H+1, nx) at ũ = 0
    gamma: np.ndarray  # (nx(H+1), nu·H): predicted states = free + gamma ũ
    G: np.ndarray | None = None  # (rows, nu·H) general inequality rows; None for a box-only model
    h: np.ndarray | None = None

    def predict(self, u_tilde: np.ndarray) -> np.ndarray:
        """Predicted states (H+1, nx) of the linear model under ũ (nu·H,)."""
        return self.free + (self.gamma @ u_tilde).reshape(len(self.free), -1)


def speed_rows(
    vx: ca.SX, vy: ca.SX, radius: ca.SX | float, *, exact: bool = False
) -> list[tuple[ca.SX, ca.SX | float]]:
    """|(vx, vy)| ≤ radius as (expression ≤ bound) rows.

    The exact disc (one nonlinear row, the NMPC's) or the regular octagon inscribed in it,
    n_k·(vx, vy) ≤ r cos(π/8) (eight linear rows, the QP's).
    """
    if exact:
        return [(vx**2 + vy**2, radius**2)]
    reach = radius * np.cos(np.pi / 8)
    return [(np.cos(a) * vx + np.sin(a) * vy, reach) for a in np.arange(8) * np.pi / 4]


def input_rows(
    model: ParcelModel,
    cfg: ControllerConfig,
    u: ca.SX,
    state: ca.SX,
    *,
    exact: bool = False,
    limits: ca.SX | None = None,
) -> list[tuple[ca.SX, ca.SX | float]]:
    """The (expression ≤ bound) rows one stage adds beyond the input box: speed bound, friction limits.

    `exact` bounds planar speeds by their disc (the NMPC) instead of its octagon (the LMPC). `limits`
    (nu,) stand for the model's rate limits in the bounds; which rows there are still follows the
    model's own (a row for each finite one).
    """
    rows: list[tuple[ca.SX, ca.SX | float]] = []
    if model.kind == "holonomic":
        rows += speed_rows(u[0], u[1], cfg.v_max, exact=exact)
    if model.dynamics == "friction":
        change = u - state[NX:]
        own = model.rate_limits(cfg.ts)
        finite = np.isfinite(own)
        lim = own if limits is None else limits
        if finite[0] and model.kind == "holonomic":
            rows += speed_rows(change[0], change[1], lim[0], exact=exact)
        elif finite[0]:
            rows += [(change[0], lim[0]), (-change[0], lim[0])]
        if finite[-1]:
            rows += [(change[-1], lim[-1]), (-change[-1], lim[-1])]
    return rows


def input_weights(model: ParcelModel, weights: tuple[float, ...]) -> list[float]:
    """(v, ω) weights spread over the model's inputs: the holonomic model weighs v_x and v_y alike."""
    return list(weights) if model.nu == 2 else [weights[0], weights[0], weights[1]]


def input_bounds(model: ParcelModel, cfg: ControllerConfig) -> list[float]:
    """The box |u| ≤ ū of one stage (the speed rows of `input_rows` bound the holonomic speed itself)."""
    return [cfg.v_max, cfg.omega_max] if model.nu == 2 else [cfg.v_max, cfg.v_max, cfg.omega_max]


def bind_buffers(
    fn: ca.Function, inputs: Sequence[np.ndarray], outputs: Sequence[np.ndarray]
) -> tuple[ca.FunctionBuffer, Callable[[], None]]:
    """fn's buffer interface reading `inputs` and writing `outputs` in place: (buffer, evaluator).

    The buffer must outlive the evaluator, and the arrays the buffer (the caller keeps all three).
    `arr.data` is `memoryview(arr)`, the view CasADi's binding takes.
    """
    buffer, evaluate = fn.buffer()
    # casadi's stub lists the byte size as a third argument; the binding takes it from the memoryview
    # and rejects a third argument, so the stub is wrong here
    for i, arr in enumerate(inputs):
        buffer.set_arg(i, arr.data)  # type: ignore[call-arg]
    for i, arr in enumerate(outputs):
        buffer.set_res(i, arr.data)  # type: ignore[call-arg]
    return buffer, evaluate


def condensing_function(cfg: ControllerConfig, model: ParcelModel | None = None) -> ca.Function:
    """qp(x0, x_lin, u_prev, x_ref, u_ref, limits) → (P, q, lb, ub, ū, free, Γ[, G, h]) for `cfg.lmpc.formulation`.

    x0 is the measured state (heading already next to θ_ref), (x_lin, u_prev) the previous state and
    input, x_ref (nx, H+1) and u_ref (nu, H) the reference window, all column-major; `limits` the
    model's rate limits (`rate_limits(ts)`; any value where one is infinite). They are an argument so
    that the parcels of a flow, whose limits differ, share one function: building one takes ~10 ms,
    a parcel's whole share of a step's work many times over.
    """
    model = model or ParcelModel()
    finite = tuple(bool(f) for f in np.isfinite(model.rate_limits(cfg.ts)))
    return _condensing_function(cfg, ParcelModel(model.kind, model.dynamics), finite)


@functools.lru_cache(maxsize=32)
def _condensing_function(cfg: ControllerConfig, shape: ParcelModel, finite: tuple[bool, ...]) -> ca.Function:
    """`condensing_function` of the models of kind and dynamics `shape` with rate limits finite where `finite` says."""
    nx, nu = shape.nx, shape.nu
    # a model with limits exactly where these are finite: the rows it has are the rows every such model has
    model = ParcelModel(shape.kind, shape.dynamics, *(1.0 if f else math.inf for f in (finite[0], finite[-1])))
    h, form = cfg.horizon, cfg.lmpc.formulation
    if form == "paper" and model.dynamics == "friction":
        form = "tracking"  # see the module docstring
    x0, x_lin, u_prev = ca.SX.sym("x0", nx), ca.SX.sym("x_lin", nx), ca.SX.sym("u_prev", nu)
    x_ref, u_ref = ca.SX.sym("x_ref", nx, h + 1), ca.SX.sym("u_ref", nu, h)
    limits = ca.SX.sym("limits", nu)
    used = ca.vertcat(*(limits[i] if f else ca.SX(math.inf) for i, f in enumerate(finite)))
    xs, us = ca.SX.sym("x", nx), ca.SX.sym("u", nu)
    f = model.step_function(cfg.ts, "euler", limits_input=True)(xs, us, used)  # the Euler step (Eq. 2)
    jac = ca.Function("euler_jacobians", [xs, us, limits], [f, ca.jacobian(f, xs), ca.jacobian(f, us)])
    u_tilde = ca.SX.sym("u_tilde", nu * h)
    if form == "paper":
        x_nom = ca.repmat(x_lin, 1, h + 1)
        u_nom = ca.repmat(u_prev, 1, h)
        f_r, a_r, b_r = jac(x_lin, u_prev, limits)
        stages = [(a_r, b_r, f_r - x_lin)] * h
    else:
        x_nom, u_nom = x_ref, u_ref
        stages = []
        for i in range(h):
            f_i, a_i, b_i = jac(x_ref[:, i], u_ref[:, i], limits)
            stages.append((a_i, b_i, f_i - x_ref[:, i + 1]))
    delta = x0 - x_nom[:, 0]
    predicted = [x0]
    cost = ca.SX(0)
    q = ca.diag(ca.DM(cfg.q))
    u_abs = ca.vec(u_nom) + u_tilde
    rows = []
    for i, (a_i, b_i, c_i) in enumerate(stages):
        rows += input_rows(model, cfg, u_abs[nu * i : nu * (i + 1)], predicted[-1], limits=used)
        delta = a_i @ delta + b_i @ u_tilde[nu * i : nu * (i + 1)] + c_i
        x_i = x_nom[:, i + 1] + delta
        predicted.append(x_i)
        err = x_i[:NX] - x_ref[:NX, i + 1]
        cost += ca.bilin(q, err, err)
    if form == "delta_u":
        du = u_abs - ca.vertcat(u_prev, u_abs[: nu * (h - 1)])
        cost += ca.bilin(ca.diag(ca.repmat(ca.DM(input_weights(model, cfg.lmpc.r_delta)), h, 1)), du, du)
    else:
        cost += ca.bilin(ca.diag(ca.repmat(ca.DM(input_weights(model, cfg.lmpc.r)), h, 1)), u_tilde, u_tilde)
    hess, grad = ca.hessian(cost, u_tilde)
    zero = ca.DM.zeros(nu * h)
    grad0 = ca.substitute(grad, u_tilde, zero)
    pred = ca.vertcat(*predicted)
    pred0 = ca.substitute(pred, u_tilde, zero)
    gamma = ca.jacobian(pred, u_tilde)  # exact: the prediction is affine in ũ
    u_max = ca.DM(np.tile(input_bounds(model, cfg), h))
    u_flat = ca.vec(u_nom)
    outputs = [
        ca.densify(hess),
        ca.densify(grad0),
        -u_max - u_flat,
        u_max - u_flat,
        ca.densify(u_flat),
        ca.densify(pred0),
        ca.densify(gamma),
    ]
    names = ["P", "q", "lb", "ub", "u_nom", "free", "gamma_t"]
    if rows:
        g = ca.vertcat(*(expr for expr, _ in rows))
        bound = ca.vertcat(*(limit for _, limit in rows))
        # Gᵀ, so that the column-major buffer holds G row by row (the C order the solvers take)
        outputs += [ca.densify(ca.jacobian(g, u_tilde).T), ca.densify(bound - ca.substitute(g, u_tilde, zero))]
        names += ["G_t", "h"]
    return ca.Function(
        "lmpc_qp",
        [x0, x_lin, u_prev, x_ref, u_ref, limits],
        outputs,
        ["x0", "x_lin", "u_prev", "x_ref", "u_ref", "limits"],
        names,
    )


class LinearMPC:
    """Paper Eq. 5 with a selectable formulation and parcel model; the QP expression is generated once.

    A step writes into persistent buffers and reads the QP straight from them. Its QP has 10
    variables: each numpy call, gather or temporary costs a visible share of the step (piqp's
    update and solve are ~60 % of it), so the step makes as few as it can.
    """

    def __init__(
        self, cfg: ControllerConfig, model: ParcelModel | None = None, *, backend: QPBackend | None = None
    ) -> None:
        """`backend` replaces the one `cfg.lmpc.solver` names (tests use a failing one)."""
        self.model = model = model or ParcelModel()
        self.horizon = h = cfg.horizon
        self.slack = 0.0  # the largest slack of the last separated solve [m] (flow.coordination = "mpc")
        self._budget = cfg.time_budget_ms
        self.formulation = cfg.lmpc.formulation
        self.solver = cfg.lmpc.solver
        self._backend = backend or make_backend(self.solver)
        self._warm_starts = getattr(self._backend, "warm_starts", True)
        self._fn = condensing_function(cfg, model)
        nx, nu = model.nx, model.nu
        # persistent buffers the CasADi buffer interface reads and writes in place; CasADi is
        # column-major, so a C-ordered (cols, rows) array holds a (rows, cols) matrix: Γ and G arrive transposed
        self._x0, self._x_lin, self._u_prev_buf = np.zeros(nx), np.zeros(nx), np.zeros(nu)
        self._x_ref, self._u_ref = np.zeros((h + 1, nx)), np.zeros((h, nu))  # C order = CasADi's (nx, H+1)
        shapes = [self._fn.size_out(i) for i in range(self._fn.n_out())]
        self._out = [np.zeros((cols, rows) if cols > 1 else rows) for rows, cols in shapes]
        self._out[5] = np.zeros((h + 1, nx))  # the free prediction, one row per stage
        self._gamma = self._out[6].T  # Γ, a view of the Γᵀ buffer
        self._rows = (self._out[7], self._out[8]) if len(self._out) > 7 else (None, None)  # (G, h)
        self._kinematic = model.dynamics == "kinematic"  # the model state is the pose itself
        self._uses_previous_pose = cfg.lmpc.formulation == "paper" and self._kinematic
        self._inputs = model.twist_slice
        self._nu = nu
        limits = model.rate_limits(cfg.ts)
        self._limits = np.where(np.isfinite(limits), limits, 0.0)  # an infinite one's rows are not there
        self._buffer, self._eval = bind_buffers(
            self._fn, (self._x0, self._x_lin, self._u_prev_buf, self._x_ref, self._u_ref, self._limits), self._out
        )
        self.reset()

    def reset(self) -> None:
        self._u_prev = np.zeros(self.model.nu)
        self._x_prev: np.ndarray | None = None
        self._plan: np.ndarray | None = None

    def build_qp(
        self,
        x: np.ndarray,
        ref_states: np.ndarray,
        ref_twist: np.ndarray,
        *,
        previous: tuple[np.ndarray, np.ndarray] | None = None,
        copy: bool = True,
    ) -> CondensedQP:
        """The condensed QP for measured state `x` (pose (3,), plus the twist (3,) for friction dynamics).

        `ref_states` (H+1, 3) and `ref_twist` (H, 3) are the reference window; `previous` = (state,
        input) of the previous step, where the paper formulation linearises and Δu starts (default:
        what this controller saw and applied last). With `copy=False` the QP's arrays are the
        controller's buffers, valid until the next build.
        """
        x_prev, u_prev = previous if previous is not None else (self._x_prev, self._u_prev)
        self._condense(x, ref_states, ref_twist, x_prev, u_prev)
        out = [arr.copy() for arr in self._out] if copy else self._out
        p, q, lb, ub, u_nom, free, gamma_t = out[:7]
        g, h = (out[7], out[8]) if len(out) > 7 else (None, None)
        return CondensedQP(P=p, q=q, lb=lb, ub=ub, u_nominal=u_nom, free=free, gamma=gamma_t.T, G=g, h=h)

    def _condense(
        self,
        x: np.ndarray,
        ref_states: np.ndarray,
        ref_twist: np.ndarray,
        x_prev: np.ndarray | None,
        u_prev: np.ndarray,
    ) -> None:
        """Write the measurement, the linearisation point and the window into the argument buffers; evaluate.

        The QP lands in `self._out`. Headings are moved next to θ_ref in place, with the arithmetic
        of `align_heading`, so that no new array is made.
        """
        theta_ref = float(ref_states[0, 2])
        x0 = self._x0
        x0[:] = x[:NX] if self._kinematic else model_state(self.model, x, self._u_prev)
        x0[2] = theta_ref + wrap_scalar(float(x0[2]) - theta_ref)
        x_lin = self._x_lin
        if self._uses_previous_pose and x_prev is not None:
            x_lin[:] = x_prev[:NX]
            x_lin[2] = theta_ref + wrap_scalar(float(x_lin[2]) - theta_ref)
        else:  # the first step, or a formulation that linearises along the reference (x_lin unused)
            x_lin[:] = x0
        self._u_prev_buf[:] = u_prev
        self._u_ref[:] = ref_twist[:, self._inputs]
        self._x_ref[:, :NX] = ref_states
        if not self._kinematic:  # the twist the parcel has at each reference state: ν(i) = u_ref(i − 1)
            self._x_ref[1:, NX:] = self._u_ref
            self._x_ref[0, NX:] = self._u_ref[0]
        self._eval()

    def solve_qp(self, qp: CondensedQP, initvals: np.ndarray | None = None) -> tuple[np.ndarray | None, float]:
        """ũ* (nu·H,) or None when the backend finds no solution, and the solve time [ms]."""
        return self._backend.solve(qp.P, qp.q, qp.lb, qp.ub, initvals, qp.G, qp.h)

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_twist: np.ndarray) -> ControlResult:
        """`build_qp` and `solve_qp` on the buffers themselves (no CondensedQP), then the plan and its prediction."""
        has_plan = self._plan is not None
        self._condense(x, ref_states, ref_twist, self._x_prev, self._u_prev)
        p, q, lb, ub, u_nom = self._out[:5]
        warm = self._shifted_plan(u_nom) if has_plan and self._warm_starts else None
        u_tilde, solver_ms = self._backend.solve(p, q, lb, ub, warm, *self._rows)
        return self._finish(x, u_tilde, solver_ms, has_plan)

    def step_separated(
        self, x: np.ndarray, ref_states: np.ndarray, ref_twist: np.ndarray, rows: SeparationRows, weight: float
    ) -> ControlResult:
        """`step` with separation rows (flow.coordination = "mpc"): one slack per neighbour, weighed by `weight`.

        The rows n_kᵀ p ≥ bound_k − s_g bound the predicted centres, affine in ũ through Γ; the slacks
        s ≥ 0 join ũ as variables with cost ½ weight s², so the QP stays feasible.
        """
        self.slack = 0.0
        if not len(rows.bounds):
            return self.step(x, ref_states, ref_twist)
        has_plan, nx = self._plan is not None, self.model.nx
        self._condense(x, ref_states, ref_twist, self._x_prev, self._u_prev)
        p, q, lb, ub, _, free = self._out[:6]
        n, m = len(q), rows.n_groups
        gamma = self._gamma
        pos = np.stack([gamma[rows.stages * nx], gamma[rows.stages * nx + 1]], axis=1)  # (r, 2, n)
        sep = -np.einsum("rd,rdn->rn", rows.normals, pos)
        slack = np.zeros((len(rows.bounds), m))
        slack[np.arange(len(rows.bounds)), rows.groups] = -1.0
        h_sep = -(rows.bounds - np.einsum("rd,rd->r", rows.normals, free[rows.stages, :2]))
        g_rows, h_rows = self._rows
        blocks = [np.hstack([sep, slack])]
        bounds = [h_sep]
        if g_rows is not None and h_rows is not None:
            blocks.insert(0, np.hstack([g_rows, np.zeros((len(g_rows), m))]))
            bounds.insert(0, h_rows)
        p_ext = np.zeros((n + m, n + m))
        p_ext[:n, :n] = p
        p_ext[n:, n:] = weight * np.eye(m)
        q_ext = np.concatenate([q, np.zeros(m)])
        lb_ext, ub_ext = np.concatenate([lb, np.zeros(m)]), np.concatenate([ub, np.full(m, SLACK_MAX)])
        g_ext, h_ext = np.vstack(blocks), np.concatenate(bounds)
        z, solver_ms = self._backend.solve(p_ext, q_ext, lb_ext, ub_ext, None, g_ext, h_ext)
        self.slack = 0.0 if z is None else float(np.max(z[n:]))
        return self._finish(x, None if z is None else z[:n], solver_ms, has_plan)

    def _finish(self, x: np.ndarray, u_tilde: np.ndarray | None, solver_ms: float, has_plan: bool) -> ControlResult:
        """The plan of a solve ũ (or its fallback), remembered for the next step, with its prediction."""
        nu = self._nu
        lb, ub, u_nom, free = self._out[2], self._out[3], self._out[4], self._out[5]
        ok, status = outcome(u_tilde is not None, solver_ms, self._budget, has_plan=has_plan)
        if not ok:
            u_tilde = np.clip(self._shifted_plan(u_nom) if has_plan else -u_nom, lb, ub)
        assert u_tilde is not None  # outcome() counts a solve only when it returned a solution
        plan = u_tilde + u_nom
        self._plan = plan
        self._x_prev = np.array(x, dtype=float)
        self._u_prev = plan[:nu].copy()
        # CondensedQP.predict without its temporaries; .dot is the BLAS product `@` makes, at half its call cost
        predicted = self._gamma.dot(u_tilde).reshape(free.shape)
        predicted += free
        return ControlResult(
            u=self.model.twist(plan[:nu]), predicted=predicted[:, :NX], ok=ok, solver_ms=solver_ms, status=status
        )

    def _shifted_plan(self, u_nom: np.ndarray) -> np.ndarray:
        """The previous plan one step on (its last input held), as ũ about the nominal inputs `u_nom`.

        The warm start of a backend that takes one, and the fallback of a failed solve.
        """
        nu, plan = self._nu, self._plan
        assert plan is not None  # called only once a step has made a plan
        return np.concatenate([plan[nu:], plan[-nu:]]) - u_nom
