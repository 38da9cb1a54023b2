"""Regenerate the example files in models/: exported MJCF and a parcel mesh.

    python scripts/make_models.py

The tests check that `twin model` reproduces each exported file byte for byte.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

import trimesh

from twin.cli import main

MODELS = Path(__file__).resolve().parent.parent / "models"
ALL = "conveyor.rollers=all"
EXPORTS = {
    "conveyor_4x6.xml": (
        "conveyor",
        ["conveyor.rows=4", "conveyor.cols=6", "reference.size=[0.1,0.1]", "parcel.size=[0.1,0.1,0.1]", ALL],
    ),
    "conveyor_20x20.xml": ("conveyor", [ALL]),
    "two_parcels_8x16.xml": ("two_parcels", [ALL]),
    "conveyor_100x400_pool.xml": ("conveyor", ["conveyor.rows=100", "conveyor.cols=400"]),  # the default: a pool
}


def main_models() -> None:
    MODELS.mkdir(exist_ok=True)
    # a 0.2 m drum lying on its side would roll: this one stands upright, 0.12 m tall
    drum = resources.files("twin.scenarios") / "parcel_drum.stl"  # the mesh the built-in `drum` scenario uses
    trimesh.creation.cylinder(radius=0.1, height=0.12, sections=24).export(str(drum))
    for name, (scenario, overrides) in EXPORTS.items():
        args = ["model", scenario, "-o", str(MODELS / name)]
        for item in overrides:
            args += ["--set", item]
        main(args)


if __name__ == "__main__":
    main_models()
