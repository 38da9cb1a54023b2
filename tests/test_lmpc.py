"""LMPC: bounds hold, backends agree, and with inactive bounds it is the finite-horizon LQ solution."""

import numpy as np
import pytest
import qpsolvers
from paper_model import euler_step, linearize

from twin.control.lmpc import LinearMPC
from twin.control.qp import PersistentPiqp, QpsolversBackend
from twin.reference import figure8
from twin.scenario import load_scenario

REF = figure8(400, 0.05, center=(0.0, 0.0), size=(20.0, 10.0), laps=1.0)


def _controller(*overrides: str) -> LinearMPC:
    return LinearMPC(load_scenario("paper", list(overrides)).controller)


def _window(k: int = 37, horizon: int = 5):
    return REF.window(k, horizon)


def _unicycle(twist):
    """The unicycle's inputs (v, ω) of reference twists (v_x, v_y, ω)."""
    return twist[:, [0, 2]]


@pytest.mark.parametrize("formulation", ["paper", "tracking", "delta_u"])
def test_active_bounds_hold_and_backends_agree(formulation):
    # a reference twice as fast as the bound allows keeps the v bound active
    ctrl = _controller(f"controller.lmpc.formulation={formulation}", "controller.v_max=1.0", "controller.omega_max=0.3")
    states, inputs = _window()
    x = states[0] + np.array([0.3, -0.4, 0.2])
    qp = ctrl.build_qp(x, states, inputs, previous=(x - np.array([0.05, 0.02, 0.0]), np.array([0.8, 0.1])))
    solutions = {}
    backends = {name: QpsolversBackend(name) for name in qpsolvers.available_solvers}
    backends["piqp (persistent)"] = PersistentPiqp()
    for solver, backend in backends.items():
        sol, _ = backend.solve(qp.P, qp.q, qp.lb, qp.ub, None)
        assert sol is not None, solver
        solutions[solver] = sol
        u = (sol + qp.u_nominal.reshape(-1)).reshape(-1, 2)
        assert np.all(np.abs(u[:, 0]) <= 1.0 + 1e-9) and np.all(np.abs(u[:, 1]) <= 0.3 + 1e-9)
    assert np.any(np.isclose(np.abs((solutions["piqp"] + qp.u_nominal.reshape(-1))[0::2]), 1.0, atol=1e-6))
    assert len(solutions) >= 3  # piqp, its persistent twin, and at least one other backend (daqp in dev)
    first, *rest = solutions.values()
    for other in rest:
        np.testing.assert_allclose(other, first, atol=1e-5)


def _condense_plainly(a, b, c, delta0):
    """The textbook recursion δ(i+1) = A_i δ(i) + B_i ũ(i) + c_i stacked into Φδ0 + w and Γ."""
    h = len(a)
    free, gamma = np.zeros((h, 3)), np.zeros((h, 3, h, 2))
    prev = delta0
    for i in range(h):
        prev = a[i] @ prev + c[i]
        free[i] = prev
        if i:
            gamma[i, :, :i] = np.einsum("ab,bjc->ajc", a[i], gamma[i - 1, :, :i])
        gamma[i, :, i] = b[i]
    return free.reshape(-1), gamma.reshape(3 * h, 2 * h)


@pytest.mark.parametrize("formulation", ["paper", "tracking"])
@pytest.mark.parametrize("horizon", [1, 2, 5, 9])
def test_structured_condensing_equals_the_plain_recursion(formulation, horizon):
    ctrl = _controller(f"controller.lmpc.formulation={formulation}", f"controller.horizon={horizon}")
    states, inputs = _window(horizon=horizon)
    x = states[0] + np.array([0.05, -0.03, 0.02])
    x_prev, u_prev = x - np.array([0.02, 0.01, 0.03]), np.array([1.2, -0.3])
    qp = ctrl.build_qp(x, states, inputs, previous=(x_prev, u_prev))
    if formulation == "paper":
        x_nom = np.repeat(x_prev[None], horizon + 1, 0)
        a1, b1 = linearize(x_prev, u_prev, 0.05)
        a, b = np.repeat(a1[None], horizon, 0), np.repeat(b1[None], horizon, 0)
        c = np.repeat((euler_step(x_prev, u_prev, 0.05) - x_prev)[None], horizon, 0)
        np.testing.assert_array_equal(qp.u_nominal, np.tile(u_prev, horizon))
    else:
        x_nom = states
        a, b = linearize(states[:-1], _unicycle(inputs), 0.05)
        c = euler_step(states[:-1], _unicycle(inputs), 0.05) - states[1:]
    free, gamma = _condense_plainly(a, b, c, x - x_nom[0])
    np.testing.assert_allclose(qp.free[1:] - x_nom[1:], free.reshape(-1, 3), atol=1e-12)
    np.testing.assert_allclose(qp.gamma[3:], gamma, atol=1e-12)
    np.testing.assert_array_equal(qp.gamma[:3], 0.0)
    # P and q of Σ‖x(i) − x_ref(i)‖²_Q + ‖ũ‖²_R, from the plain Γ
    q_bar = np.diag(np.tile([1e3, 1e3, 1e3], horizon))
    r_bar = np.diag(np.tile([0.1, 1e-3], horizon))
    residual = (x_nom[1:] - states[1:]).reshape(-1) + free
    np.testing.assert_allclose(qp.P, 2 * (gamma.T @ q_bar @ gamma + r_bar), rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(qp.q, 2 * gamma.T @ q_bar @ residual, rtol=1e-10, atol=1e-9)


def _lq_tracking(a, b, c, q, r, delta0):
    """Backward Riccati recursion with affine dynamics; no cost on δ(0). Returns the optimal ũ (H, 2)."""
    h = len(a)
    p_mat, p_vec = q.copy(), np.zeros(3)
    gains = []
    for i in reversed(range(h)):
        s = r + b[i].T @ p_mat @ b[i]
        k_mat = np.linalg.solve(s, b[i].T @ p_mat @ a[i])
        k_vec = np.linalg.solve(s, b[i].T @ (p_mat @ c[i] + p_vec))
        gains.append((k_mat, k_vec))
        acl = a[i] - b[i] @ k_mat
        q_i = q if i > 0 else np.zeros((3, 3))
        p_vec = k_mat.T @ r @ k_vec + acl.T @ (p_mat @ (c[i] - b[i] @ k_vec) + p_vec)
        p_mat = q_i + k_mat.T @ r @ k_mat + acl.T @ p_mat @ acl
    gains.reverse()
    delta, out = delta0.copy(), []
    for i, (k_mat, k_vec) in enumerate(gains):
        u = -k_mat @ delta - k_vec
        out.append(u)
        delta = a[i] @ delta + b[i] @ u + c[i]
    return np.array(out)


@pytest.mark.parametrize("horizon", [1, 5, 12])
def test_tracking_qp_equals_riccati_solution(horizon):
    ctrl = _controller("controller.lmpc.formulation=tracking", f"controller.horizon={horizon}")
    states, inputs = _window(horizon=horizon)
    x = states[0] + np.array([0.05, -0.03, 0.02])
    qp = ctrl.build_qp(x, states, inputs)
    sol, _ = ctrl.solve_qp(qp)
    assert np.all(sol > qp.lb + 1e-3) and np.all(sol < qp.ub - 1e-3)  # bounds inactive
    a, b = linearize(states[:-1], _unicycle(inputs), 0.05)
    c = euler_step(states[:-1], _unicycle(inputs), 0.05) - states[1:]
    lq = _lq_tracking(a, b, c, np.diag([1e3, 1e3, 1e3]), np.diag([0.1, 1e-3]), x - states[0])
    np.testing.assert_allclose(sol.reshape(-1, 2), lq, atol=1e-6)


def test_paper_formulation_linearizes_at_previous_point():
    ctrl = _controller()
    states, inputs = _window()
    x_prev, u_prev = states[0] - np.array([0.1, 0.05, 0.01]), np.array([1.5, 0.2])
    qp = ctrl.build_qp(states[0], states, inputs, previous=(x_prev, u_prev))
    np.testing.assert_array_equal(qp.u_nominal, np.tile(u_prev, 5))
    # at ũ = 0 the prediction is the drifting linear model: x_r + (x0 − x_r) + i·Ts f(x_r, u_r) to first order
    pred = qp.predict(np.zeros(10))
    a, _ = linearize(x_prev, u_prev, 0.05)
    drift = euler_step(x_prev, u_prev, 0.05) - x_prev
    expected = x_prev + (states[0] - x_prev)
    for i in range(1, 6):
        expected = x_prev + a @ (expected - x_prev) + drift
        np.testing.assert_allclose(pred[i], expected, atol=1e-12)


def test_prediction_matches_nonlinear_rollout_to_first_order():
    ctrl = _controller("controller.lmpc.formulation=tracking")
    states, inputs = _window()
    qp = ctrl.build_qp(states[0], states, inputs)
    sol, _ = ctrl.solve_qp(qp)
    u = (sol + qp.u_nominal.reshape(-1)).reshape(-1, 2)
    x = states[0].copy()
    for i in range(5):
        x = euler_step(x, u[i], 0.05)
        # the neglected terms are second order in the small deviation from the reference
        deviation = np.linalg.norm(x - states[i + 1])
        assert np.linalg.norm(qp.predict(sol)[i + 1] - x) < 10 * deviation**2 + 1e-12


class _FailingBackend:
    """A QP backend that never finds a solution."""

    def solve(self, P, q, lb, ub, initvals, G=None, h=None):
        return None, 0.0


def test_warm_start_and_shift_fallback():
    cfg = load_scenario("paper", ["controller.lmpc.formulation=tracking"]).controller
    ctrl, failing = LinearMPC(cfg), LinearMPC(cfg, backend=_FailingBackend())
    states, inputs = _window()
    first = ctrl.step(states[0], states, inputs)
    assert first.ok and first.status == "solved"
    cold = failing.step(states[0], states, inputs)  # no previous plan: the fallback is a stop
    assert not cold.ok and cold.status == "no solution; fallback: stop" and np.all(cold.u == 0.0)
    second = failing.step(states[1], *_window(38))
    assert not second.ok and second.status == "no solution; fallback: shifted previous plan"
    assert np.all(np.abs(second.u) <= [10.0, 0.0, 4.0])


def test_the_plain_qpsolvers_peer_reaches_the_same_closed_loop():
    """The benchmark's LMPC peer (condensed in numpy, qpsolvers + piqp each step) solves the same Eq. 5."""
    import twin
    from twin.control.peers import PlainLMPC

    scenario = twin.load_scenario("paper", ["controller.kind=lmpc", "plant.noise_variance=0", "reference.points=150"])
    ours, peer = twin.run(scenario).metrics, twin.run(scenario, controller_factory=PlainLMPC).metrics
    for key in ("norm_v", "norm_omega", "norm_ex", "norm_ey", "norm_etheta", "rms_pos"):
        assert peer[key] == pytest.approx(ours[key], rel=1e-7), key
    assert peer["solver_failures"] == ours["solver_failures"] == 0
