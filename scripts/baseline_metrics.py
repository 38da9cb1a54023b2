"""Record the non-timing metrics of the built-in scenarios into tests/data/baseline_metrics.json.

    python scripts/baseline_metrics.py tests/data/baseline_metrics.json

Recorded once before the 2026-12 redesign; tests/test_baseline.py checks every run still gives them.
Run it again only when a change of results is intended, and say so in the commit.
"""

import json
import sys
import warnings

from twin import load_scenario, run
from twin.outputs.metrics import TIMING_KEYS

# Recorded before the redesign of issue 10; tests/data/baseline_metrics.json has since pinned each SI case to
# what it was recorded on as the defaults moved: conveyor.rollers=all (issue 11), controller.tolerance=[] (issue 12).
CASES = {
    "paper-lmpc": ("paper", ["controller.kind=lmpc"]),
    "paper-nmpc": ("paper", ["controller.kind=nmpc"]),
    "conveyor-lmpc-contact": ("conveyor", ["controller.kind=lmpc"]),
    "conveyor-nmpc-contact": ("conveyor", ["controller.kind=nmpc"]),
    "conveyor-lmpc-kinematic": ("conveyor", ["controller.kind=lmpc", "plant.kind=kinematic"]),
    "two_parcels-lmpc-contact": ("two_parcels", []),
    "two_parcels-nmpc-kinematic": ("two_parcels", ["controller.kind=nmpc", "plant.kind=kinematic"]),
    "conveyor-faults-contact": (
        "conveyor",
        [
            "reference.points=120",
            "faults.dead_rollers=0.1",
            "faults.pose_noise=[0.002,0.002,0.01]",
            "faults.stuck_steering=[[10,11,0.5]]",
        ],
    ),
}

if __name__ == "__main__":
    warnings.simplefilter("ignore")
    out = {}
    for name, (source, overrides) in CASES.items():
        m = run(load_scenario(source, overrides)).metrics
        kept = {k: v for k, v in m.items() if k not in TIMING_KEYS and k not in ("warnings", "status_detail")}
        out[name] = {"source": source, "overrides": overrides, "metrics": kept}
        print(name, m["rms_pos"], m["status"], file=sys.stderr)
    with open(sys.argv[1], "w") as fh:
        json.dump(out, fh, indent=1)
