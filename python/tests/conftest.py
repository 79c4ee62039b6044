"""Shared fixtures: the repository's example files and the command line built beside the module
(CTest sets RUBDYN_SOURCE_DIR and RUBDYN_CLI)."""

import os
import pathlib
import subprocess

import pytest

import rubdyn

SOURCE = pathlib.Path(os.environ.get("RUBDYN_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE / "examples"
ROTOR = EXAMPLES / "reference_rotor" / "rotor.toml"
BLADE_OUT = EXAMPLES / "blade_out" / "spin_down_6000rpm.toml"
PLOWING = EXAMPLES / "paper" / "fig11_plowing_base.toml"


def cli_speeds(start, stop, count):
    """The speeds of the command line's --rpm start:stop:count, computed as it computes them."""
    return [start + (stop - start) * i / (count - 1) for i in range(count)]


@pytest.fixture(scope="session")
def cli():
    """Runs the rubdyn program; returns its completed process (check=True)."""
    program = os.environ.get("RUBDYN_CLI")
    if not program:
        pytest.skip("RUBDYN_CLI is not set (run the tests through CTest)")

    def run(*args):
        return subprocess.run([program, *map(str, args)], check=True, capture_output=True,
                              text=True)
    return run


@pytest.fixture(scope="session")
def rotor():
    return rubdyn.load_model(str(ROTOR))


def reference_rotor_in_code(rotor_axis=None):
    """The reference rotor of examples/reference_rotor/rotor.toml, built in code (along the
    global rotor_axis, z by default)."""
    b = rubdyn.ModelBuilder("reference rotor", units="in-lbf-s", rotor_axis=rotor_axis)
    b.material("steel", E=30.0e6, nu=0.3, rho_lbm_per_in3=0.283)
    b.nodes([1, 2, 3, 4, 5, 6], z=[40.0, 32.0, 24.0, 16.0, 8.0, 0.0])
    b.shaft([6, 5, 4, 3, 2, 1], "steel", outer_diameter=6.0, inner_diameter=5.0, shear="cowper")
    b.disk(1, mass=0.4, polar_inertia=16.0, diametral_inertia=8.0)
    b.support(6, name="clamp", kxx=1.0e10, kyy=1.0e10, kzz=1.0e10, krx=1.0e12, kry=1.0e12,
              krz=1.0e12)
    b.damping("none")
    return b.build()
