"""One exception family, so the CLI can turn any expected failure into a one-line message."""


class TwinError(Exception):
    """Base of every error the tool raises on purpose (never a backend's own type)."""


class ScenarioError(TwinError):
    """A scenario value, file, reference or parcel mesh is malformed, out of range or cannot run."""
