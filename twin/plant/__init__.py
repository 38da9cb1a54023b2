"""Plants the controllers drive: the paper's kinematic model, and (later) the contact twin."""

from twin.plant.base import Plant
from twin.plant.kinematic import KinematicPlant

__all__ = ["KinematicPlant", "Plant"]
