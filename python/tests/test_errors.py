"""Bad input raises a Python exception with the command line's message (file, line, key), wrong
types and shapes raise TypeError/ValueError, and nothing crashes."""

import subprocess

import numpy as np
import pytest

import rubdyn
from conftest import BLADE_OUT, ROTOR, SOURCE, reference_rotor_in_code


def test_exception_classes():
    assert issubclass(rubdyn.InputError, ValueError)
    assert issubclass(rubdyn.ModelError, ValueError)
    assert issubclass(rubdyn.SolverError, RuntimeError)
    assert issubclass(rubdyn.Interrupted, KeyboardInterrupt)


def test_file_error_has_the_command_lines_message(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    text = BLADE_OUT.read_text().replace("amount = 0.2", "amount = -0.2")
    bad.write_text(text.replace("../reference_rotor/rotor.toml", str(ROTOR)))
    with pytest.raises(rubdyn.InputError) as error:
        rubdyn.load_study(str(bad))
    with pytest.raises(subprocess.CalledProcessError) as failed:
        cli("check", bad)
    assert str(error.value) in failed.value.stderr
    assert error.value.file == str(bad)
    assert error.value.line > 0 and error.value.key == "unbalance[1].amount"
    assert "expected a number >= 0" in error.value.detail


def test_model_dictionary_errors_name_the_key():
    b = rubdyn.ModelBuilder(units="SI")
    b.material("steel", E=2.1e11, nu=0.3, rho=7850)
    b.nodes([1, 2], z=[0.0, 1.0])
    b.shaft([1, 2], "stainless", outer_diameter=0.05)
    with pytest.raises(rubdyn.InputError, match=r"'shaft\[1\]\.material'.*not defined") as e:
        b.build()
    assert e.value.key == "shaft[1].material"
    with pytest.raises(rubdyn.InputError, match="'units.system'"):
        rubdyn.ModelBuilder(units="furlongs").node(1, 0.0).build()
    with pytest.raises(rubdyn.InputError, match="'support\\[1\\].kq'"):
        rubdyn.ModelBuilder().material("s", E=1e11, nu=0.3, rho=1).nodes([1, 2], [0, 1]) \
            .shaft([1, 2], "s", 0.1).support(1, kxx=1.0, kq=1.0).build()


def test_study_dictionary_errors_name_the_key():
    model = reference_rotor_in_code()
    with pytest.raises(rubdyn.InputError, match="'speed.profile'"):
        rubdyn.study(model, speed={"profile": "warp"}, transient=rubdyn.transient(0.1, 1e-4))
    with pytest.raises(rubdyn.InputError, match=r"'unbalance\[1\]\.node'.*no node 7"):
        rubdyn.study(model, speed=rubdyn.constant_speed(3000), unbalances=[rubdyn.unbalance(7, 1)],
                     transient=rubdyn.transient(0.1, 1e-4))
    with pytest.raises(rubdyn.InputError, match="'transient.time_step'"):
        rubdyn.study(model, speed=rubdyn.constant_speed(3000), transient=rubdyn.transient(0.1, 1.0))
    with pytest.raises(rubdyn.InputError, match=r"'interaction\[1\]\.stiffnes'"):
        rubdyn.study(model, speed=rubdyn.constant_speed(3000), transient=rubdyn.transient(0.1, 1e-4),
                     interactions=[dict(type="radial_gap", node=1, clearance=0.1, stiffness=1e5,
                                      stiffnes=1e5)])


def test_values_that_are_not_data_raise_type_error():
    model = reference_rotor_in_code()
    with pytest.raises(TypeError, match="'speed.rpm'"):
        rubdyn.study(model, speed={"profile": "constant", "rpm": object()},
                     transient=rubdyn.transient(0.1, 1e-4))
    with pytest.raises((TypeError, ValueError)):
        rubdyn.modes(model, rpm="fast")
    with pytest.raises(TypeError):
        rubdyn.load_model(42)


def test_wrong_shapes_and_values_raise():
    model = reference_rotor_in_code()
    with pytest.raises(ValueError, match="one-dimensional"):
        rubdyn.campbell(model, rpm=np.zeros((3, 2)))
    with pytest.raises(rubdyn.InputError, match="ascending"):
        rubdyn.campbell(model, rpm=[3000, 1000])
    with pytest.raises(rubdyn.InputError, match="exactly one"):
        rubdyn.modes(model, rpm=100, rad_s=10)
    with pytest.raises(rubdyn.InputError, match=">= 0"):
        rubdyn.modes(model, rpm=-1)
    with pytest.raises(ValueError):
        rubdyn.static(model, gravity=[0, 1])
    with pytest.raises(rubdyn.ModelError, match="no node 99"):
        rubdyn.unbalance_response(model, [(99, 0.1)], rpm=[1000])
    with pytest.raises(rubdyn.InputError, match="'dof'"):
        rubdyn.static(model, loads=[(1, "uq", 1.0)])


def test_key_path_errors_leave_the_study_unchanged():
    study = rubdyn.load_study(str(BLADE_OUT))
    with pytest.raises(rubdyn.InputError, match="'speed.rmp'"):
        study["speed.rmp"] = 1.0
    with pytest.raises(rubdyn.InputError, match="'transient.time_step'"):
        study["transient.time_step"] = -1.0
    assert study["transient.time_step"] == 2.0e-5
    with pytest.raises(rubdyn.ModelError, match="node 2 was not recorded"):
        rubdyn.run(_short(study)).probe(2)


def test_bad_probes_raise_and_a_diverging_run_returns_its_diagnosis():
    study = rubdyn.load_study(str(BLADE_OUT))
    with pytest.raises(rubdyn.ModelError, match="no node 42"):
        study.probes = [42]
    assert study.probes == [1, 3]
    study["output.displacement_limit"] = 0.5
    result = rubdyn.run(study)
    assert result.status == "diverged"
    assert "0.5" in result.message
    assert 0 < result.time[-1] < 1.0  # what was computed is kept
    assert result.probe(1).shape == (len(result.time), 6)


def _short(study):
    s = study.copy()
    s["transient.duration"] = 0.01
    return s


def test_a_nastran_deck_loads_with_its_units_and_refuses_without():
    deck = SOURCE / "tests" / "data" / "nastran" / "cofe_svanberg_cantilever" / "cbeam" / "modes.dat"
    model = rubdyn.load_model(str(deck), units="SI")
    modes = rubdyn.modes(model, 0.0, count=3)
    # MSC Nastran's first eigenvalue of this deck: 46.4644 Hz.
    assert abs(modes.modes[0].natural_frequency_hz - 46.4644) < 1e-4
    assert model.node_positions.shape == (6, 3) and model.node_positions[5, 0] == 5.0
    assert list(model.fixed_dofs) == [0, 1, 2, 3, 4, 5]  # grid 1 clamped by SPC1
    with pytest.raises(rubdyn.InputError, match="carries no units"):
        rubdyn.load_model(str(deck))
    with pytest.raises(ValueError, match="expected 'SI' or 'in-lbf-s'"):
        rubdyn.load_model(str(deck), units="cgs")


def test_a_decks_constraints_show_as_dependent_dofs_and_their_map(tmp_path):
    # An MPC lever: u2 = 2 u1 along x (1·u2 − 2·u1 = 0), the other DOFs held.
    deck = tmp_path / "lever.bdf"
    deck.write_text(
        "SOL 103\nCEND\nSPC = 1\nMPC = 7\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\n"
        "CONM2,11,1,,2.\nCONM2,12,2,,3.\nCELAS2,21,1.+4,1,1\nSPC1,1,23456,1,2\n"
        "MPC,7,2,1,1.,1,1,-2.\nENDDATA\n")
    model = rubdyn.load_model(str(deck), units="SI")
    assert list(model.dependent_dofs) == [6]  # grid 2 ux
    p = model.constraint_map()
    assert p.shape == (12, 12) and p[6, 0] == pytest.approx(2.0) and p[6, 6] == 0.0
    # ω² = k / (m1 + 4 m2): the reduced matrices hold the lever.
    modes = rubdyn.modes(model, 0.0, count=1)
    assert modes.modes[0].natural_frequency_hz * 2 * 3.141592653589793 == pytest.approx(
        (1e4 / 14) ** 0.5, rel=1e-10)
