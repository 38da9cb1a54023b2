"""Conveyor Twin: MPC-driven parcels on a steerable-roller conveyor, kinematic and contact-level.

The stages of a run, in order (each a module or package of its own):

    scenario/   TOML or built-in name → Scenario (frozen dataclasses that check themselves; no I/O)
    setup.py    prepare(scenario) → Setup: references, parcel shapes, cell kind and layout, faults, warnings
    cells/      cell kinds (registry.py CELLS): where cells are, what they drive, one cell's MJCF, drawing
    models.py   what a controller predicts with: unicycle or holonomic, kinematic or friction dynamics
    control/    one controller per parcel (LMPC, NMPC, feed-forward; registry.py lists them)
    sensor.py   the pose measurement the controllers see (noise, delay)
    plant/      kinematic (paper Eq. 7) or contact (MuJoCo); the contact plant owns the
                allocation stage (conveyor/allocation.py: twist → cell setpoints, per the kind's drives)
    loop.py     the closed loop: Setup → Result(trace, metrics, outcome)
    outputs/    trace, metrics, run files, Rerun recording, playback, figures, terminal tables
    sweep/      many variants in parallel;  cli/  the `twin` command
    envs/       Gymnasium environments (twin/Tracking-v0) and the policies scored in them

The public API:

    scenario = twin.load_scenario("conveyor", {"plant.kind": "kinematic"})
    result = twin.run(scenario)
    result.metrics["rms_pos"], result.trace.to_dict()["x"]
    twin.save(result, "runs/mine")
"""

from twin.episode import Result
from twin.errors import ScenarioError, TwinError, TwinWarning
from twin.loop import run
from twin.outputs import save
from twin.scenario import Scenario, builtin_names, load_scenario
from twin.setup import Setup, prepare
from twin.status import RunStatus

__version__ = "0.2.0"
__all__ = [
    "Result",
    "RunStatus",
    "Scenario",
    "ScenarioError",
    "Setup",
    "TwinError",
    "TwinWarning",
    "__version__",
    "builtin_names",
    "load_scenario",
    "prepare",
    "run",
    "save",
]
