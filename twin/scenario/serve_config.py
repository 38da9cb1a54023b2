"""The `[sensors]` and `[serve]` tables: the photo-eyes a served twin reports, how its drives treat a client."""

from __future__ import annotations

import re
from dataclasses import dataclass

from twin.errors import ScenarioError
from twin.fields import Checked, key, spec

EYE_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]{0,39}")  # an OPC UA browse name a PLC tag can copy


@dataclass(frozen=True)
class PhotoEyeConfig(Checked):
    """A light barrier over the surface: a beam of `length` through `position` along `direction`."""

    SECTION = "sensors.photo_eyes"
    name: str = spec("Eye", doc="the photo-eye's node name under PhotoEyes (a letter, then letters, digits, _)")
    position: tuple[float, ...] = spec((0.0, 0.0), length=2, lo=-1e4, hi=1e4, doc="the beam's middle (x, y) [m]")
    direction: float = spec(90.0, lo=-360.0, hi=360.0, doc="the beam's direction from the x axis [deg]")
    length: float = spec(0.5, lo=0.0, lo_open=True, hi=1e4, doc="the beam's length [m]")

    def check(self, where: str) -> None:
        if not EYE_NAME.fullmatch(self.name):
            raise ScenarioError(
                f"{key(where, 'name')} = {self.name!r}: allowed: a letter, then up to 39 letters, digits or _"
            )


@dataclass(frozen=True)
class SensorsConfig(Checked):
    """Signals a PLC reads from the twin (`twin serve`): photo-eyes beside the flow's own."""

    SECTION = "sensors"
    flow_eyes: bool = spec(True, doc="a flow gets photo-eyes at its infeed (Infeed) and each exit (Outlet, Exit0, …)")
    photo_eyes: tuple[PhotoEyeConfig, ...] = spec((), max_length=256, doc="more photo-eyes ([[sensors.photo_eyes]])")

    def check(self, where: str) -> None:
        names = [eye.name for eye in self.photo_eyes]
        for name in names:
            if names.count(name) > 1:
                raise ScenarioError(f"{key(where, 'photo_eyes')}: the name {name!r} is used twice; allowed: unique")


@dataclass(frozen=True)
class ServeConfig(Checked):
    """How a served twin (`twin serve --control external` or `cells`) treats a client's commands."""

    SECTION = "serve"
    watchdog: int = spec(
        10,
        lo=1,
        hi=1_000_000,
        doc="control steps a parcel slot's command (or the cells' setpoints) is held without a fresh write before "
        "the drives stop",
    )
