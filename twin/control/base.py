"""The controller protocol every kind answers, and the factory that builds the kind a scenario names."""

from __future__ import annotations

from typing import TYPE_CHECKING, NamedTuple, Protocol, runtime_checkable

import numpy as np

from twin.models import ParcelModel
from twin.planar import wrap_scalar
from twin.registry import CONTROLLERS

if TYPE_CHECKING:
    from twin.control.separation import SeparationRows
    from twin.scenario.schema import ControllerConfig


class ControlResult(NamedTuple):
    """One solve: the surface twist to apply (v_x, v_y, ω) (3,), the predicted poses (H+1, 3), how it went.

    Immutable like a frozen dataclass, and built every control step at half a frozen dataclass's cost.
    """

    u: np.ndarray
    predicted: np.ndarray
    ok: bool
    solver_ms: float
    status: str


class Controller(Protocol):
    """Maps the measured pose (and twist) and a reference window to the next surface twist."""

    horizon: int

    def reset(self) -> None:
        """Forget warm starts and the previous input (a new run starts with u = 0)."""

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        """The twist to apply now.

        x: the measured pose (3,), or pose and parcel-frame twist (6,); ref_states (H+1, 3) from now
        on; ref_inputs: the reference twists (H, 3) = (v_x, v_y, ω).
        """


@runtime_checkable
class SeparatedController(Controller, Protocol):
    """A controller that keeps its predicted footprint clear of its neighbours' (flow.coordination = "mpc")."""

    slack: float  # the largest slack of the last separated solve [m]: how far inside the margin it went

    def step_separated(
        self, x: np.ndarray, ref_states: np.ndarray, ref_twist: np.ndarray, rows: SeparationRows, weight: float
    ) -> ControlResult:
        """`step` with the separation rows `rows`, their slacks weighed by `weight`."""


def align_heading(x: np.ndarray, theta_ref: float) -> np.ndarray:
    """The pose with θ moved by whole turns next to θ_ref, so unwrapped references compare directly."""
    out = np.array(x, dtype=float)
    out[2] = theta_ref + wrap_scalar(float(out[2]) - theta_ref)
    return out


def model_state(model: ParcelModel, x: np.ndarray, u_prev: np.ndarray) -> np.ndarray:
    """The model state (nx,) of a measurement x: the pose, plus (friction dynamics) the parcel's twist.

    The twist is the measured one when x carries it (6,), else the controller's own last input
    (what the model says the parcel moves at).
    """
    x = np.asarray(x, dtype=float)
    if model.dynamics == "kinematic":
        return x[:3]
    twist = x[3:6] if len(x) >= 6 else model.twist(u_prev)
    return model.state(x[:3], twist)


def make_controller(cfg: ControllerConfig, model: ParcelModel | None = None) -> Controller:
    """The controller `cfg.kind` names (see `twin.registry.CONTROLLERS`), built once: each step is only the solve.

    `model` is what it predicts with (the setup derives one per parcel, with that parcel's friction
    limits); by default the kind and dynamics `cfg` names, without friction limits.
    """
    return CONTROLLERS.load(cfg.kind)(cfg, model or ParcelModel(cfg.model, cfg.dynamics))


def outcome(solved: bool, solver_ms: float, budget_ms: float, *, has_plan: bool) -> tuple[bool, str]:
    """Whether a solve counts, and its status: a solve over its time budget counts as failed.

    A failed solve falls back to the previous plan shifted by one step, or to a stop when there
    is none yet (the controllers apply the fallback; this names it).
    """
    if solved and (budget_ms <= 0.0 or solver_ms <= budget_ms):
        return True, "solved"
    reason = f"over the {budget_ms:g} ms budget" if solved else "no solution"
    return False, f"{reason}; fallback: {'shifted previous plan' if has_plan else 'stop'}"
