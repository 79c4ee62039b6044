"""Sweeps of a study built or read in Python: the records are those of the single runs, on any
number of threads, in case order; the designs make the cases a sweep file makes."""

import numpy as np
import pytest

import rubdyn
from conftest import BLADE_OUT


def short_study():
    study = rubdyn.load_study(str(BLADE_OUT))
    study["transient.duration"] = 0.1
    return study


def test_grid_records_equal_single_runs_on_any_thread_count():
    study = short_study()
    parameters = {"speed.rpm": [4000.0, 6000.0], "damping.g": [0.02, 0.05]}
    one = rubdyn.sweep(study, parameters, threads=1)
    two = rubdyn.sweep(study, parameters, threads=2)
    assert len(one) == 4
    assert one.parameters == ["speed.rpm", "damping.g"]
    assert [r["case"] for r in one.records] == [0, 1, 2, 3]
    assert [(r["speed.rpm"], r["damping.g"]) for r in one.records] == [
        (4000.0, 0.02), (4000.0, 0.05), (6000.0, 0.02), (6000.0, 0.05)]
    for a, b in zip(one.records, two.records):
        assert a["max_radial_displacement"] == b["max_radial_displacement"]
    single = study.copy()
    single["speed.rpm"] = 6000.0
    single["damping.g"] = 0.05
    alone = rubdyn.run(single).metrics["max_radial_displacement"]
    assert one.records[3]["max_radial_displacement"] == alone


def test_zip_and_monte_carlo_cases():
    study = short_study()
    zipped = rubdyn.sweep(study, {"speed.rpm": [3000, 5000], "damping.g": [0.01, 0.03]},
                          design="zip")
    assert [(r["speed.rpm"], r["damping.g"]) for r in zipped.records] == [(3000, 0.01),
                                                                         (5000, 0.03)]
    drawn = rubdyn.sweep(study, {"damping.g": ("uniform", 0.01, 0.05)}, design="monte_carlo",
                         samples=3, seed=7)
    again = rubdyn.sweep(study, {"damping.g": ("uniform", 0.01, 0.05)}, design="monte_carlo",
                         samples=3, seed=7)
    values = [r["damping.g"] for r in drawn.records]
    assert values == [r["damping.g"] for r in again.records]
    assert all(0.01 <= v <= 0.05 for v in values) and len(set(values)) == 3


def test_table_files_and_failed_cases(tmp_path):
    study = short_study()
    result = rubdyn.sweep(study, {"output.displacement_limit": [0.01, 100.0]})
    table = result.table()
    assert table.shape == (2,)
    assert list(table["status"]) == ["diverged", "completed"]
    assert table["max_radial_displacement"].dtype == np.float64
    assert result.summary["completed"] == 1 and result.summary["diverged"] == 1
    result.to_csv(str(tmp_path))
    lines = (tmp_path / "results.csv").read_text().splitlines()
    assert any(line.startswith("case,") for line in lines)
    assert (tmp_path / "cases.csv").exists()
    result.to_hdf5(str(tmp_path))
    assert (tmp_path / "results.h5").exists()


def test_bad_sweeps_raise_before_running():
    study = short_study()
    with pytest.raises(rubdyn.InputError, match="'speed.rmp'"):
        rubdyn.sweep(study, {"speed.rmp": [1, 2]})
    with pytest.raises(rubdyn.InputError, match="'design'"):
        rubdyn.sweep(study, {"speed.rpm": [1, 2]}, design="latin")
    with pytest.raises(rubdyn.InputError, match="'threads'"):
        rubdyn.sweep(study, {"speed.rpm": [1, 2]}, threads=0)
