"""The full time series of a run, as arrays, and its CSV form."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from twin.unicycle import tracking_error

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
)


@dataclass
class Trace:
    """Per control step k and parcel j: pose (k, j, 3), reference (k, j, 3), input (k, j, 2), timings.

    Poses are stored with θ moved by whole turns next to θ_ref, so the two plot on one axis.
    `predicted` holds each MPC horizon (k, j, H+1, 3).
    """

    t: np.ndarray
    x: np.ndarray
    x_ref: np.ndarray
    u: np.ndarray
    step_ms: np.ndarray
    solver_ms: np.ndarray
    ok: np.ndarray
    predicted: np.ndarray

    @classmethod
    def allocate(cls, steps: int, n_parcels: int, horizon: int, ts: float) -> Trace:
        return cls(
            t=ts * np.arange(steps),
            x=np.zeros((steps, n_parcels, 3)),
            x_ref=np.zeros((steps, n_parcels, 3)),
            u=np.zeros((steps, n_parcels, 2)),
            step_ms=np.zeros((steps, n_parcels)),
            solver_ms=np.zeros((steps, n_parcels)),
            ok=np.ones((steps, n_parcels), dtype=bool),
            predicted=np.zeros((steps, n_parcels, horizon + 1, 3)),
        )

    def truncated(self, steps: int) -> Trace:
        """The first `steps` rows (a run that stopped early keeps what it did)."""
        return Trace(**{name: getattr(self, name)[:steps] for name in self.__dataclass_fields__})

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

    def write_csv(self, path: Path) -> None:
        """One row per (step, parcel), columns `CSV_COLUMNS`, full float precision."""
        err = self.errors
        with path.open("w", newline="") as fh:
            writer = csv.writer(fh)
            writer.writerow(CSV_COLUMNS)
            for k in range(self.steps):
                for j in range(self.n_parcels):
                    writer.writerow(
                        [
                            repr(float(self.t[k])),
                            j,
                            *map(repr, map(float, self.x[k, j])),
                            *map(repr, map(float, self.x_ref[k, j])),
                            *map(repr, map(float, self.u[k, j])),
                            *map(repr, map(float, err[k, j])),
                            repr(float(self.step_ms[k, j])),
                            repr(float(self.solver_ms[k, j])),
                            int(self.ok[k, j]),
                        ]
                    )
