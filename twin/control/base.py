"""The controller protocol every kind answers, and the factory that builds the kind a scenario names."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from twin.models import wrap_scalar
from twin.registry import CONTROLLERS

if TYPE_CHECKING:
    from twin.scenario.schema import ControllerConfig


@dataclass(frozen=True)
class ControlResult:
    """One solve: the input to apply (2,), the predicted states (H+1, 3), and how the solve went."""

    u: np.ndarray
    predicted: np.ndarray
    ok: bool
    solver_ms: float
    status: str


class Controller(Protocol):
    """Maps the measured pose and a reference window to the next input (v, ω)."""

    horizon: int

    def reset(self) -> None:
        """Forget warm starts and the previous input (a new run starts with u = 0)."""

    def step(self, x: np.ndarray, ref_states: np.ndarray, ref_inputs: np.ndarray) -> ControlResult:
        """x (3,) measured pose; ref_states (H+1, 3) from now on; ref_inputs (H, 2)."""


def align_heading(x: np.ndarray, theta_ref: float) -> np.ndarray:
    """The pose with θ moved by whole turns next to θ_ref, so unwrapped references compare directly."""
    out = np.array(x, dtype=float)
    out[2] = theta_ref + wrap_scalar(float(out[2]) - theta_ref)
    return out


def make_controller(cfg: ControllerConfig) -> Controller:
    """The controller `cfg.kind` names (see `twin.registry.CONTROLLERS`), built once: each step is only the solve."""
    return CONTROLLERS.load(cfg.kind)(cfg)


def outcome(solved: bool, solver_ms: float, budget_ms: float, *, has_plan: bool) -> tuple[bool, str]:
    """Whether a solve counts, and its status: a solve over its time budget counts as failed.

    A failed solve falls back to the previous plan shifted by one step, or to a stop when there
    is none yet (the controllers apply the fallback; this names it).
    """
    if solved and (budget_ms <= 0.0 or solver_ms <= budget_ms):
        return True, "solved"
    reason = f"over the {budget_ms:g} ms budget" if solved else "no solution"
    return False, f"{reason}; fallback: {'shifted previous plan' if has_plan else 'stop'}"
