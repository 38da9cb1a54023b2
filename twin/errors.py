"""One exception family, so the CLI can turn any expected failure into a one-line message (exit 2)."""


class TwinError(Exception):
    """Base of every error the tool raises on purpose (never a backend's own type): bad input, exit 2."""


class ScenarioError(TwinError):
    """A scenario value, file, reference or parcel mesh is malformed, out of range or cannot run."""


class OutputError(TwinError):
    """An output path cannot be written (a file where a folder is needed, no permission, …)."""


class WriteError(TwinError):
    """Writing an output failed after the work was done (a full disk): the run's outputs are incomplete, exit 1."""


class TwinWarning(UserWarning):
    """A scenario that will run, but badly (e.g. a reference faster than the input bounds)."""
