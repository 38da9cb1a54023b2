"""Scenario loading: overrides, kind shorthands, and one-line errors with exit code 2."""

import pytest

from twin.cli import main
from twin.errors import ScenarioError
from twin.scenario import builtin_names, load_scenario, parse_override


def test_paper_is_table_i():
    s = load_scenario("paper")
    c = s.controller
    assert (c.ts, c.horizon, c.v_max, c.omega_max) == (0.05, 5, 10.0, 4.0)
    assert s.plant.noise_variance == 0.0011 and s.reference.points == 800
    assert c.lmpc.q == (1e3, 1e3, 1e3) and c.lmpc.r == (0.1, 1e-3)
    assert c.nmpc.q == (100.0, 100.0, 80.0) and c.nmpc.r == (1.0, 1.0)
    assert "paper" in builtin_names()


def test_override_values_are_toml_else_strings():
    assert parse_override("plant.noise_variance=0") == (["plant", "noise_variance"], 0)
    assert parse_override("controller.q=[1, 2, 3]") == (["controller", "q"], [1, 2, 3])
    assert parse_override("reference.path=data/route.csv") == (["reference", "path"], "data/route.csv")
    assert parse_override('name="x y"') == (["name"], "x y")


def test_shorthand_sets_the_selected_controller_table():
    s = load_scenario("paper", ["controller.kind=nmpc", "controller.q=[1,2,3]", "controller.solver=ipopt"])
    assert s.controller.nmpc.q == (1.0, 2.0, 3.0) and s.controller.nmpc.solver == "ipopt"
    assert s.controller.lmpc.q == (1e3, 1e3, 1e3)


def test_csv_paths_from_the_command_line_resolve_against_cwd(tmp_path, monkeypatch):
    (tmp_path / "data").mkdir()
    (tmp_path / "data" / "route.csv").write_text("t,x,y\n0,0,0\n1,1,0\n2,2,1\n")
    monkeypatch.chdir(tmp_path)
    s = load_scenario("paper", ["reference.kind=csv", "reference.path=data/route.csv"])
    assert s.reference.path == str(tmp_path / "data" / "route.csv")


BAD = [
    (["controller.horizonn=5"], "controller.horizonn: unknown key"),
    (["controller.horizon=-1"], "controller.horizon = -1: out of range; allowed: integer with 1 ≤ value ≤ 100"),
    (["controller.horizon=2.5"], "controller.horizon = 2.5: wrong type"),
    (['controller.ts="fast"'], "controller.ts = 'fast': wrong type"),
    (["controller.lmpc.q=[1,nan,1]"], "controller.lmpc.q[1] = nan: not finite"),
    (["controller.nmpc.r=[1]"], "controller.nmpc.r = [1]: wrong length"),
    (["plant.noise_variance=-1"], "plant.noise_variance = -1.0: out of range"),
    (["reference.kind=spiral"], "reference.kind = 'spiral': allowed: one of figure8|circle|lane_change|route|csv"),
    (["controller.lmpc.solver=nosuch"], "controller.lmpc.solver = 'nosuch': not an installed QP backend"),
    (["bogus=1"], "bogus: unknown key"),
    (["reference.path=route.csv"], "has no effect with reference.kind = 'figure8'; allowed: with kind = csv"),
    (["reference.kind=circle", "reference.turn_radius=1"], "has no effect with reference.kind = 'circle'"),
    (["reference.kind=circle", "reference.shifts=2"], "has no effect with reference.kind = 'circle'"),
    (["reference.heading=csv"], "reference.heading = 'csv': kind = 'figure8' has no theta column"),
    (["controller.model=car"], "controller.model = 'car': allowed: one of unicycle|holonomic"),
    (["controller.dynamics=slip"], "controller.dynamics = 'slip': allowed: one of kinematic|friction"),
    (["controller.tolerance=[0.01]"], "controller.tolerance = [0.01]: allowed: [position m, heading rad] or []"),
    (["controller.tolerance=[0.01,0]"], "controller.tolerance[1] = 0.0: out of range"),
    (
        ["controller.tolerance=[0.01,0.1]", "controller.lmpc.q=[1,1,1]"],
        "controller.tolerance and controller.lmpc.q are both set; allowed: one of them",
    ),
    (
        ["controller.kind=nmpc", "controller.nmpc.solver=fatrop", "controller.model=holonomic"],
        "controller.nmpc.solver = 'fatrop': its structure detection covers the paper's unicycle only",
    ),
    (["conveyor.allocation=lp"], "conveyor.allocation = 'lp': allowed: one of rigid|qp"),
    (["conveyor.roller_speed_max=-1"], "conveyor.roller_speed_max = -1.0: out of range"),
    (["plant.dynamics=wet"], "plant.dynamics = 'wet': allowed: one of kinematic|friction"),
    (["conveyor.roller_speed_max=0.2"], "has no effect with conveyor.allocation = 'rigid'; allowed: with allocation"),
    (["plant.kind=contact", "plant.dynamics=friction"], "plant.dynamics = 'friction': has no effect on the contact"),
    (["reference.theta=1"], "reference.theta = 1: has no effect with heading = 'auto' on kind = 'figure8'"),
    (["reference.kind=lane_change", "reference.shifts=100"], "reference.points = 800: too few for 100 shift(s)"),
    (
        ["controller.kind=feedforward", "controller.model=holonomic", "controller.feedforward.lateral=3"],
        "controller.feedforward.lateral = 3: has no effect with model = 'holonomic'",
    ),
    (
        ["controller.kind=feedforward", "controller.feedforward.kd=[1,0,0]"],
        "controller.feedforward.kp[0] = 4, kd[0] = 1: an unstable loop at ts = 0.05 s",
    ),
]


@pytest.mark.parametrize(("overrides", "message"), BAD)
def test_bad_values_give_one_line_errors(overrides, message, tmp_path, capsys):
    with pytest.raises(ScenarioError) as info:
        load_scenario("paper", overrides)
    assert message in str(info.value)
    args = ["run", "paper", "--quiet", "--out", str(tmp_path)]
    for o in overrides:
        args += ["--set", o]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and message.split(":")[0] in err
    assert len(err.splitlines()) == 1 and "Traceback" not in err


def test_bad_toml_files(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[controller\nkind = 1")
    assert main(["run", str(bad), "--quiet"]) == 2
    assert "invalid TOML" in capsys.readouterr().err
    csv = tmp_path / "back.csv"
    csv.write_text("t,x,y\n0,0,0\n2,1,1\n1,2,2\n")
    scen = tmp_path / "csv.toml"
    scen.write_text('[reference]\nkind = "csv"\npath = "back.csv"\n')
    assert main(["run", str(scen), "--quiet"]) == 2
    assert "time must strictly increase" in capsys.readouterr().err
    assert main(["run", "nosuch", "--quiet"]) == 2
    assert "neither a built-in" in capsys.readouterr().err


@pytest.mark.parametrize("name", builtin_names())
def test_to_dict_round_trips(name):
    from twin.scenario import from_dict

    s = load_scenario(name)
    assert from_dict(s.to_dict()) == s


def test_override_indexes_arrays_of_tables():
    s = load_scenario("two_parcels", ["parcels.1.mass=3.5", "parcels.0.reference.points=50"])
    assert s.parcels[1].mass == 3.5 and s.parcels[0].mass == 2.0
    assert s.parcels[0].reference.points == 50
    with pytest.raises(ScenarioError, match=r"allowed: an index 0\.\.1"):
        load_scenario("two_parcels", ["parcels.2.mass=1"])


@pytest.mark.parametrize(
    ("module", "name", "registry"),
    [("controller_config", "ControllerConfig", "CONTROLLERS"), ("conveyor_config", "ConveyorConfig", "CELLS")],
)
def test_the_type_checkers_view_of_a_registry_grown_table_lists_every_registered_table(module, name, registry):
    """The class mypy reads (under TYPE_CHECKING) names exactly the tables the registry adds at run time."""
    import ast
    import importlib
    from pathlib import Path

    import twin.registry

    path = Path(importlib.import_module(f"twin.scenario.{module}").__file__)
    stub = next(
        node for node in ast.walk(ast.parse(path.read_text())) if isinstance(node, ast.ClassDef) and node.name == name
    )
    declared = {(n.target.id, ast.unparse(n.annotation)) for n in stub.body if isinstance(n, ast.AnnAssign)}
    tables = getattr(twin.registry, registry)
    assert declared == {(k, e.table.__name__) for k, e in tables.items() if e.table}
