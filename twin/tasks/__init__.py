"""What the parcels of an episode should do: follow their references (tracking) or flow through a section."""

from __future__ import annotations

from typing import TYPE_CHECKING

from twin.tasks.tracking import TrackingTask

if TYPE_CHECKING:
    from twin.episode import Task
    from twin.plant import Plant
    from twin.setup import Setup

__all__ = ["TrackingTask", "make_task"]


def make_task(setup: Setup, plant: Plant) -> Task:
    """The scenario's task: a flow ([flow]) on `plant`'s slots, else every parcel tracking its reference."""
    if setup.flow is None:
        return TrackingTask(setup)
    from twin.tasks.flow import FlowTask

    return FlowTask(setup, plant)
