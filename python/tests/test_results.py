"""Shapes, types and units of every result array, and the files results write."""

import numpy as np
import pytest

import rubdyn
from conftest import BLADE_OUT, EXAMPLES, PLOWING, cli_speeds


@pytest.fixture(scope="module")
def blade_out():
    return rubdyn.run(rubdyn.load_study(str(BLADE_OUT)))


def test_transient_arrays(blade_out):
    r = blade_out
    n = len(r.time)
    assert n == 10001  # 1 s at 2e-5 s, every 5th step, plus t = 0
    assert r.time.shape == r.speed.shape == r.rpm.shape == r.angle.shape == (n,)
    assert r.time[0] == 0.0 and r.time[-1] == pytest.approx(1.0)
    assert r.rpm[0] == pytest.approx(6000.0) and r.rpm[-1] == pytest.approx(0.0, abs=1e-9)
    assert r.speed[0] == pytest.approx(6000.0 * np.pi / 30.0)
    assert r.probes == [1, 3]
    for node in r.probes:
        assert r.probe(node).shape == (n, 6) and r.probe(node).dtype == np.float64
        assert r.probe_velocity(node).shape == (n, 6)
    assert list(r.supports) == ["clamp"]  # the model's [[support]] name
    assert r.supports["clamp"].shape == (n, 6)
    assert r.all_dofs is None
    assert r.interactions == {}
    assert r.summary["units"] == {"system": "in-lbf-s", "length": "in", "force": "lbf",
                                  "moment": "lbf*in", "time": "s", "speed": "rpm"}
    clamp = r.summary["supports"][0]
    assert clamp["name"] == "clamp" and clamp["node"] == 6
    radial = np.hypot(r.supports["clamp"][:, 0], r.supports["clamp"][:, 1])
    assert clamp["max_radial_force"] == radial.max()
    assert clamp["time_of_max_radial_force_s"] == r.time[radial.argmax()]
    moment = np.hypot(r.supports["clamp"][:, 3], r.supports["clamp"][:, 4])
    assert clamp["max_bending_moment"] == moment.max() > 0
    assert r.metrics["max_radial_displacement"] == pytest.approx(6.2674, abs=5e-5)
    assert r.stats["steps"] == 50000
    assert r.final_q.shape == (36,)


def test_interaction_arrays():
    study = rubdyn.load_study(str(PLOWING))
    study["transient.duration"] = 0.02
    study.record_all_dofs = True
    r = rubdyn.run(study)
    n = len(r.time)
    fan = r.interactions["fan"]
    assert fan.kind == "bladed_disk" and fan.contact_points == 16
    assert fan.load.shape == (n, 6)
    assert fan.contacts.shape == fan.max_penetration.shape == fan.work.shape == (n,)
    assert fan.contacts.dtype.kind == "i"
    assert fan.gyroscopic_moment.shape == (n, 2)
    assert fan.clearance.shape[1] == 2
    assert np.allclose(np.hypot(fan.clearance[:, 0], fan.clearance[:, 1]), 0.2)  # 0.2 in
    assert r.all_dofs.shape == (n, 36)
    assert np.array_equal(r.all_dofs[:, 0:6], r.probe(1))


def test_linear_analysis_arrays(rotor):
    m = rubdyn.modes(rotor, rpm=3000, count=6)
    assert len(m) == len(m.modes) == 6
    assert m.natural_frequencies_hz.shape == (6,)
    assert np.all(np.diff(m.natural_frequencies_hz) >= 0)
    assert m.modes[0].shape.shape == (36,) and m.modes[0].shape.dtype == np.complex128
    assert m.shape_at(0, 1).shape == (6,)
    assert m.rpm == pytest.approx(3000.0)

    speeds = cli_speeds(0.0, 10000.0, 11)
    c = rubdyn.campbell(rotor, rpm=speeds, modes=4)
    assert c.rpm.shape == (11,) and c.rad_s[-1] == pytest.approx(10000 * np.pi / 30)
    # The 4th mode at rest is half of the 2nd bending pair: its partner is tracked too.
    assert c.damped_frequencies_hz.shape == c.tracking_mac.shape == (11, 5)
    assert len(c.labels) == len(c.whirl) == 5

    u = rubdyn.unbalance_response(rotor, [dict(node=1, amount=0.2)], rpm=speeds, probes=[1, 3])
    assert u.amplitude(1).shape == (11, 6) and u.amplitude(1).dtype == np.complex128
    orbit = u.orbit(3)
    assert orbit["major_semi_axis"].shape == (11,)
    rpm, peak = u.peak(1)
    assert 2000 <= rpm <= 4000 and peak > 0
    assert u.supports == ["clamp"]
    load = u.support_load("clamp")
    assert load.shape == (11, 6) and load.dtype == np.complex128
    # Below the first critical the clamp carries more than the unbalance force U Ω² (the disk
    # swings out in phase with it) and, undamped, in phase with it.
    w = 1000.0 * np.pi / 30.0
    assert abs(load[1, 0]) > 0.2 * w * w and abs(np.angle(load[1, 0])) < 1e-6
    assert u.supports_csv().splitlines()[2].startswith("1000,")  # after the header and 0 rpm

    s = rubdyn.static(rotor, gravity=True)
    assert s.displacement.shape == (6, 6)
    tip = s.displacement[0]  # node 1, the overhung disk, sags along -y
    assert tip[1] < 0
    assert s.q.shape == (36,)


def test_written_files(blade_out, tmp_path):
    blade_out.to_hdf5(str(tmp_path / "run.h5"))
    assert (tmp_path / "run.h5").read_bytes()[:8] == b"\x89HDF\r\n\x1a\n"
    blade_out.write(str(tmp_path / "all"))
    for name in ("summary.json", "probes.csv", "supports.csv", "transient.h5"):
        assert (tmp_path / "all" / name).stat().st_size > 0


def test_frequency_response_of_the_reference_rotor(rotor):
    """A unit x force at the disk, at rest: the receptance at 0.01 Hz is the static compliance
    (within 1e-6: (ω/ω_n)² ≈ 4e-8), and the response peaks at the first bending frequency."""
    fr = rubdyn.frequency_response(rotor, [(1, "ux", 1.0)], np.linspace(0.01, 100, 2001))
    assert fr.amplitude(1).shape == (2001, 6) and fr.frequencies_hz[0] == pytest.approx(0.01)
    static = rubdyn.static(rotor, loads=[(1, "ux", 1.0)]).displacement[0, 0]
    assert fr.amplitude(1)[0, 0].real == pytest.approx(static, rel=1e-6)
    first = rubdyn.modes(rotor, rpm=0).modes[0].natural_frequency_hz
    peak = fr.frequencies_hz[np.argmax(np.abs(fr.amplitude(1)[:, 0]))]
    assert peak == pytest.approx(first, abs=0.05)  # the 0.05 Hz grid
    assert len(fr.plot(1).axes) == 2
    with pytest.raises(rubdyn.InputError, match="'forces'"):
        rubdyn.frequency_response(rotor, [], [1.0])
    # The command line's table: frequency, then amplitude, phase, real and imaginary parts.
    table = fr.csv([(1, "ux"), (1, "ry")]).splitlines()
    assert table[0].startswith("frequency_hz,frequency_rad_s,n1_ux_amplitude_in,n1_ux_phase_deg,")
    assert ",n1_ry_amplitude_rad," in table[0] and len(table) == 2002
    assert float(table[1].split(",")[4]) == pytest.approx(static, rel=1e-6)
    with pytest.raises(rubdyn.InputError, match="'responses'"):
        fr.csv([])


def test_a_free_spin_and_a_released_blade_from_a_dictionary(blade_out):
    # The study file's keys in a dictionary: a free speed, its torques and a blade release.
    model = rubdyn.load_model(str(EXAMPLES / "reference_rotor" / "rotor_free_torsion.toml"))
    study = rubdyn.study_from_dict(model, {
        "title": "free spin from Python",
        "damping": {"model": "structural", "g": 0.02},
        "speed": {"profile": "free", "rpm": 6000.0,
                  "torque": {"drag": [200.0, 0.0, 0.0]}},
        "blade_release": [{"node": 1, "time": 0.005, "mass": 0.028571, "radius": 7.0}],
        "transient": {"duration": 0.02, "time_step": 2e-5},
        "output": {"probes": [1]},
    })
    r = rubdyn.run(study)
    assert r.completed, r.message
    n = len(r.time)
    assert [t for t, _ in r.events] == [pytest.approx(0.005)]
    assert "released from the disk at node 1" in r.events[0][1]
    spin = r.spin
    assert spin["acceleration"].shape == (n,)
    assert set(spin["torque"]) == {"interactions", "unbalance", "drag", "versus_speed",
                                   "versus_time", "total"}
    assert spin["torque"]["drag"][0] == pytest.approx(-200.0)
    assert r.rpm[-1] < 6000.0
    budget = spin["energy"]
    assert budget["released"][-1] > 0  # the blade carried its share away
    assert np.abs(budget["residual"]).max() < 1e-9 * budget["spin_kinetic"][0]
    assert r.summary["events"][0]["time_s"] == pytest.approx(0.005)
    # A prescribed speed has no spin history.
    assert blade_out.spin is None and blade_out.events == []


def test_the_free_speed_and_blade_release_helpers_build_the_same_study():
    model = rubdyn.load_model(str(EXAMPLES / "reference_rotor" / "rotor_free_torsion.toml"))
    common = dict(damping={"model": "structural", "g": 0.02},
                  transient=rubdyn.transient(0.01, 2e-5), output={"probes": [1]})
    helpers = rubdyn.study(model, speed=rubdyn.free_speed(rpm=6000.0, drag=[200.0, 0.0, 0.01]),
                           blade_releases=[rubdyn.blade_release(1, 0.002, 0.028571, 7.0)],
                           **common)
    dictionary = rubdyn.study_from_dict(model, {
        "speed": {"profile": "free", "rpm": 6000.0, "torque": {"drag": [200.0, 0.0, 0.01]}},
        "blade_release": [{"node": 1, "time": 0.002, "mass": 0.028571, "radius": 7.0}],
        "damping": common["damping"], "transient": common["transient"],
        "output": common["output"]})
    a, b = rubdyn.run(helpers), rubdyn.run(dictionary)
    assert a.completed and b.completed
    assert np.array_equal(a.speed, b.speed) and len(a.events) == 1
    assert helpers["speed.torque.drag[3]"] == 0.01
    assert helpers["blade_release.mass"] == pytest.approx(0.028571)
    # Keys left at None are left out, as for every helper: no empty torque table.
    assert rubdyn.free_speed(rpm=100.0) == {"profile": "free", "rpm": 100.0}


def test_section_forces_of_the_static_deflection_and_the_unbalance_response(rotor):
    s = rubdyn.static(rotor, gravity=True).section_forces()
    assert s["resultants"].shape == (5, 2, 6)
    # The clamp (node 6, z = 0) carries the rotor's weight, downward: m g = 0.653304 × 386.088.
    first = list(s["start_node"]).index(6)
    assert s["z_start"][first] == 0.0
    # rel 1e-5: the mass is rubdyn check's, printed to 6 digits.
    assert s["resultants"][first, 0, 1] == pytest.approx(-0.653304 * 386.088, rel=1e-5)
    assert rubdyn.static(rotor, gravity=True).section_forces_csv().startswith("element,node,z_in")
    u = rubdyn.unbalance_response(rotor, [rubdyn.unbalance(1, 0.2)], rpm=[1000.0, 2000.0])
    per_speed = u.section_forces()
    assert len(per_speed) == 2
    assert per_speed[0]["resultants"].dtype == np.complex128
    # The shear at the clamp grows with the speed (the unbalance force U Ω² and the response).
    clamp = list(per_speed[0]["start_node"]).index(6)
    assert abs(per_speed[1]["resultants"][clamp, 0, 0]) > abs(per_speed[0]["resultants"][clamp, 0, 0])
    assert u.section_forces_csv().startswith("speed_rpm,speed_rad_s,element,node,z_in,side,")
