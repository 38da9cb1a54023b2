"""twin/Flow-v0: the flow section as a Gymnasium environment, checked against `twin run`."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import twin
import twin.envs
from twin.cli import main
from twin.envs import MpcPolicy, evaluate
from twin.outputs.playback import read_recording
from twin.scenario import load_scenario

SHORT = {"flow.duration": 6.0}


def make(plant: str = "kinematic", **kwargs):
    return gymnasium.make("twin/Flow-v0", scenario="singulate", plant=plant, overrides=dict(SHORT), **kwargs)


@pytest.mark.parametrize("plant", ["kinematic", "contact"])
def test_flow_env_passes_gymnasiums_checker(plant):
    env = make(plant)
    check_env(env.unwrapped, skip_render_check=True)
    assert env.observation_space.shape[0] == env.unwrapped.slots * (12 + 3 * 6)


def test_same_seed_same_episode():
    env = make()
    actions = np.random.default_rng(0).uniform(-0.6, 0.6, (40, *env.action_space.shape)).astype(np.float32)
    runs = []
    for _ in range(2):
        obs, _ = env.reset(seed=3)
        observations, rewards = [obs], []
        for a in actions:
            obs, reward, terminated, truncated, _ = env.step(a)
            observations.append(obs)
            rewards.append(reward)
            if terminated or truncated:
                break
        runs.append((np.array(observations), np.array(rewards)))
    np.testing.assert_array_equal(runs[0][0], runs[1][0])
    np.testing.assert_array_equal(runs[0][1], runs[1][1])
    env.reset(seed=4)
    assert (
        env.unwrapped.setup.flow.arrivals
        != twin.setup.prepare(load_scenario("singulate", ["flow.duration=6", "seed=3"])).flow.arrivals
    )


@pytest.mark.parametrize("plant", ["kinematic", "contact"])
def test_mpc_through_the_env_reproduces_twin_run(plant):
    """The same episode core: the same parcels, exits and tracking (contact: looking ahead along the MPC's horizons)."""
    env = make(plant=plant)
    episode = evaluate(env, MpcPolicy(env), 1, seed=0)[0]
    slots = env.unwrapped.slots
    run = twin.run(load_scenario("singulate", [f"plant.kind='{plant}'", "flow.duration=6", f"flow.pool={slots}"]))
    for key in ("rms_pos", "max_pos", "gap_error_rms", "min_clearance", *(["slip_rms"] if plant == "contact" else [])):
        # float32 actions round the commands by ~1e-8 m/s: errors of micrometres differ by nanometres
        assert episode[key] == pytest.approx(run.metrics[key], rel=1e-6, abs=1e-8), key
    assert episode["status"] == "ok" and episode["delivered"] == run.metrics["delivered"] == run.metrics["arrived"]
    assert episode["rms_pos"] == pytest.approx(run.metrics["rms_pos"], abs=1e-9)  # float32 actions
    exits_env = [r.exit_t for r in env.unwrapped.task.log.records]
    exits_run = [r.exit_t for r in run.flow.records]
    np.testing.assert_allclose(exits_env, exits_run, atol=1e-6)
    assert episode["return"] == pytest.approx(run.metrics["delivered"], abs=1e-3)  # 1 per parcel, gaps exact


def test_reward_counts_deliveries_and_collisions():
    env = make()
    obs, _ = env.reset(seed=0)
    mask = obs.reshape(env.unwrapped.slots, -1)[:, 0]
    assert mask.sum() == 0  # nobody has arrived at t = 0
    total = {"delivered": 0.0, "collision": 0.0}
    done = False
    while not done:  # standing still: parcels pile up at the infeed and never leave
        obs, _, terminated, truncated, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
        for key in total:
            total[key] += info["reward_terms"][key]
        done = terminated or truncated
    metrics = info["flow_metrics"]
    assert total["delivered"] == metrics["delivered"] == 0
    assert total["collision"] == -10.0 * metrics["collisions"]
    assert truncated and metrics["left_on_surface"] + metrics["left_waiting"] == metrics["arrived"]


def test_vector_envs_step_in_sync():
    envs = gymnasium.make_vec(
        "twin/Flow-v0", num_envs=2, vectorization_mode="sync", scenario="singulate", plant="kinematic", overrides=SHORT
    )
    obs, _ = envs.reset(seed=0)
    assert obs.shape == (2, *envs.single_observation_space.shape)
    obs, reward, *_ = envs.step(np.zeros((2, *envs.single_action_space.shape), dtype=np.float32))
    assert reward.shape == (2,)
    envs.close()


def test_episodes_are_recorded(tmp_path):
    env = make(record=tmp_path / "rec")
    evaluate(env, MpcPolicy(env), 1, seed=0)
    files = list((tmp_path / "rec").glob("episode-0-*.rrd"))
    assert len(files) == 1
    rec = read_recording(files[0])
    assert "/world/parcels" in rec.entities and rec.metrics["delivered"] >= 1


def test_evaluate_cli_scores_the_mpc_on_flow(capsys):
    code = main(["evaluate", "mpc", "--env", "twin/Flow-v0", "--plant", "kinematic", "--set", "flow.duration=4"])
    assert code == 0
    out = capsys.readouterr().out
    assert "mean return" in out and "delivered" in out


def test_flow_env_refuses_a_scenario_without_a_flow():
    with pytest.raises(twin.TwinError, match="has no \\[flow\\]"):
        gymnasium.make("twin/Flow-v0", scenario="conveyor")
    with pytest.raises(twin.TwinError, match="is a parcel flow"):
        gymnasium.make("twin/Tracking-v0", scenario="singulate")
    with pytest.raises(twin.TwinError, match=r"^collision"):
        gymnasium.make("twin/Flow-v0", collision="x")


def test_evaluate_takes_the_scenario_named_and_each_envs_own_default(capsys):
    assert main(["evaluate", "mpc", "conveyor", "--env", "twin/Flow-v0"]) == 2  # named: not replaced
    assert "has no [flow]" in capsys.readouterr().err
