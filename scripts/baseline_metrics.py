"""Record the non-timing metrics of the built-in scenarios into tests/data/baseline_metrics.json.

    python scripts/baseline_metrics.py tests/data/baseline_metrics.json
    python scripts/baseline_metrics.py --flows tests/data/baseline_flows.json

Recorded once before the 2026-12 redesign (the flows before the episode core of issue 20; the
surface plant's cases when it moved to carriers, issue 23; `start_from_rest` later); tests/test_baseline.py checks every
run still gives them. Run it again only when a change of results is intended, and say so in the
commit; `--only NAME ...` records just those cases into the file, keeping the others as they are.
"""

import json
import sys
import warnings

from twin import load_scenario, run
from twin.outputs.flow_log import FLOW_COLUMNS
from twin.outputs.metrics import TIMING_KEYS

# Recorded before the redesign of issue 10; tests/data/baseline_metrics.json has since pinned each SI case to
# what it was recorded on as the defaults moved: conveyor.rollers=all (issue 11), controller.tolerance=[] (issue 12).
CASES = {
    "paper-lmpc": ("paper", ["controller.kind=lmpc"]),
    "paper-nmpc": ("paper", ["controller.kind=nmpc"]),
    "conveyor-lmpc-contact": ("conveyor", ["controller.kind=lmpc"]),
    "conveyor-nmpc-contact": ("conveyor", ["controller.kind=nmpc"]),
    "conveyor-lmpc-kinematic": ("conveyor", ["controller.kind=lmpc", "plant.kind=kinematic"]),
    "conveyor-lmpc-surface": ("conveyor", ["controller.kind=lmpc", "plant.kind=surface"]),  # added with the carriers
    "two_parcels-lmpc-contact": ("two_parcels", []),
    # the friction-dynamics LMPC, added when its condensing took the rate limits as an argument (1e-14 apart)
    "start_from_rest-contact": ("start_from_rest", []),
    "start_from_rest-surface": ("start_from_rest", ["plant.kind=surface"]),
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

# The built-in flows as they run (60 s of arrivals), on both plants: metrics and every flow.csv row.
FLOW_CASES = {
    "singulate-contact": ("singulate", []),
    "singulate-kinematic": ("singulate", ["plant.kind=kinematic"]),
    "sort-contact": ("sort", []),
    "sort-kinematic": ("sort", ["plant.kind=kinematic"]),
    "singulate-surface": ("singulate", ["plant.kind=surface"]),  # added with the carriers
}


def kept_metrics(metrics: dict) -> dict:
    """The metrics a refactor must keep: all but timings and the free-text fields."""
    return {k: v for k, v in metrics.items() if k not in TIMING_KEYS and k not in ("warnings", "status_detail")}


if __name__ == "__main__":
    warnings.simplefilter("ignore")
    flows = sys.argv[1] == "--flows"
    only = sys.argv[sys.argv.index("--only") + 1 : -1] if "--only" in sys.argv else None
    out = {}
    if only is not None:
        with open(sys.argv[-1]) as fh:
            out = json.load(fh)
    for name, (source, overrides) in (FLOW_CASES if flows else CASES).items():
        if only is not None and name not in only:
            continue
        result = run(load_scenario(source, overrides))
        out[name] = {"source": source, "overrides": overrides, "metrics": kept_metrics(result.metrics)}
        if flows:
            out[name]["flow"] = [dict(zip(FLOW_COLUMNS, r.row(), strict=True)) for r in result.flow.records]
        print(name, result.metrics["rms_pos"], result.metrics["status"], file=sys.stderr)
    with open(sys.argv[-1], "w") as fh:
        json.dump(out, fh, indent=1 if flows else 2)  # as each file was first written
        fh.write("" if flows else "\n")
