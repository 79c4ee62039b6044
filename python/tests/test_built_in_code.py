"""A model and a study built in code are the ones the same file describes: the same assembled
matrices and, run, the same histories bit for bit (the readers read both)."""

import numpy as np
import pytest

import rubdyn
from conftest import BLADE_OUT, PLOWING, reference_rotor_in_code


def test_model_built_in_code_equals_the_file(rotor):
    built = reference_rotor_in_code()
    assert built.name == rotor.name
    assert built.units == rotor.units == "in-lbf-s"
    assert list(built.node_ids) == list(rotor.node_ids)
    a, b = built.matrices(), rotor.matrices()
    for name in ("M", "K", "C", "G", "Kst"):
        assert np.array_equal(a[name], b[name]), name


def test_blade_out_study_built_in_code_runs_as_the_file():
    model = reference_rotor_in_code()
    study = rubdyn.study(
        model,
        title="reference rotor: blade loss at 6000 rpm, spin-down to 0 in 1 s",
        damping=dict(model="structural", g=0.02),
        speed=rubdyn.spin_down(6000.0, start=0.0, stop=1.0),
        unbalances=[rubdyn.unbalance(1, 0.2, phase_deg=0.0, onset=0.0)],
        transient=rubdyn.transient(1.0, 2.0e-5, scheme="newmark"),
        output=dict(probes=[1, 3], every=5, displacement_limit=50.0))
    from_file = rubdyn.load_study(str(BLADE_OUT))
    a, b = rubdyn.run(study), rubdyn.run(from_file)
    assert a.status == b.status == "completed"
    assert np.array_equal(a.time, b.time)
    for node in (1, 3):
        assert np.array_equal(a.probe(node), b.probe(node))
    assert a.supports.keys() == b.supports.keys()
    for name in a.supports:
        assert np.array_equal(a.supports[name], b.supports[name])


def test_plowing_study_built_in_code_runs_as_the_file():
    """The paper's Fig. 11 base case (16 plowing blades), shortened to 0.05 s."""
    model = reference_rotor_in_code()
    study = rubdyn.study(
        model,
        damping=dict(model="structural", g=0.05),
        speed=rubdyn.constant_speed(9000.0),
        unbalances=[rubdyn.unbalance(1, 0.2)],
        interactions=[rubdyn.bladed_disk(
            1, 16, 10.0, 1.25e5, clearance=0.2, name="fan",
            plowing=rubdyn.plowing(0.17, 90.0, coefficient=1.0e-4, vibratory_incidence=False))],
        transient=rubdyn.transient(1.0, 5.0e-5),
        output=dict(probes=[1], every=10, displacement_limit=1000.0))
    from_file = rubdyn.load_study(str(PLOWING))
    for s in (study, from_file):
        s["transient.duration"] = 0.05
    a, b = rubdyn.run(study), rubdyn.run(from_file)
    assert a.status == b.status == "completed"
    assert np.array_equal(a.probe(1), b.probe(1))
    fa, fb = a.interaction("fan"), b.interaction("fan")
    assert np.array_equal(fa.load, fb.load)
    assert np.array_equal(fa.contacts, fb.contacts)
    assert fa.contacts.max() > 0  # the blades do reach the casing in this case


def test_key_paths_read_and_change_a_study():
    study = rubdyn.load_study(str(PLOWING))
    assert study["speed.rpm"] == pytest.approx(9000.0, rel=1e-12)  # stored in rad/s
    assert study["interaction.plowing.coefficient"] == 1.0e-4
    copy = study.copy()
    copy["interaction.plowing.coefficient"] = 2.0e-5
    assert copy["interaction.plowing.coefficient"] == 2.0e-5
    assert study["interaction.plowing.coefficient"] == 1.0e-4  # a copy is independent


def test_an_offset_casing_built_in_code_is_read_and_edited_as_in_a_file():
    model = reference_rotor_in_code()
    study = rubdyn.study(
        model, speed=rubdyn.constant_speed(3000.0), unbalances=[rubdyn.unbalance(1, 0.2)],
        interactions=[rubdyn.radial_gap(1, 0.2, stiffness=1e5, casing_offset=[0.05, 0.0])],
        transient=rubdyn.transient(0.01, 1e-4))
    assert study["interaction.casing_offset[1]"] == 0.05
    result = rubdyn.run(study)
    clearance = result.interactions["radial_gap_1"].clearance
    assert np.allclose(np.hypot(clearance[:, 0] - 0.05, clearance[:, 1]), 0.2)
    with pytest.raises(rubdyn.InputError, match="exceeds the clearance"):
        rubdyn.study(model, speed=rubdyn.constant_speed(3000.0),
                     interactions=[rubdyn.gap_ring(1, 8, 0.2, radial_stiffness=1e5,
                                                   casing_offset=[0.3, 0.0])],
                     transient=rubdyn.transient(0.01, 1e-4))
