"""Record the non-timing metrics of the built-in scenarios (pre-redesign reference)."""
import json, sys
from twin.metrics import TIMING_KEYS
from twin.scenario import load_scenario
from twin.sim import run

CASES = {
    "paper-lmpc": ("paper", ["controller.kind=lmpc"]),
    "paper-nmpc": ("paper", ["controller.kind=nmpc"]),
    "conveyor-lmpc-contact": ("conveyor", ["controller.kind=lmpc"]),
    "conveyor-nmpc-contact": ("conveyor", ["controller.kind=nmpc"]),
    "conveyor-lmpc-kinematic": ("conveyor", ["controller.kind=lmpc", "plant.kind=kinematic"]),
    "two_parcels-lmpc-contact": ("two_parcels", []),
    "two_parcels-nmpc-kinematic": ("two_parcels", ["controller.kind=nmpc", "plant.kind=kinematic"]),
    "conveyor-faults-contact": ("conveyor", ["reference.points=120", "faults.dead_rollers=0.1", "faults.pose_noise=[0.002,0.002,0.01]", "faults.stuck_steering=[[10,11,0.5]]"]),
}
out = {}
for name, (source, overrides) in CASES.items():
    m = run(load_scenario(source, overrides)).metrics
    out[name] = {"source": source, "overrides": overrides,
                 "metrics": {k: v for k, v in m.items() if k not in TIMING_KEYS and k != "warnings"}}
    print(name, m["rms_pos"], m["status"], file=sys.stderr)
json.dump(out, open(sys.argv[1], "w"), indent=1)
