"""Each controller kind's own scenario table (`[controller.<kind>]`); the registry names them.

Pure dataclasses (no solver is imported here), so loading a scenario stays light.
"""

from __future__ import annotations

from dataclasses import dataclass

from twin.errors import ScenarioError
from twin.fields import Checked, key, spec

NMPC_SOLVERS = ("sqpmethod", "ipopt", "fatrop")


@dataclass(frozen=True)
class LmpcConfig(Checked):
    """Linear MPC (paper Eq. 5); defaults are the paper's Sec. III-A weights."""

    SECTION = "controller.lmpc"
    q: tuple[float, ...] = spec((1e3, 1e3, 1e3), length=3, lo=0.0, hi=1e12, doc="state-error weights (x, y, θ)")
    r: tuple[float, ...] = spec((0.1, 1e-3), length=2, lo=0.0, hi=1e12, doc="input weights (v, ω)")
    solver: str = spec(
        "auto",
        doc="auto: piqp for box bounds only, daqp with polygon/rate rows; piqp | daqp (direct) or a qpsolvers backend",
    )
    formulation: str = spec(
        "paper",
        choices=("paper", "tracking", "delta_u"),
        doc="paper: linearised at the previous point (friction dynamics: along the reference); tracking: along "
        "the reference; delta_u: tracking with R on Δu",
    )
    r_delta: tuple[float, ...] = spec(
        (1.0, 0.1), length=2, lo=0.0, hi=1e12, doc="Δu weights (v, ω) for formulation = delta_u"
    )

    def check(self, where: str) -> None:
        if self.solver in ("auto", "piqp", "daqp"):
            return  # dependencies: always there (and checking them would import every backend)
        from twin.control.qp import qp_backends

        names = qp_backends()
        if self.solver not in names:
            raise ScenarioError(
                f"{key(where, 'solver')} = {self.solver!r}: not an installed QP backend; "
                f"allowed: one of {'|'.join(names)}"
            )


@dataclass(frozen=True)
class NmpcConfig(Checked):
    """Nonlinear MPC (paper Eq. 6); defaults are the paper's Sec. III-B weights."""

    SECTION = "controller.nmpc"
    q: tuple[float, ...] = spec((100.0, 100.0, 80.0), length=3, lo=0.0, hi=1e12, doc="state-error weights (x, y, θ)")
    r: tuple[float, ...] = spec((1.0, 1.0), length=2, lo=0.0, hi=1e12, doc="input weights (v, ω)")
    solver: str = spec("sqpmethod", choices=NMPC_SOLVERS, doc="sqpmethod (qrqp, fast) | ipopt (reference) | fatrop")
    rk4_steps: int = spec(1, lo=1, hi=50, doc="RK4 steps per shooting interval")
    max_iter: int = spec(
        30, lo=1, hi=10_000, doc="solver iteration limit: a failing solve runs to it (30: the worst step ~0.1 s)"
    )
    r_change: tuple[float, ...] = spec(
        (30.0, 30.0),
        length=2,
        lo=0.0,
        hi=1e12,
        doc="friction dynamics: weights (v, ω) on the change u − ν each step asks of friction",
    )


@dataclass(frozen=True)
class FeedforwardConfig(Checked):
    """Reference feed-forward plus PD on the parcel-frame pose error (see twin.control.feedforward)."""

    SECTION = "controller.feedforward"
    kp: tuple[float, ...] = spec((4.0, 4.0, 4.0), length=3, lo=0.0, hi=1e6, doc="P gains on (e_x, e_y, e_θ) [1/s]")
    kd: tuple[float, ...] = spec((0.1, 0.1, 0.1), length=3, lo=0.0, hi=1e6, doc="D gains on the error rates (x, y, θ)")
    lateral: float = spec(
        40.0, lo=0.0, hi=1e6, doc="unicycle only: ω += lateral · v_ref · e_y, Kanayama's k_y [1/m²] (replaces kp y)"
    )
