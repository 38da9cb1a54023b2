"""What a learner needs from the envs: normalisation, reward scale, random start phase, randomised parcels, residual.

The training examples run end to end for a few hundred steps where stable-baselines3 is installed.
"""

import importlib
import json
import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import twin.envs  # registers the environments
from twin.cli import main
from twin.envs import MpcPolicy, evaluate
from twin.errors import TwinError
from twin.reference import from_phase, is_closed
from twin.setup import prepare

SHORT = {"reference.points": 60, "reference.laps": 0.15}
LOOP = {"reference.points": 200}  # one whole lap of the figure-eight in 10 s: closed, so it may start anywhere
EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
RESERVED = ("id", "scenario", "plant", "overrides")  # what an example's env dict sets outside --option


def _env(overrides=None, plant="kinematic", **kwargs):
    return gymnasium.make("twin/Tracking-v0", scenario="conveyor", plant=plant, overrides=overrides, **kwargs)


def _zero(env):
    return lambda obs: np.zeros(env.action_space.shape, dtype=np.float32)


def test_normalised_action_maps_plus_minus_one_to_the_bounds():
    env = _env(SHORT, normalize=True)
    assert env.action_space.low.tolist() == [-1.0, -1.0] and env.action_space.high.tolist() == [1.0, 1.0]
    env.reset(seed=0)
    env.step(np.array([1.0, -1.0], dtype=np.float32))
    env.step(np.array([-0.5, 0.25], dtype=np.float32))
    env.step(np.array([7.0, -7.0], dtype=np.float32))  # beyond ±1: the bounds
    u = env.unwrapped.trace.u[:3, 0]
    np.testing.assert_allclose(u, [[1.0, 0.0, -2.0], [-0.5, 0.0, 0.5], [1.0, 0.0, -2.0]], atol=1e-7)


def test_normalised_observation_is_the_plain_one_in_steps_at_full_speed():
    plain, scaled = _env(SHORT), _env(SHORT, normalize=True)
    a, _ = plain.reset(seed=2)
    b, _ = scaled.reset(seed=2)
    for _ in range(5):
        action = np.array([0.2, 0.4], dtype=np.float32)
        a, *_ = plain.step(action)
        b, *_ = scaled.step(action / np.array([1.0, 2.0], dtype=np.float32))
    reach, turn = 1.0 * 0.05, 2.0 * 0.05  # v_max·Ts [m], ω_max·Ts [rad]
    pose, twist = [reach, reach, turn], [1.0, 1.0, 2.0]
    scale = np.array(pose + twist + pose * 5 + twist * 5)
    np.testing.assert_allclose(b, a / scale, rtol=1e-6, atol=1e-7)
    assert np.abs(b).max() > 0.5  # an observation of order one


def test_reward_scale_scales_every_reward():
    one, tenth = _env(SHORT), _env(SHORT, reward_scale=0.1)
    one.reset(seed=1)
    tenth.reset(seed=1)
    for u in ([0.1, 0.0], [0.3, 0.5], [0.0, -1.0]):
        r1 = one.step(np.array(u, dtype=np.float32))[1]
        r2 = tenth.step(np.array(u, dtype=np.float32))[1]
        assert r1 < 0 and r2 == pytest.approx(0.1 * r1, rel=1e-12)


def test_from_phase_begins_a_closed_loop_elsewhere():
    ref = prepare(twin.load_scenario("conveyor", {"plant.kind": "kinematic"})).references[0]
    assert is_closed(ref)
    moved = from_phase(ref, 150)
    assert moved.steps == ref.steps
    np.testing.assert_array_equal(moved.states[: ref.steps - 150 - 1], ref.states[150:-1])
    np.testing.assert_allclose(moved.states[-1], moved.states[0], atol=1e-12)  # still closed
    assert np.abs(np.diff(moved.states[:, 2])).max() < 0.1  # no jump of the heading at the seam
    assert not is_closed(prepare(twin.load_scenario("conveyor", {"reference.laps": 0.5})).references[0])


def test_random_start_spreads_the_starts_and_stays_seeded():
    env = _env(LOOP, start="random")
    phases, starts = [], []
    for seed in range(20):
        obs, info = env.reset(seed=seed)
        phases.append(info["phase"])
        starts.append(env.unwrapped.now.true[0].copy())
        np.testing.assert_allclose(obs[:3], 0.0, atol=1e-9)  # begun on the reference
    assert len(set(phases)) >= 15 and max(phases) - min(phases) > 100  # spread over the 199 samples
    assert len({tuple(np.round(s, 6)) for s in starts}) == len(set(phases))
    runs = []
    for _ in range(2):
        obs, info = env.reset(seed=4)
        seen = [obs]
        for u in np.random.default_rng(0).uniform(-0.5, 0.5, (10, 2)).astype(np.float32):
            seen.append(env.step(u)[0])
        runs.append((info["phase"], np.array(seen)))
    assert runs[0][0] == runs[1][0] and np.array_equal(runs[0][1], runs[1][1])
    episode = evaluate(env, MpcPolicy(env), 1, seed=3)[0]
    assert episode["steps"] == 200 and episode["status"] == "ok" and episode["rms_pos"] < 0.01


def test_default_start_is_the_beginning():
    _, info = _env(LOOP).reset(seed=5)
    assert info["phase"] == 0


def test_randomize_draws_each_episode_from_its_seed():
    ranges = {"parcel.mass": (8.0, 20.0), "parcel.friction": (0.2, 0.5)}
    env = _env(SHORT, randomize=ranges).unwrapped
    drawn = []
    for seed in (0, 1, 2, 0):
        env.reset(seed=seed)
        parcel = env.setup.scenario.parcel
        assert 8.0 <= parcel.mass <= 20.0 and 0.2 <= parcel.friction <= 0.5
        drawn.append((parcel.mass, parcel.friction))
    assert drawn[0] == drawn[3] and len(set(drawn)) == 3
    assert env.scenario.parcel.mass == 5.0  # what the MPC is built from is the scenario's


@pytest.mark.parametrize(
    ("option", "value", "message"),
    [
        ("normalize", "yes", "normalize = 'yes': allowed: True or False"),
        ("residual", 1, "residual = 1: allowed: True or False"),
        ("residual_fraction", 0.0, "residual_fraction = 0.0: allowed: a number in (0, 1]"),
        ("residual_fraction", 1.5, "residual_fraction = 1.5: allowed: a number in (0, 1]"),
        ("reward_scale", 0, "reward_scale = 0: allowed: a number > 0"),
        ("start", "middle", "start = 'middle': allowed: 'beginning' or 'random'"),
        ("randomize", [1], "randomize = [1]: allowed: a mapping"),
        ("randomize", {"controller.v_max": (1, 2)}, "allowed: a scenario key outside [controller]"),
        ("randomize", {"parcel.mass": (3, 1)}, "low ≤ high"),
        ("randomize", {"parcel.mass": (1, 1e5)}, "parcel.mass"),
        ("randomize", {"parcel.nosuch": (1, 2)}, "nosuch"),
    ],
)
def test_options_are_refused_in_one_line(option, value, message):
    with pytest.raises((TwinError, twin.errors.ScenarioError)) as err:
        _env(SHORT, **{option: value})
    assert message in str(err.value) and "\n" not in str(err.value)


def test_an_unknown_option_is_named():
    with pytest.raises(TypeError, match="bad"):
        _env(SHORT, bad=1)


def test_random_start_needs_a_closed_reference():
    with pytest.raises(TwinError, match=r"start = 'random'.*closed reference"):
        _env(SHORT, start="random")


@pytest.mark.parametrize("normalize", [False, True])
def test_residual_with_zero_action_is_the_mpc_exactly(normalize):
    overrides = {**SHORT, "plant.noise_variance": 1e-5}
    plain = _env(overrides)
    residual = _env(overrides, residual=True, normalize=normalize)
    a = evaluate(plain, MpcPolicy(plain), 2, seed=3)
    ua = [plain.unwrapped.trace.u.copy()]
    b = evaluate(residual, _zero(residual), 2, seed=3)
    ub = [residual.unwrapped.trace.u.copy()]
    assert [e["return"] for e in a] == [e["return"] for e in b]
    assert [e["rms_pos"] for e in a] == [e["rms_pos"] for e in b]
    assert np.array_equal(ua[0], ub[0])


def test_residual_correction_is_bounded_and_added_to_the_mpc():
    env = _env(SHORT, residual=True, residual_fraction=0.25)
    assert env.action_space.high.tolist() == [0.25, 0.5]  # a quarter of (v_max, ω_max)
    obs, _ = env.reset(seed=0)
    inner = env.unwrapped
    assert obs.shape == (6 + 6 * 5 + 2,)
    base = inner._base_action.copy()
    np.testing.assert_allclose(obs[-2:], base, rtol=1e-6)  # the observation carries the MPC's command
    env.step(np.array([9.0, -9.0], dtype=np.float32))  # clipped to the correction's bounds
    u = inner.trace.u[0, 0]
    np.testing.assert_allclose([u[0], u[2]], np.clip(base + np.array([0.25, -0.5]), [-1, -2], [1, 2]), atol=1e-6)
    with pytest.raises(TwinError, match="residual"):
        MpcPolicy(env)(obs)


def test_flow_residual_with_zero_action_is_the_mpc_exactly():
    kwargs = {"scenario": "singulate", "plant": "kinematic", "overrides": {"flow.duration": 4.0}}
    plain = gymnasium.make("twin/Flow-v0", **kwargs)
    residual = gymnasium.make("twin/Flow-v0", residual=True, residual_fraction=0.1, **kwargs)
    a = evaluate(plain, MpcPolicy(plain), 1)[0]
    b = evaluate(residual, _zero(residual), 1)[0]
    assert a["return"] == b["return"] and a["rms_pos"] == b["rms_pos"] and a["delivered"] == b["delivered"] > 0
    assert np.array_equal(plain.unwrapped.trace.u, residual.unwrapped.trace.u)
    slots = residual.unwrapped.slots
    assert residual.observation_space.shape[0] == plain.observation_space.shape[0] + 3 * slots
    np.testing.assert_allclose(residual.action_space.high, np.tile([0.1, 0.1, 0.2], slots), rtol=1e-6)


@pytest.mark.parametrize(
    "options",
    [
        {"normalize": True},
        {"reward_scale": 0.01, "start": "random"},
        {"residual": True},
        {"residual": True, "normalize": True, "randomize": {"parcel.mass": (2.0, 9.0)}},
    ],
)
def test_check_env_passes_with_every_new_option(options):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # Gymnasium's advice on unbounded observations
        check_env(_env(LOOP, **options).unwrapped)


def test_check_env_passes_residual_on_the_surface_and_in_a_flow():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        check_env(
            _env(
                {**LOOP, "faults.pose_delay": 2},
                plant="surface",
                residual=True,
                normalize=True,
                start="random",
                randomize={"parcel.mass": (8.0, 20.0), "parcel.friction": (0.2, 0.5)},
            ).unwrapped,
            skip_render_check=True,  # camera frames need MUJOCO_GL set before MuJoCo loads (test_envs renders)
        )
        flow = gymnasium.make(
            "twin/Flow-v0", plant="kinematic", overrides={"flow.duration": 3.0}, residual=True
        ).unwrapped
        check_env(flow)


def test_twin_evaluate_takes_env_options_and_writes_json(tmp_path, capsys):
    args = ["--plant", "kinematic", "--set", "reference.points=200", "--episodes", "2", "--seed", "10"]
    out = tmp_path / "eval.json"
    options = ["--option", "residual=true", "--option", 'start="random"', "--option", "normalize=true"]
    assert main(["evaluate", "zero", *args, *options, "--out", str(out)]) == 0
    zero = json.loads(out.read_text())
    assert main(["evaluate", "mpc", *args, "--option", 'start="random"', "--out", str(out)]) == 0
    mpc = json.loads(out.read_text())
    assert [e["rms_pos"] for e in zero["episodes"]] == [e["rms_pos"] for e in mpc["episodes"]]
    assert zero["options"]["residual"] == "True" and len(zero["episodes"]) == 2
    capsys.readouterr()
    assert main(["evaluate", "zero", *args, "--option", "bad=1"]) == 2
    assert main(["evaluate", "zero", *args, "--option", "residual_fraction=7"]) == 2
    assert main(["evaluate", "zero", *args, "--option", "plant=surface"]) == 2
    err = capsys.readouterr().err
    assert "bad" in err and "residual_fraction = 7" in err and "--option plant" in err


@pytest.mark.parametrize("example", ["train_ppo", "train_residual"])
def test_the_training_examples_import_and_their_envs_step(example, monkeypatch):
    """Without stable-baselines3 too: the examples import it only to train."""
    monkeypatch.syspath_prepend(str(EXAMPLES))
    module = importlib.import_module(example)
    kwargs = {k: v for k, v in module.ENV.items() if k != "id"}
    env = gymnasium.make(module.ENV["id"], **kwargs)
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    assert env.observation_space.contains(env.step(env.action_space.sample())[0])


@pytest.mark.parametrize("example", ["train_ppo.py", "train_residual.py"])
def test_the_training_examples_run_a_few_hundred_steps(example, tmp_path):
    """Each trains one PPO rollout (4 envs × 512 steps), saves, draws its curve, evaluates via `twin evaluate`."""
    pytest.importorskip("stable_baselines3")
    args = [
        "--steps",
        "300",
        "--check-every",
        "100000",
        "--episodes",
        "1",
        "--out",
        str(tmp_path),
    ]  # checks: first, last
    run = subprocess.run([sys.executable, str(EXAMPLES / example), *args], capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr[-3000:]
    for name in ("model.zip", "curve.json", "curve.png", "table.md"):
        assert (tmp_path / name).stat().st_size > 0
    table = (tmp_path / "table.md").read_text()
    assert "twin evaluate learning:policy" in table and "| 1000 |" in table and "| mean |" in table
    curve = json.loads((tmp_path / "curve.json").read_text())
    assert curve["episodes"] and len(curve["checks"]) >= 2 and curve["checks"][-1]["step"] >= 300


def test_the_shipped_tracking_model_loads_through_twin_evaluate_and_tracks(tmp_path, monkeypatch):
    """examples/models/ppo_tracking.zip (train_ppo.py's, 1 M steps) scored by `twin evaluate learning:policy`."""
    pytest.importorskip("stable_baselines3")
    monkeypatch.syspath_prepend(str(EXAMPLES))
    monkeypatch.setenv("TWIN_MODEL", str(EXAMPLES / "models" / "ppo_tracking.zip"))
    out = tmp_path / "ppo.json"
    args = ["--plant", "kinematic", "--option", "normalize=true", "--option", 'start="random"', "--seed", "1000"]
    assert main(["evaluate", "learning:policy", *args, "--out", str(out)]) == 0
    episode = json.loads(out.read_text())["episodes"][0]
    assert episode["status"] == "ok" and episode["rms_pos"] < 0.010  # the target: ≤ 10 mm
    assert main(["evaluate", "learning:policy", *args, "--option", "residual=true"]) == 2  # other spaces: refused


def test_the_shipped_residual_model_beats_the_mpc_on_the_mismatched_twin(tmp_path, monkeypatch):
    """examples/models/residual_surface.zip (train_residual.py's, 400 k steps) and the MPC on a held-out seed."""
    pytest.importorskip("stable_baselines3")
    monkeypatch.syspath_prepend(str(EXAMPLES))
    monkeypatch.setenv("TWIN_MODEL", str(EXAMPLES / "models" / "residual_surface.zip"))
    import train_residual

    from twin.scenario.toml import toml_literal

    options = [f"--option={k}={toml_literal(v)}" for k, v in train_residual.MISMATCH.items() if k not in RESERVED]
    args = ["--plant", "surface", "--set", "faults.pose_delay=2", *options, "--seed", "1001"]
    scores = {}
    for name, extra in (("learning:policy", ["--option", "residual=true"]), ("mpc", [])):
        out = tmp_path / f"{name.split(':')[0]}.json"
        assert main(["evaluate", name, *args, *extra, "--out", str(out)]) == 0
        scores[name] = json.loads(out.read_text())["episodes"][0]
    assert scores["learning:policy"]["status"] == "ok"  # never leaves the surface
    assert scores["learning:policy"]["rms_pos"] < 0.8 * scores["mpc"]["rms_pos"]  # the target: ≥ 20 % lower
