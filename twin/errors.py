"""One exception family, so the CLI can turn any expected failure into a one-line message."""


class TwinError(Exception):
    """Base of every error the tool raises on purpose (never a backend's own type)."""


class ScenarioError(TwinError):
    """A scenario value, file or reference is malformed or out of range."""


class ModelError(TwinError):
    """The conveyor model (MJCF, parcel mesh) cannot be built."""


class SolverError(TwinError):
    """An optimal-control solve failed and the caller asked not to fall back."""
