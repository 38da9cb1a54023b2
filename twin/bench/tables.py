"""The benchmark's results as the tables `twin bench` prints."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from rich.table import Table

from twin.bench.controllers import ALLOCATION_TARGET_MS, MODEL_TARGETS_MS, SEPARATION_TARGETS_MS
from twin.bench.scale import TARGET_ROWS

if TYPE_CHECKING:
    pass


def tables(results: dict[str, Any]) -> list[Table]:
    ctrl = Table(title="controller step, closed loop on `paper` (ms)")
    for col in ("controller", "median", "p95", "p99", "max", "solver median", "ours / peer", "same optimum"):
        ctrl.add_column(col, justify="right")
    for name, row in results["controllers"].items():
        if "skipped" in row:
            ctrl.add_row(name, row["skipped"], "", "", "", "", "", "")
            continue
        s = row["step_ms"]
        ratio = f"{row['ratio_ours_over_peer']:.3f}" if "ratio_ours_over_peer" in row else ""
        same = str(row.get("same_optimum", ""))
        ctrl.add_row(
            name.upper() if name in ("lmpc", "nmpc") else name,
            f"{s['median']:.4f}",
            f"{s['p95']:.4f}",
            f"{s['p99']:.4f}",
            f"{s['max']:.3f}",
            f"{row['solver_ms']['median']:.4f}",
            ratio,
            same,
        )
    scale = results["scale"]
    phys = Table(title="at scale: one parcel, contact plant (roller pool vs a body per cell) and surface plant (tops)")
    for col in ("grid", "rollers", "bodies", "build (s)", "cached (ms)", "µs / physics step", "× 20×20 pool", "RTF"):
        phys.add_column(col, justify="right")
    for name, row in scale.items():
        if name == "targets":
            continue
        phys.add_row(
            name,
            str(row["cells"]),
            str(row["roller_bodies"]),
            f"{row['build_s']:.2f}",
            f"{1e3 * row['cached_build_s']:.1f}",
            f"{row['us_per_physics_step']:.0f}",
            f"{row['physics_ratio_to_20x20_pool']:.2f}",
            f"{row['rtf_end_to_end']:.1f}",
        )
    t = scale["targets"]
    lim = t["limits"]
    targets = Table(title="scale targets (issue #11), measured in this run")
    for col in ("target", "measured", "limit", ""):
        targets.add_column(col, justify="right")
    for label, measured, limit, fmt, sense in TARGET_ROWS:
        value, bound = t[measured], lim[limit]
        ok = value <= bound if sense == "≤" else value >= bound
        targets.add_row(label, format(value, fmt), f"{sense} {bound}", "met" if ok else "NOT MET")
    prof = results["step_profile"]
    profile = Table(title="one pooled control step on the default scenario [ms]")
    profile.add_column("stage")
    profile.add_column("ms / step", justify="right")
    profile.add_column("share", justify="right")
    for stage, ms in prof["ms"].items():
        profile.add_row(stage, f"{ms:.3f}", f"{100 * ms / prof['total_ms']:.0f} %")
    profile.add_row("total", f"{prof['total_ms']:.3f}", f"RTF {prof['rtf']:.1f}")
    e2e, acc = results["end_to_end"], results["accuracy"]
    other = Table(title="end to end (default scenario) and accuracy")
    other.add_column("figure")
    other.add_column("value", justify="right")
    other.add_row("real-time factor, no recording", f"{e2e['rtf_no_recording']:.1f}")
    other.add_row("real-time factor, recording", f"{e2e['rtf_recording']:.1f}")
    other.add_row("recording overhead", f"{100 * e2e['recording_overhead']:.0f} %")
    other.add_row("run.rrd size (MB)", f"{e2e['rrd_mb']:.2f}")
    other.add_row("RMS position error at dt = 0.5 ms (mm)", f"{1e3 * acc['rms_pos_fine']:.2f}")
    for dt in ("0.002", "0.005"):
        row = acc[f"dt={dt}"]
        other.add_row(
            f"dt = {1e3 * float(dt):g} ms: RMS error (mm), vs 0.5 ms, RTF",
            f"{1e3 * row['rms_pos']:.2f}, {100 * row['relative_difference']:.1f} % off, {row['rtf']:.1f}",
        )
    tabs = [ctrl, phys, targets, profile, other, models_table(results["models"])]
    return [*tabs, separation_table(results["separation"])]


def models_table(models: dict[str, Any]) -> Table:
    """The `bench_models` figures with the issue's targets."""
    per_model = Table(title="controller step by parcel model, `conveyor` on the kinematic plant (ms)")
    for col in ("controller / model", "step median", "p95", "× unicycle", "RMS pos (mm)", "fails", "target"):
        per_model.add_column(col, justify="right")
    for name, row in models.items():
        if name.startswith("contact"):
            continue
        kind = name.split()[0]
        base = models[f"{kind} unicycle/kinematic"]["step_ms"]["median"]
        median = row["step_ms"]["median"]
        limit = MODEL_TARGETS_MS.get(kind) if "unicycle/kinematic" not in name else None
        verdict = "" if limit is None else f"≤ {limit} ms: {'met' if median <= limit else 'NOT MET'}"
        per_model.add_row(
            name,
            f"{median:.4f}",
            f"{row['step_ms']['p95']:.4f}",
            f"{median / base:.2f}",
            f"{1e3 * row['rms_pos']:.2f}",
            str(row["failures"]),
            verdict,
        )
    qp = models["contact allocation qp"]
    alloc_ms = qp["allocation_ms"]["median"]
    per_model.add_row(
        "QP allocation per parcel (contact)",
        f"{alloc_ms:.4f}",
        f"{qp['allocation_ms']['p95']:.4f}",
        f"RTF {qp['rtf']:.1f} vs {models['contact allocation rigid']['rtf']:.1f} rigid",
        f"{1e3 * qp['rms_pos']:.2f}",
        "",
        f"≤ {ALLOCATION_TARGET_MS} ms: {'met' if alloc_ms <= ALLOCATION_TARGET_MS else 'NOT MET'}",
    )
    return per_model


def separation_table(separation: dict[str, Any]) -> Table:
    """The `bench_separation` figures with issue 24's targets (4 neighbours)."""
    table = Table(title="MPC step with separation rows (flow.coordination = mpc), standing neighbours (ms)")
    for col in ("controller, neighbours", "step median", "p95", "rows median", "target"):
        table.add_column(col, justify="right")
    for name, row in separation.items():
        kind, count = name.split()
        median = row["step_ms"]["median"]
        limit = SEPARATION_TARGETS_MS[kind] if count == "4" else None
        verdict = "" if limit is None else f"≤ {limit} ms: {'met' if median <= limit else 'NOT MET'}"
        table.add_row(
            f"{kind.upper()}, {count}",
            f"{median:.4f}",
            f"{row['step_ms']['p95']:.4f}",
            f"{row['rows_ms']['median']:.4f}",
            verdict,
        )
    return table
