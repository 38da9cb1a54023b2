"""NMPC: the fast solvers reach the ipopt optimum; the discretization is RK4."""

import casadi as ca
import numpy as np
import pytest

from twin.control.nmpc import NonlinearMPC, unicycle_rk4
from twin.models import ParcelModel
from twin.reference import figure8
from twin.scenario import load_scenario

REF = figure8(400, 0.05, center=(0.0, 0.0), size=(20.0, 10.0), laps=1.0)


def _nmpc(solver: str, *overrides: str) -> NonlinearMPC:
    return NonlinearMPC(
        load_scenario("paper", ["controller.kind=nmpc", f"controller.nmpc.solver={solver}", *overrides]).controller
    )


@pytest.mark.parametrize("solver", ["sqpmethod", "fatrop"])
@pytest.mark.parametrize(
    ("k", "offset", "v_max"), [(10, (0.2, -0.1, 0.3), 10.0), (150, (-0.5, 0.4, -0.6), 10.0), (60, (0.8, 0.8, 1.0), 1.0)]
)
def test_fast_solver_reaches_ipopt_optimum(solver, k, offset, v_max):
    if not ca.has_nlpsol(solver):
        pytest.skip(f"{solver} not in this casadi build")
    states, _ = REF.window(k, 5)
    x = states[0] + np.array(offset)
    ref_w, ref_cost, ref_ok, _ = _nmpc("ipopt", f"controller.v_max={v_max}").solve(x, states)
    w, cost, ok, _ = _nmpc(solver, f"controller.v_max={v_max}").solve(x, states)
    assert ref_ok and ok
    assert cost == pytest.approx(ref_cost, rel=1e-8, abs=1e-10)
    np.testing.assert_allclose(w[3:5], ref_w[3:5], atol=1e-6)  # the first input, the one applied


def test_rk4_integrates_a_turn_exactly_enough():
    step = unicycle_rk4(0.05, 1)
    x = np.asarray(step([0.0, 0.0, 0.0], [1.0, 2.0])).reshape(-1)
    # exact arc: radius v/ω = 0.5, angle 0.1
    exact = [0.5 * np.sin(0.1), 0.5 * (1 - np.cos(0.1)), 0.1]
    np.testing.assert_allclose(x, exact, atol=1e-8)


def test_bounds_and_shifted_warm_start():
    ctrl = _nmpc("sqpmethod", "controller.v_max=0.5")
    states, inputs = REF.window(30, 5)
    res = ctrl.step(states[0] + np.array([1.0, 0.0, 0.0]), states, inputs)
    assert res.ok and abs(res.u[0]) <= 0.5 + 1e-9 and abs(res.u[0]) == pytest.approx(0.5, abs=1e-6)
    assert res.predicted.shape == (6, 3)


def test_the_benchmark_peer_reaches_our_optimum_in_the_loop():
    """CasADi Opti + ipopt on the same OCP, driven through twin.run as the benchmark does."""
    from twin import run
    from twin.control.peers import OptiNMPC

    at_speed = ["reference.points=60", "reference.laps=0.075"]  # 3 s of the default path, at its speed
    scenario = load_scenario("paper", ["controller.kind=nmpc", "plant.noise_variance=0", *at_speed])
    ours = run(scenario).metrics
    peer = run(scenario, controller_factory=OptiNMPC).metrics
    assert peer["status"] == "ok" and peer["rms_pos"] == pytest.approx(ours["rms_pos"], rel=1e-6, abs=1e-9)
    with pytest.raises(ValueError, match="the paper's unicycle only"):
        OptiNMPC(scenario.controller, ParcelModel("holonomic"))
