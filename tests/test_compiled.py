"""The compiled loops (`twin.compiled`): one machine-code signature each, whatever the plants pass."""

import importlib

from numba.core.registry import CPUDispatcher

from twin import load_scenario, run
from twin.compiled import KERNELS, warm_up


def _kernels() -> dict[str, CPUDispatcher]:
    found = {}
    for name in KERNELS:
        module = importlib.import_module(name)
        for attr, value in vars(module).items():
            if isinstance(value, CPUDispatcher) and value.__module__ == name:
                found[f"{name}.{attr}"] = value
    return found


def test_every_kernel_keeps_the_one_signature_its_warm_up_compiled():
    """A second signature compiles at run time (seconds without a disk cache): callers pass the warm-up's types."""
    warm_up()
    kernels = _kernels()
    assert len(kernels) >= 15
    warmed = {name: len(k.signatures) for name, k in kernels.items()}
    # a helper only other kernels call compiles into them and has none of its own
    assert all(n <= 1 for n in warmed.values()) and sum(warmed.values()) >= 12, warmed
    short = {"reference.points": 80}
    run(load_scenario("conveyor", {"plant.kind": "surface", **short}))
    run(load_scenario("conveyor", {"plant.kind": "contact", "controller.dynamics": "friction", **short}))
    run(load_scenario("singulate", {"plant.kind": "surface", "flow.duration": 6.0}))
    run(load_scenario("singulate", {"plant.kind": "kinematic", "flow.duration": 6.0}))
    after = {name: len(k.signatures) for name, k in kernels.items()}
    assert after == warmed
