"""Shared fixtures: small scenarios built from the built-ins with overrides."""

from __future__ import annotations

import pytest

from twin.scenario import Scenario, load_scenario


@pytest.fixture
def paper() -> Scenario:
    return load_scenario("paper")


def short(*overrides: str, points: int = 200, source: str = "paper") -> Scenario:
    """The built-in scenario cut to `points` steps, with extra overrides."""
    return load_scenario(source, [f"reference.points={points}", *overrides])
