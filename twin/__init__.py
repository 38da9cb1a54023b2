"""Conveyor Twin: MPC-driven parcels on a steerable-roller conveyor, kinematic and contact-level.

The stages of a run, in order (each a module or package of its own):

    scenario/   TOML or built-in name → Scenario (frozen dataclasses that check themselves; no I/O)
    setup.py    prepare(scenario) → Setup: references, parcel shapes, cell kind and layout, faults, warnings
    cells/      cell kinds (registry.py CELLS): where cells are, what they drive, one cell's MJCF, drawing
    tasks/      what the parcels should do: tracking their references, or a flow (arrivals, plans, exits)
    models.py   what a controller predicts with: unicycle or holonomic, kinematic or friction dynamics
    control/    one controller per parcel (LMPC, NMPC, feed-forward; registry.py lists them) and the
                policy that runs them (control/policy.py)
    sensor.py   the pose measurement the controllers see (noise, delay)
    episode.py  the episode core, the one place a step happens: task, sensor, command, plant, trace
    plant/      kinematic (paper Eq. 7) or contact (MuJoCo); the contact plant owns the
                allocation stage (conveyor/allocation.py: twist → cell setpoints, per the kind's drives)
    loop.py     twin.run: the episode driven by the scenario's controllers (stops, failures, progress)
    outputs/    trace, metrics, run files, Rerun recording, playback, figures, terminal tables
    sweep/      many variants in parallel;  cli/  the `twin` command
    envs/       Gymnasium environments (twin/Tracking-v0, twin/Flow-v0) on the same episode core
    serve/      `twin serve`: the same episode core behind an OPC UA server (the serve extra)
    planar.py   the plane's maths (rotations, angle wrap, rigid field), used by all of the above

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
