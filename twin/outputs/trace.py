"""The full time series of a run, as arrays, and its CSV form."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from twin.models import tracking_error

CSV_COLUMNS = (
    "t",
    "parcel",
    "x",
    "y",
    "theta",
    "x_ref",
    "y_ref",
    "theta_ref",
    "v",
    "omega",
    "e_x",
    "e_y",
    "e_theta",
    "step_ms",
    "solver_ms",
    "solver_ok",
    "slip",
    "v_y",
    "allocation_residual",
)
ADDED_COLUMNS = ("v_y", "allocation_residual")  # since issue 12; older traces lack them, and they were 0 there
# after CSV_COLUMNS, only with controller.estimator: the estimate the controller acted on, and the measurement
ESTIMATE_COLUMNS = ("x_est", "y_est", "theta_est", "x_meas", "y_meas", "theta_meas")


@dataclass
class Trace:
    """Per control step k and parcel j: pose (k, j, 3), reference (k, j, 3), twist (k, j, 3), timings.

    Poses are stored with θ moved by whole turns next to θ_ref, so the two plot on one axis.
    `u` is the commanded surface twist (v, v_y, ω) in the parcel frame (v_y = 0 for the unicycle).
    `predicted` holds each MPC horizon (k, j, H+1, 3); `slip` (k, j) is |commanded − achieved parcel
    velocity| [m/s] at the end of the step (0 on the kinematic plant without friction dynamics);
    `allocation_residual` (k, j) the part of the twist the rollers could not deliver [m/s] (qp allocation).
    `x_est` (k, j, 3) the estimated pose the controllers acted on and `x_meas` (k, j, 3) the sensor's
    measurement it was made from (controller.estimator; None without), headings next to θ_ref like `x`.
    """

    t: np.ndarray
    x: np.ndarray
    x_ref: np.ndarray
    u: np.ndarray
    step_ms: np.ndarray
    solver_ms: np.ndarray
    ok: np.ndarray
    predicted: np.ndarray
    slip: np.ndarray
    allocation_residual: np.ndarray
    active: np.ndarray | None = None  # (k, j) a flow's slots holding a parcel on the surface; None: all
    ids: np.ndarray | None = None  # (k, j) which parcel a flow's slot held (−1: none)
    x_est: np.ndarray | None = None  # (k, j, 3) the estimated poses (controller.estimator); None: no estimator
    x_meas: np.ndarray | None = None  # (k, j, 3) the measured poses beside them (controller.estimator)
    coordination_ms: np.ndarray | None = None  # (k, j) building the separation rows (flow.coordination = "mpc")
    slack: np.ndarray | None = None  # (k, j) how far inside its separation margin a parcel had to plan [m]
    lines: list[np.ndarray] | None = None  # per step k: the separating lines kept (g, 2, 2) [m], all parcels

    @classmethod
    def allocate(cls, steps: int, n_parcels: int, horizon: int, ts: float) -> Trace:
        return cls(
            t=ts * np.arange(steps),
            x=np.zeros((steps, n_parcels, 3)),
            x_ref=np.zeros((steps, n_parcels, 3)),
            u=np.zeros((steps, n_parcels, 3)),
            step_ms=np.zeros((steps, n_parcels)),
            solver_ms=np.zeros((steps, n_parcels)),
            ok=np.ones((steps, n_parcels), dtype=bool),
            predicted=np.zeros((steps, n_parcels, horizon + 1, 3)),
            slip=np.zeros((steps, n_parcels)),
            allocation_residual=np.zeros((steps, n_parcels)),
        )

    def truncated(self, steps: int) -> Trace:
        """The first `steps` rows (a run that stopped early keeps what it did)."""
        rows: dict[str, Any] = {
            name: None if getattr(self, name) is None else getattr(self, name)[:steps]
            for name in self.__dataclass_fields__
        }
        return Trace(**rows)

    def flow_slots(self, steps: int, slots: int) -> None:
        """Make this a flow's trace: which slot holds which parcel is recorded per step."""
        self.active = np.zeros((steps, slots), dtype=bool)
        self.ids = np.full((steps, slots), -1, dtype=np.int64)

    def estimates(self, steps: int, slots: int) -> None:
        """Make room for the estimated and measured poses (a run with controller.estimator)."""
        self.x_est = np.zeros((steps, slots, 3))
        self.x_meas = np.zeros((steps, slots, 3))

    def estimate_errors(self) -> np.ndarray:
        """|estimated − true| position [m] of every traced (step, parcel) entry (flat); empty without estimates."""
        occupied = self.occupied()
        if occupied.x_est is None:
            return np.zeros(0)
        return np.hypot(*(occupied.x_est[..., :2] - occupied.x[..., :2]).reshape(-1, 2).T)

    def occupied(self) -> Trace:
        """A flow's (step, slot) entries that held a parcel as one column (rows, 1, …), by parcel then time.

        What a flow's tracking metrics see; the trace itself when it is not a flow's.
        """
        if self.active is None:
            return self
        assert self.ids is not None  # set with `active` (flow_slots)
        step, slot = np.nonzero(self.active)
        order = np.lexsort((step, self.ids[step, slot]))
        return self._entries(step[order], slot[order])

    def _entries(self, step: np.ndarray, slot: np.ndarray) -> Trace:
        """The entries (step, slot) as a one-parcel trace, in the given order."""
        per_slot = [
            name
            for name in self.__dataclass_fields__
            if name not in ("t", "active", "ids", "lines") and getattr(self, name) is not None
        ]
        return Trace(t=self.t[step], **{name: getattr(self, name)[step, slot][:, None] for name in per_slot})

    @property
    def steps(self) -> int:
        return len(self.t)

    @property
    def n_parcels(self) -> int:
        return self.x.shape[1]

    @property
    def errors(self) -> np.ndarray:
        """e = x_ref − x (k, j, 3), heading wrapped to (−π, π]."""
        return tracking_error(self.x_ref, self.x)

    def to_dict(self) -> dict[str, np.ndarray]:
        """The trace.csv columns as arrays, one entry per (step, parcel) row in the file's order."""
        if self.active is not None:  # a flow: the rows of parcels on the surface, named by parcel id
            step, slot = np.nonzero(self.active)  # step by step, as the file of a run without a flow
            flat = self._entries(step, slot).to_dict()
            assert self.ids is not None  # set with `active` (flow_slots)
            flat["parcel"] = self.ids[step, slot]
            return flat
        steps, n = self.steps, self.n_parcels
        err = self.errors
        columns = {
            "t": np.repeat(self.t, n),
            "parcel": np.tile(np.arange(n), steps),
        }
        for i, name in enumerate(("x", "y", "theta")):
            columns[name] = self.x[..., i].reshape(-1)
        for i, name in enumerate(("x_ref", "y_ref", "theta_ref")):
            columns[name] = self.x_ref[..., i].reshape(-1)
        columns["v"], columns["omega"] = self.u[..., 0].reshape(-1), self.u[..., 2].reshape(-1)
        for i, name in enumerate(("e_x", "e_y", "e_theta")):
            columns[name] = err[..., i].reshape(-1)
        columns["step_ms"] = self.step_ms.reshape(-1)
        columns["solver_ms"] = self.solver_ms.reshape(-1)
        columns["solver_ok"] = self.ok.reshape(-1).astype(int)
        columns["slip"] = self.slip.reshape(-1)
        columns["v_y"] = self.u[..., 1].reshape(-1)
        columns["allocation_residual"] = self.allocation_residual.reshape(-1)
        assert tuple(columns) == CSV_COLUMNS
        if self.x_est is not None and self.x_meas is not None:
            for i, name in enumerate(ESTIMATE_COLUMNS):
                columns[name] = (self.x_est if i < 3 else self.x_meas)[..., i % 3].reshape(-1)
        return columns

    def write_csv(self, path: Path) -> None:
        """One row per (step, parcel), columns `CSV_COLUMNS` (then `ESTIMATE_COLUMNS`), full float precision."""
        columns = self.to_dict()
        cells = [[repr(float(v)) for v in col] if col.dtype.kind == "f" else col.tolist() for col in columns.values()]
        with path.open("w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(columns)
            writer.writerows(zip(*cells, strict=True))
