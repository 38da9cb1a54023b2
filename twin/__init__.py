"""Conveyor Twin: MPC-driven parcels on a steerable-roller conveyor, kinematic and contact-level."""

__version__ = "0.1.0"
