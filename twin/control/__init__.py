"""Model predictive controllers for the unicycle abstraction of a parcel."""

from twin.control.base import Controller, ControlResult, make_controller

__all__ = ["ControlResult", "Controller", "make_controller"]
