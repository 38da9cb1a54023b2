"""Scenarios: TOML files (or built-in names) validated into frozen dataclasses that check themselves."""

from twin.scenario.loading import (
    DEFAULT_SCENARIO,
    apply_overrides,
    builtin_dir,
    builtin_names,
    from_dict,
    load_raw,
    load_scenario,
    parse_override,
)
from twin.scenario.schema import (
    ControllerConfig,
    ConveyorConfig,
    FaultsConfig,
    ParcelConfig,
    PlantConfig,
    ReferenceConfig,
    Scenario,
)

__all__ = [
    "DEFAULT_SCENARIO",
    "ControllerConfig",
    "ConveyorConfig",
    "FaultsConfig",
    "ParcelConfig",
    "PlantConfig",
    "ReferenceConfig",
    "Scenario",
    "apply_overrides",
    "builtin_dir",
    "builtin_names",
    "from_dict",
    "load_raw",
    "load_scenario",
    "parse_override",
]
