"""Plants the controllers drive: the paper's kinematic model and the MuJoCo contact twin (`twin.registry.PLANTS`)."""

from __future__ import annotations

from typing import TYPE_CHECKING

from twin.plant.base import Plant, Scene, StepLog
from twin.registry import PLANTS

if TYPE_CHECKING:
    from twin.setup import Setup

__all__ = ["Plant", "Scene", "StepLog", "make_plant"]


def make_plant(setup: Setup) -> Plant:
    """The plant the scenario names, every parcel at its reference's first pose (paper Sec. IV-A)."""
    return PLANTS.load(setup.scenario.plant.kind).from_setup(setup)
