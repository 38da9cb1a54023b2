"""Contact plant: uniform and rotating fields, kinematic vs contact tracking, two parcels, meshes."""

import numpy as np
import pytest

from twin import run
from twin.plant.contact import ContactPlant
from twin.scenario import load_scenario
from twin.setup import prepare


def _drive(plant: ContactPlant, u: np.ndarray, steps: int, twist: np.ndarray) -> np.ndarray:
    """Hold command u; the lookahead is the pose advanced by `twist` (dx, dy, dθ per step)."""
    poses = [plant.observe()[0]]
    for _ in range(steps):
        pose = poses[-1]
        plant.expect([pose + np.arange(6)[:, None] * twist])
        plant.step(u)
        poses.append(plant.observe()[0])
    assert plant.outcome.ok
    return np.array(poses)


@pytest.mark.parametrize("shape", ["capsule", "cylinder"])
def test_uniform_field_moves_the_parcel_at_the_commanded_velocity(shape):
    heading, speed = np.radians(30.0), 0.5
    plant = ContactPlant(
        prepare(load_scenario("conveyor", [f"conveyor.roller_shape={shape}"])), np.array([[-0.5, -0.3, heading]])
    )
    step = 0.05 * speed * np.array([np.cos(heading), np.sin(heading), 0.0])
    poses = _drive(plant, np.array([[speed, 0.0, 0.0]]), 40, step)
    moved = poses[-1] - poses[10]  # settled after 0.5 s; measured over 1.5 s
    assert np.hypot(*moved[:2]) / 1.5 == pytest.approx(speed, rel=0.02)
    assert np.degrees(np.arctan2(moved[1], moved[0])) == pytest.approx(30.0, abs=1.0)


def test_rotation_field_turns_the_parcel_at_the_commanded_rate():
    plant = ContactPlant(prepare(load_scenario("conveyor")), np.array([[0.0, 0.0, 0.3]]))
    poses = _drive(plant, np.array([[0.0, 0.0, 1.0]]), 40, np.array([0.0, 0.0, 0.05]))
    rate = (np.unwrap(poses[:, 2])[-1] - np.unwrap(poses[:, 2])[10]) / 1.5
    assert rate == pytest.approx(1.0, rel=0.02)
    assert np.hypot(*poses[-1, :2]) < 1e-3  # turning in place


# measured on `conveyor` (2026-12): RMS position error kinematic 0.0102 m (LMPC) / 0.0141 m (NMPC),
# contact 0.0072 m / 0.0067 m; slip RMS 0.010 / 0.009 m/s. The contact plant can beat the Euler model:
# it integrates each held (v, ω) along the exact arc, which the tangent heading reference matches.
@pytest.mark.parametrize("kind", ["lmpc", "nmpc"])
def test_contact_tracks_like_the_kinematic_model(kind):
    kin = run(load_scenario("conveyor", [f"controller.kind={kind}", "plant.kind=kinematic"])).metrics
    con = run(load_scenario("conveyor", [f"controller.kind={kind}"])).metrics
    assert con["status"] == "ok" and con["steps"] == kin["steps"] == 400
    assert con["rms_pos"] < 1.5 * kin["rms_pos"]
    assert con["rms_pos"] < 0.015 and con["max_pos"] < 0.03
    assert con["slip_rms"] < 0.02 and con["tilt_max_deg"] < 2.0
    assert con["roller_speed_error_rms"] < 0.005
    assert con["rtf"] > 0 and con["physics_steps"] == 400 * 25


def test_two_parcels_both_track_without_sharing_rollers(monkeypatch):
    import twin.conveyor.allocation as contact

    seen = []
    original = contact.drive_set

    def spy(layout, shapes, poses, *args, **kwargs):
        ds = original(layout, shapes, poses, *args, **kwargs)
        seen.append((ds, poses.copy(), layout, shapes))
        return ds

    monkeypatch.setattr(contact, "drive_set", spy)
    m = run(load_scenario("two_parcels")).metrics
    assert m["status"] == "ok" and len(m["parcels"]) == 2
    for parcel in m["parcels"]:
        assert parcel["rms_pos"] < 0.01
    from twin.conveyor.allocation import inside

    for ds, poses, layout, shapes in seen:
        assert len(np.unique(ds.cells)) == len(ds.cells)
        assert set(ds.owner) == {0, 1}
        for j in (0, 1):
            mine = ds.cells[ds.owner == j]
            assert not inside(layout.centers[mine], poses[1 - j], shapes[1 - j], 0.0).any()


def test_mesh_parcel_mass_properties_and_motion():

    from twin.scenario import builtin_dir

    mesh = builtin_dir() / "parcel_drum.stl"
    scenario = load_scenario("conveyor", [f"parcel.mesh={mesh}", "parcel.mass=3.0"])
    plant = ContactPlant(prepare(scenario), np.array([[0.0, 0.0, 0.0]]))
    shape = plant.shapes[0]
    assert shape.vertices is not None
    assert shape.radius == pytest.approx(0.1, rel=1e-6)
    body = plant.model.body("parcel0")
    assert body.mass[0] == pytest.approx(3.0)
    # solid cylinder: I_zz = m r² / 2 and I_xx = m (3r² + h²) / 12 (the 24-gon is a little smaller);
    # MuJoCo stores principal moments, so compare them sorted
    expected = sorted([3.0 * (3 * 0.1**2 + 0.12**2) / 12] * 2 + [0.5 * 3.0 * 0.1**2])
    np.testing.assert_allclose(sorted(body.inertia), expected, rtol=0.03)
    poses = _drive(plant, np.array([[0.3, 0.0, 0.0]]), 20, np.array([0.015, 0.0, 0.0]))
    assert (poses[-1, 0] - poses[5, 0]) / 0.75 == pytest.approx(0.3, rel=0.03)


@pytest.mark.parametrize(
    ("overrides", "start", "command", "status"),
    [
        ([], (0.7, 0.0, 0.0), (0.5, 0.0, 0.0), "parcel 0 left the surface at (1.0"),
        (["parcel.size=[0.12,0.12,0.6]", "parcel.mass=2"], (0.0, 0.0, 0.0), (1.0, 0.0, 0.0), "parcel 0 tipped over"),
    ],
)
def test_physics_faults_stop_the_plant_with_a_clear_status(overrides, start, command, status):
    plant = ContactPlant(prepare(load_scenario("conveyor", overrides)), np.array([start]))
    for _ in range(40):
        plant.step(np.array([command]))
        if not plant.outcome.ok:
            break
    assert plant.outcome.status == "plant_fault" and plant.outcome.detail.startswith(status)
