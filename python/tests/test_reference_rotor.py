"""The reference rotor through Python gives the command line's numbers: its critical speeds
(3012.53 forward, 2873.76 backward rpm) and the blade-out's peak (6.2674 in) agree with the CLI's
files to 1e-9 relative. Both call the same library; the tolerance only allows for the decimal
rounding of the CLI's CSV/JSON output (10 and 15 significant digits)."""

import csv
import json

import pytest

import rubdyn
from conftest import BLADE_OUT, ROTOR, cli_speeds


def test_critical_speeds_equal_the_command_line(cli, rotor, tmp_path):
    cli("campbell", ROTOR, "--rpm", "0:10000:41", "-o", tmp_path)
    with open(tmp_path / "critical_speeds.csv") as f:
        expected = list(csv.DictReader(f))
    result = rubdyn.campbell(rotor, rpm=cli_speeds(0.0, 10000.0, 41))
    assert len(result.critical_speeds) == len(expected) == 2
    for got, want in zip(result.critical_speeds, expected):
        assert got.rpm == pytest.approx(float(want["speed_rpm"]), rel=1e-9)
        assert got.whirl == want["whirl"]
        assert result.labels[got.branch] == want["label"]
    backward, forward = result.critical_speeds
    assert (backward.rpm, backward.whirl) == (pytest.approx(2873.76, abs=0.005), "backward")
    assert (forward.rpm, forward.whirl) == (pytest.approx(3012.53, abs=0.005), "forward")


def test_blade_out_peak_equals_the_command_line(cli, tmp_path):
    cli("run", BLADE_OUT, "-o", tmp_path)
    with open(tmp_path / "summary.json") as f:
        expected = json.load(f)
    result = rubdyn.run(rubdyn.load_study(str(BLADE_OUT)))
    assert result.status == expected["status"] == "completed"
    got = result.summary["probes"][0]
    want = expected["probes"][0]
    assert got["node"] == want["node"] == 1
    assert got["max_radial_displacement"] == pytest.approx(want["max_radial_displacement"],
                                                          rel=1e-9)
    assert got["max_radial_displacement"] == pytest.approx(6.2674, abs=5e-5)
    assert got["time_of_max_s"] == pytest.approx(want["time_of_max_s"], rel=1e-9)


def test_files_written_from_python_equal_the_command_lines(cli, rotor, tmp_path):
    """modes.csv, campbell.csv and the transient's probes.csv are byte for byte the CLI's."""
    cli("modes", ROTOR, "--rpm", "3000", "-o", tmp_path / "cli")
    rubdyn.modes(rotor, rpm=3000).to_csv(str(tmp_path / "py" / "modes.csv"))
    assert (tmp_path / "py" / "modes.csv").read_text() == (tmp_path / "cli" / "modes.csv").read_text()

    cli("campbell", ROTOR, "--rpm", "0:10000:41", "-o", tmp_path / "cli")
    rubdyn.campbell(rotor, rpm=cli_speeds(0.0, 10000.0, 41)).to_csv(str(tmp_path / "py"))
    for name in ("campbell.csv", "critical_speeds.csv"):
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text()

    cli("run", BLADE_OUT, "-o", tmp_path / "run")
    rubdyn.run(rubdyn.load_study(str(BLADE_OUT))).to_csv(str(tmp_path / "py-run"))
    for name in ("probes.csv", "supports.csv"):
        assert (tmp_path / "py-run" / name).read_text() == (tmp_path / "run" / name).read_text()
