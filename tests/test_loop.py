"""The closed loop alone, with a fake controller and a fake plant: what it passes, when it stops, what it keeps."""

from __future__ import annotations

import numpy as np
import pytest
from fakes import FakePlant

from twin import load_scenario, prepare, run
from twin.control.base import ControlResult
from twin.errors import TwinWarning
from twin.status import OK

STEPS = 20


@pytest.fixture
def setup():
    return prepare(load_scenario("paper", {"reference.points": STEPS, "plant.noise_variance": 0.0}))


class FakeController:
    """Answers v = 1 + k/100, ω = 0; fails the solves listed in `fail`, raises at step `explode`."""

    horizon = 5

    def __init__(self, fail=(), explode=None):
        self.k, self.fail, self.explode = 0, set(fail), explode
        self.seen: list[tuple[np.ndarray, np.ndarray]] = []

    def reset(self):
        self.k = 0

    def step(self, x, ref_states, ref_inputs):
        if self.k == self.explode:
            raise ValueError("boom")
        self.seen.append((np.array(x), ref_states[0].copy()))
        u = np.array([1.0 + self.k / 100, 0.0, 0.0])
        predicted = np.tile(x[:3], (self.horizon + 1, 1)) + self.k
        ok = self.k not in self.fail
        self.k += 1
        return ControlResult(u=u, predicted=predicted, ok=ok, solver_ms=0.5, status="solved" if ok else "failed")


def _run(setup, controller=None, plant=None, **kwargs):
    controllers = []

    def make_controller(cfg, model):
        controllers.append(controller or FakeController())
        return controllers[-1]

    plants = []

    def make_plant(s):
        plants.append(plant(s) if plant else FakePlant(s))
        return plants[-1]

    result = run(setup, controller_factory=make_controller, plant_factory=make_plant, **kwargs)
    return result, controllers[0], plants[0]


def test_the_loop_passes_poses_references_and_commands_step_by_step(setup):
    progress = []
    result, ctrl, plant = _run(setup, progress=lambda done, total: progress.append((done, total)))
    assert result.outcome == OK and result.metrics["status"] == "ok" and result.metrics["complete"]
    assert result.trace.steps == STEPS and plant.k == STEPS and result.metrics["fake_steps"] == STEPS
    ref = setup.references[0]
    for k, (x, ref0) in enumerate(ctrl.seen):
        np.testing.assert_array_equal(ref0, ref.states[k])  # the window starts at step k
        np.testing.assert_allclose(result.trace.x[k, 0, :2], x[:2])  # the pose the controller saw is traced
    np.testing.assert_array_equal(np.array(plant.commands)[:, 0], result.trace.u[:, 0])  # what was applied
    np.testing.assert_array_equal(result.trace.u[:, 0, 0], 1.0 + np.arange(STEPS) / 100)
    assert progress == [(k, STEPS) for k in range(1, STEPS + 1)]


def test_a_lookahead_plant_gets_the_horizons_before_each_step(setup):
    result, _, plant = _run(setup, plant=lambda s: FakePlant(s, lookahead=True))
    assert len(plant.expected) == STEPS
    for k, horizons in enumerate(plant.expected):
        np.testing.assert_array_equal(horizons[0], result.trace.predicted[k, 0])


@pytest.mark.parametrize(
    ("controller", "plant", "strict", "status", "steps", "detail"),
    [
        (None, 5, False, "plant_fault", 6, "fell off"),  # the faulting step is complete and kept
        ({"fail": [3]}, None, True, "solver_failed", 4, "solve failed at step 3 (parcel 0; --strict)"),
        ({"fail": [3]}, None, False, "ok", STEPS, ""),  # a fallback, counted, not a stop
        ({"fail": range(STEPS)}, None, False, "solver_failed", STEPS, f"every solve failed ({STEPS} of {STEPS})"),
        ({"explode": 7}, None, False, "error", 7, "ValueError: boom"),
    ],
)
def test_how_a_run_ends(setup, controller, plant, strict, status, steps, detail):
    result, _, _ = _run(
        setup, controller=FakeController(**(controller or {})), plant=lambda s: FakePlant(s, fault=plant), strict=strict
    )
    m = result.metrics
    assert (m["status"], m["steps"], m["status_detail"]) == (status, steps, detail)
    assert result.trace.steps == steps and m["complete"] is (status == "ok")
    assert (result.error is not None) is (status == "error")
    if status == "error":
        assert "ValueError: boom" in result.error and "Traceback" in result.error


class BrokenRecorder:
    """A recorder whose viewer goes away after the first step."""

    def __init__(self):
        self.calls = []

    def begin(self, setup, scene, *, camera=False):
        self.calls.append("begin")

    def update(self, trace, log, done):
        self.calls.append("update")
        raise ConnectionError("viewer gone")

    def end(self, trace, log, metrics):
        self.calls.append("end")


def test_a_failing_recorder_costs_the_recording_not_the_run(setup):
    recorder = BrokenRecorder()
    with pytest.warns(TwinWarning, match="recording stopped: ConnectionError: viewer gone"):
        result, _, _ = _run(setup, recorder=recorder)
    assert recorder.calls == ["begin", "update"]  # dropped after its first failure
    assert result.metrics["status"] == "ok" and result.trace.steps == STEPS
    assert "recording stopped: ConnectionError: viewer gone" in result.metrics["warnings"]
