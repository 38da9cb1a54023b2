"""The `[controller]` table: Table I's settings every controller shares, and one table per controller kind."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from twin.control.estimator import ESTIMATORS
from twin.errors import ScenarioError
from twin.fields import Checked, key, spec
from twin.models import DYNAMICS, KINDS
from twin.registry import CONTROLLERS
from twin.scenario.tables import with_tables

if TYPE_CHECKING:
    from twin.control.tables import FeedforwardConfig, LmpcConfig, NmpcConfig


@dataclass(frozen=True)
class _ControllerShared(Checked):
    """The controller settings every kind shares (Table I); each kind's own table is added below."""

    SECTION = "controller"
    kind: str = spec("lmpc", choices=CONTROLLERS.names, doc="controller")
    ts: float = spec(0.05, lo=0.0, lo_open=True, hi=1.0, doc="control period Ts [s]")
    horizon: int = spec(5, lo=1, hi=100, doc="prediction horizon Hp [steps]")
    v_max: float = spec(10.0, lo=0.0, lo_open=True, hi=1e3, doc="speed bound [m/s]")
    omega_max: float = spec(4.0, lo=0.0, lo_open=True, hi=1e3, doc="turn-rate bound [rad/s]")
    time_budget_ms: float = spec(
        0.0, lo=0.0, hi=1e6, doc="a solve slower than this counts as failed and falls back [ms]; 0: no budget"
    )
    model: str = spec(
        "unicycle", choices=KINDS, doc="unicycle: input (v, ω) (the paper's); holonomic: the twist (v_x, v_y, ω)"
    )
    dynamics: str = spec(
        "kinematic",
        choices=DYNAMICS,
        doc="kinematic: the parcel moves as commanded; friction: its twist is a state the rollers drag at ≤ μ g",
    )
    tolerance: tuple[float, ...] = spec(
        (),
        max_length=2,
        lo=1e-9,
        hi=1e3,
        doc="[position m, heading rad] errors weighed alike (Bryson: Q = diag(1/p², 1/p², 1/h²)) by the MPCs; "
        "empty: each kind's q",
    )
    estimator: str = spec(
        "none",
        choices=ESTIMATORS,
        doc="none: the controllers act on the measured pose; kalman: on a Kalman filter's estimate, predicted "
        "through faults.pose_delay (covariances from faults.pose_noise and plant.noise_variance)",
    )

    def check(self, where: str) -> None:
        feedforward = getattr(self, "feedforward", None)
        if (
            self.kind == "feedforward"
            and self.model == "holonomic"
            and feedforward is not None
            and feedforward.lateral != type(feedforward)().lateral
        ):
            raise ScenarioError(
                f"{key(where, 'feedforward.lateral')} = {feedforward.lateral:g}: has no effect with "
                "model = 'holonomic' (its lateral gain is kp[1]); allowed: with model = 'unicycle'"
            )
        if self.kind == "feedforward" and feedforward is not None:
            for i, (p, d) in enumerate(zip(feedforward.kp, feedforward.kd, strict=True)):
                if not (d < 1.0 and p * self.ts + 2.0 * d < 2.0):
                    raise ScenarioError(
                        f"{key(where, 'feedforward')}.kp[{i}] = {p:g}, kd[{i}] = {d:g}: an unstable loop at "
                        f"ts = {self.ts:g} s; allowed: kd < 1 and kp·ts + 2·kd < 2"
                    )
        nmpc = getattr(self, "nmpc", None)
        if nmpc is not None and nmpc.solver == "fatrop" and (self.model, self.dynamics) != ("unicycle", "kinematic"):
            raise ScenarioError(
                f"{key(where, 'nmpc.solver')} = 'fatrop': its structure detection covers the paper's unicycle "
                f"only, not model = {self.model!r} with dynamics = {self.dynamics!r}; allowed: sqpmethod or ipopt"
            )
        if not self.tolerance:
            return
        if len(self.tolerance) != 2:
            raise ScenarioError(
                f"{key(where, 'tolerance')} = {list(self.tolerance)}: allowed: [position m, heading rad] or []"
            )
        for name, entry in CONTROLLERS.items():
            table = getattr(self, name, None)
            if table is not None and entry.table is not None and hasattr(table, "q") and table.q != entry.table().q:
                raise ScenarioError(
                    f"{key(where, 'tolerance')} and {key(where, name + '.q')} are both set; "
                    "allowed: one of them (tolerance = [] to weigh with q)"
                )

    @property
    def q(self) -> tuple[float, ...]:
        """The state-error weights (x, y, θ) of the selected kind: from `tolerance` when it is set."""
        if self.tolerance:
            pos, heading = self.tolerance
            return (pos**-2, pos**-2, heading**-2)
        return self.table.q

    @property
    def table(self) -> Any:
        """The table of the selected kind, e.g. `controller.lmpc` when kind = "lmpc"."""
        return getattr(self, self.kind)


if TYPE_CHECKING:  # the type checker's view of what with_tables builds (tests/test_scenario.py keeps them equal)

    @dataclass(frozen=True)
    class ControllerConfig(_ControllerShared):
        """The shared controller settings plus one table per registered controller kind."""

        lmpc: LmpcConfig = spec(LmpcConfig())
        nmpc: NmpcConfig = spec(NmpcConfig())
        feedforward: FeedforwardConfig = spec(FeedforwardConfig())

else:
    ControllerConfig = with_tables(
        "ControllerConfig",
        _ControllerShared,
        CONTROLLERS,
        "The shared controller settings plus one table per registered controller kind.",
    )
