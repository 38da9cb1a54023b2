"""Each cell kind's own scenario table (`[conveyor.<kind>]`); the registry names them.

Pure dataclasses (MuJoCo is not imported here), so loading a scenario stays light.
"""

from __future__ import annotations

from dataclasses import dataclass

from twin.fields import Checked, spec


@dataclass(frozen=True)
class OmniwheelHexConfig(Checked):
    """The omni-wheels of a hexagonal module; defaults from the Celluveyor's proportions and envelope.

    The module's side is the shared `conveyor.hex_side`; rows and cols count modules. A wheel is one
    smooth sphere on a driven hinge (its axle) carrying a free hinge about its drive direction (its
    barrel rollers, `roller_*`).
    """

    SECTION = "conveyor.omniwheel_hex"
    wheel_diameter: float = spec(
        0.0, lo=0.0, hi=10.0, doc="omni-wheel diameter [m]; 0: 0.52 · hex_side (the Celluveyor's); < √3/2 · hex_side"
    )
    speed_kv: float = spec(1.0, lo=0.0, lo_open=True, hi=1e4, doc="wheel speed-loop gain (MuJoCo pid) [N m s/rad]")
    torque: float = spec(1.0, lo=0.0, lo_open=True, hi=1e4, doc="wheel motor torque limit [N m]")
    drive_inertia: float = spec(
        1e-3, lo=0.0, lo_open=True, hi=10.0, doc="wheel and reflected motor inertia about the axle [kg m²]"
    )
    drive_damping: float = spec(1e-4, lo=0.0, hi=100.0, doc="axle bearing damping [N m s/rad]")
    roller_inertia: float = spec(
        1e-5, lo=0.0, lo_open=True, hi=10.0, doc="passive barrel rollers' inertia about the drive direction [kg m²]"
    )
    roller_damping: float = spec(1e-5, lo=0.0, hi=100.0, doc="passive barrel rollers' bearing damping [N m s/rad]")
