"""twin/Tracking-v0: the Gymnasium contract, seeding, the MPC through the env, vectorisation, `twin evaluate`."""

import os
import subprocess
import sys
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import twin
import twin.envs  # registers the environments
from twin.cli import main
from twin.envs import MpcPolicy, evaluate

SHORT = {"reference.points": 60, "reference.laps": 0.15}  # 3 s of the default path, at its speed


def _env(overrides=None, **kwargs):
    return gymnasium.make("twin/Tracking-v0", scenario="conveyor", overrides=overrides or SHORT, **kwargs)


def test_check_env_passes_on_the_kinematic_plant():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # Gymnasium's advice on unbounded observations and physical action units
        check_env(_env(plant="kinematic").unwrapped)


def test_check_env_and_rendering_on_the_contact_plant(tmp_path):
    """In a subprocess: the camera needs MUJOCO_GL chosen before MuJoCo is imported."""
    code = (
        "import warnings, gymnasium, twin.envs\n"
        "from gymnasium.utils.env_checker import check_env\n"
        "warnings.simplefilter('ignore')\n"
        f"env = gymnasium.make('twin/Tracking-v0', overrides={SHORT!r}, plant='contact')\n"
        "check_env(env.unwrapped)\n"
        f"env = gymnasium.make('twin/Tracking-v0', overrides={SHORT!r}, render_mode='rgb_array')\n"
        "env.reset(seed=0); env.step(env.action_space.sample() * 0)\n"
        "frame = env.render(); print(frame.shape, frame.dtype, int(frame.std() > 5))\n"
    )
    gl = {**os.environ, "MUJOCO_GL": "egl"}
    out = subprocess.run([sys.executable, "-c", code], env=gl, capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert out.stdout.split("\n")[-2] == "(480, 640, 3) uint8 1"


@pytest.mark.parametrize("plant", ["kinematic", "contact"])
def test_same_seed_same_episode(plant):
    env = _env(plant=plant, overrides={**SHORT, "plant.noise_variance": 0.0011, "faults.pose_noise": [0.001, 0, 0]})
    actions = np.random.default_rng(3).uniform(-0.3, 0.3, size=(20, 2)).astype(np.float32)
    runs = []
    for _ in range(2):
        obs, _ = env.reset(seed=7)
        seen = [obs]
        rewards = []
        for a in actions:
            obs, r, *_ = env.step(a)
            seen.append(obs)
            rewards.append(r)
        runs.append((np.array(seen), np.array(rewards)))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    env.reset(seed=8)
    if plant == "kinematic":  # the plant's noise is seeded per episode
        env.step(actions[0])
        assert not np.array_equal(env.step(actions[1])[0], runs[0][0][2])


@pytest.mark.parametrize("plant", ["kinematic", "contact"])
def test_mpc_through_the_env_reproduces_twin_run(plant):
    """Both go through the episode core; on the contact plant the rollers look ahead along the MPC's horizon."""
    scenario = twin.load_scenario("conveyor", {**SHORT, "plant.kind": plant})
    env = gymnasium.make("twin/Tracking-v0", scenario=scenario)
    episode = evaluate(env, MpcPolicy(env), 1, seed=scenario.seed)[0]
    ref = twin.run(scenario).metrics
    assert episode["steps"] == ref["steps"] == 60
    assert ("slip_rms" in episode) is ("slip_rms" in ref) is (plant == "contact")
    for key in ("rms_pos", "max_pos", "rms_theta", "norm_v", "norm_omega", "slip_rms"):
        if key in ref:
            assert episode[key] == pytest.approx(ref[key], rel=1e-6, abs=1e-12), key


def test_observation_is_the_error_twist_and_reference_ahead_in_the_parcel_frame():
    env = gymnasium.make("twin/Tracking-v0", overrides={**SHORT, "plant.kind": "kinematic"})
    obs, _ = env.reset(seed=0)
    h = env.unwrapped.horizon
    assert obs.shape == (6 + 6 * h,) and np.allclose(obs[:6], 0.0)  # on the reference, at rest
    ref = env.unwrapped.reference
    first = ref.states[1]  # the next reference pose, seen from the start pose
    c, s = np.cos(ref.states[0, 2]), np.sin(ref.states[0, 2])
    d = first[:2] - ref.states[0, :2]
    expected = [c * d[0] + s * d[1], -s * d[0] + c * d[1], first[2] - ref.states[0, 2]]
    np.testing.assert_allclose(obs[6:9], expected, atol=1e-6)
    np.testing.assert_allclose(obs[6 + 3 * h : 6 + 3 * h + 3], ref.twist[0], atol=1e-6)
    _, reward, _, _, info = env.step(np.array([0.0, 0.0], dtype=np.float32))
    assert reward == pytest.approx(sum(info["reward_terms"].values())) and reward < 0.0  # standing still falls behind


def test_holonomic_actions_and_termination_off_the_surface():
    env = gymnasium.make("twin/Tracking-v0", scenario="lane_change", plant="kinematic")
    assert env.action_space.shape == (3,)
    env.reset(seed=0)
    done, steps, info = False, 0, {}
    while not done:
        _, _, terminated, truncated, info = env.step(np.array([0.0, 1.0, 0.0], dtype=np.float32))  # sideways, fast
        done, steps = terminated or truncated, steps + 1
    assert terminated and info["status"] == "plant_fault" and steps < 50 and "left the surface" in info["status_detail"]


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_make_vec_runs_two_envs(mode):
    envs = gymnasium.make_vec(
        "twin/Tracking-v0", num_envs=2, vectorization_mode=mode, overrides={**SHORT, "plant.kind": "kinematic"}
    )
    obs, _ = envs.reset(seed=[1, 2])
    assert obs.shape == (2, envs.single_observation_space.shape[0])
    for _ in range(5):
        obs, rewards, terminated, _, _ = envs.step(np.zeros((2, 2), dtype=np.float32))
    assert rewards.shape == (2,) and not terminated.any()
    envs.close()


def test_twin_evaluate_prints_the_mean_return(capsys, tmp_path):
    args = ["--plant", "kinematic", "--set", "reference.points=60", "--set", "reference.laps=0.15"]
    assert main(["evaluate", "mpc", "--env", "twin/Tracking-v0", "--episodes", "2", *args]) == 0
    out = capsys.readouterr()
    assert "mean return" in out.out + out.err and "RMS position" in out.out + out.err
    assert main(["evaluate", "zero", "--episodes", "1", *args]) == 0
    assert main(["evaluate", "nosuch:thing", *args]) == 2
    assert main(["evaluate", "mpc", "--env", "CartPole-v1", *args]) == 2
    assert main(["evaluate", "mpc", "--episodes", "0", *args]) == 2


def test_an_episode_can_be_recorded_and_inspected(tmp_path, capsys):
    from twin.outputs.playback import read_recording

    env = gymnasium.make("twin/Tracking-v0", overrides={**SHORT, "plant.kind": "kinematic"}, record=tmp_path)
    evaluate(env, MpcPolicy(env), 1)
    (path,) = tmp_path.glob("episode-0-*-0000.rrd")
    recording = read_recording(path)
    assert recording.scenario["name"] == "conveyor" and recording.metrics["steps"] == 60
    assert main(["inspect", str(path)]) == 0  # opens like a `twin run` recording


def test_leaving_the_surface_never_pays():
    """The tracking cost saturates and termination costs the cap for every step left: staying beats leaving."""
    env = gymnasium.make("twin/Tracking-v0", overrides={**SHORT, "plant.kind": "kinematic"})

    def total(action):
        env.reset(seed=0)
        ret, done = 0.0, False
        while not done:
            _, r, terminated, truncated, _ = env.step(np.array(action, dtype=np.float32))
            ret, done = ret + r, terminated or truncated
        return ret, terminated

    leave, left = total([1.0, 0.0])
    stay, stayed_off = total([0.0, 0.0])
    assert left and not stayed_off and leave < stay


def test_an_ended_episode_and_bad_actions_are_refused():
    env = gymnasium.make("twin/Tracking-v0", overrides={**SHORT, "plant.kind": "kinematic"}).unwrapped
    env.reset(seed=0)
    with pytest.raises(twin.TwinError, match="2 finite numbers"):
        env.step(np.array([np.nan, 0.0]))
    with pytest.raises(twin.TwinError, match="2 finite numbers"):
        env.step(np.zeros(3))
    done, obs = False, None
    while not done:
        before = obs
        obs, _, terminated, truncated, _ = env.step(np.zeros(2, dtype=np.float32))
        done = terminated or truncated
    assert not np.array_equal(obs, before)  # the last observation is the state reached, not the one before
    with pytest.raises(twin.TwinError, match="call reset"):
        env.step(np.zeros(2, dtype=np.float32))


def test_mpc_policy_uses_the_parcels_friction_limits():
    scenario = twin.load_scenario("start_from_rest", {"plant.kind": "kinematic"})
    env = gymnasium.make("twin/Tracking-v0", scenario=scenario)
    episode = evaluate(env, MpcPolicy(env), 1, seed=scenario.seed)[0]
    assert episode["rms_pos"] == pytest.approx(twin.run(scenario).metrics["rms_pos"], rel=1e-6)


def test_a_path_larger_than_the_grid_runs_on_the_kinematic_plant_like_twin_run():
    scenario = twin.load_scenario("paper", {"reference.points": 40})
    env = gymnasium.make("twin/Tracking-v0", scenario=scenario)
    episode = evaluate(env, MpcPolicy(env), 1, seed=scenario.seed)[0]
    assert episode["steps"] == 40 and episode["status"] == "ok"


def test_twin_evaluate_refuses_a_failing_policy_in_one_line(tmp_path, monkeypatch, capsys):
    (tmp_path / "mypolicies.py").write_text(
        "def raises(env):\n    raise RuntimeError('no model here')\n"
        "def wrong_shape(env):\n    return lambda obs: [0.0, 0.0, 0.0, 0.0]\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    args = ["--plant", "kinematic", "--set", "reference.points=60", "--set", "reference.laps=0.15"]
    assert main(["evaluate", "mypolicies:raises", *args]) == 2
    assert "building it failed (RuntimeError: no model here)" in capsys.readouterr().err
    assert main(["evaluate", "mypolicies:wrong_shape", *args]) == 2
    assert main(["evaluate", "mpc", "--seed", "-1", *args]) == 2


@pytest.mark.parametrize("failure", ["rerun", "full disk"])
def test_a_failing_episode_recording_is_a_warning_never_a_crash_or_a_hang(tmp_path, monkeypatch, failure):
    import shutil

    import twin.outputs

    if failure == "rerun":

        def broken(result, path, *, recording_id=None):
            raise RuntimeError("rerun could not encode the recording")

        monkeypatch.setattr(twin.outputs, "write_recording", broken)
    else:
        usage = shutil.disk_usage(tmp_path)
        monkeypatch.setattr(shutil, "disk_usage", lambda _path: usage._replace(free=1000))
    env = gymnasium.make("twin/Tracking-v0", overrides={**SHORT, "plant.kind": "kinematic"}, record=tmp_path)
    with pytest.warns(twin.TwinWarning, match="record: .*episode-.*rrd"):
        episode = evaluate(env, MpcPolicy(env), 1)[0]
    assert episode["status"] == "ok" and episode["steps"] == 60
    assert not list(tmp_path.glob("*.rrd"))


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"effort": "big"}, "effort = 'big': allowed: a number ≥ 0"),
        ({"cost_cap": True}, "cost_cap = True: allowed: a number > 0"),
        ({"tolerance": "3mm"}, "tolerance = '3mm'"),
        ({"tolerance": (0.003, "a")}, "tolerance = "),
        ({"overrides": ["plant.kind=kinematic", 3]}, "overrides = "),
        ({"scenario": 3}, "scenario = 3: allowed"),
        ({"plant": 1}, "plant = 1: allowed"),
        ({"record": 5}, "record = 5: allowed"),
        ({"plant_factory": "fake"}, "plant_factory = 'fake'"),
    ],
)
def test_env_arguments_of_the_wrong_type_are_refused_in_one_line(kwargs, message):
    with pytest.raises(twin.TwinError, match=message.replace("(", r"\(")):
        gymnasium.make("twin/Tracking-v0", **{"overrides": SHORT, **kwargs})


@pytest.mark.parametrize("env_id", ["twin/Tracking-v0", "twin/Flow-v0"])
def test_a_non_numeric_action_is_refused_in_one_line(env_id):
    scenario = "conveyor" if env_id == "twin/Tracking-v0" else "singulate"
    env = gymnasium.make(env_id, scenario=scenario, plant="kinematic")
    env.reset(seed=0)
    with pytest.raises(twin.TwinError, match="action 'fast': allowed"):
        env.step("fast")


def test_proposed_horizons_are_checked_in_one_line():
    env = _env(plant="kinematic")
    env.reset(seed=0)
    horizon = env.unwrapped.core.horizon
    env.unwrapped.propose([np.zeros((horizon + 1, 3))])  # one slot, (H+1, 3): taken
    for bad in ([np.zeros((horizon, 3))], [], [np.full((horizon + 1, 3), np.nan)], "horizons"):
        with pytest.raises(twin.TwinError, match="propose"):
            env.unwrapped.propose(bad)
