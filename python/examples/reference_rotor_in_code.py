"""The reference rotor built in code (no input file), with its modes at 3000 rpm, critical
speeds and unbalance response: the same model as examples/reference_rotor/rotor.toml.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/reference_rotor_in_code.py
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

import rubdyn  # noqa: E402


def reference_rotor():
    """An overhung fan disk on a hollow steel shaft clamped at one end (in, lbf, s)."""
    b = rubdyn.ModelBuilder("reference rotor", units="in-lbf-s")
    b.material("steel", E=30.0e6, nu=0.3, rho_lbm_per_in3=0.283)  # lbf/in², lbm/in³
    b.nodes([1, 2, 3, 4, 5, 6], z=[40.0, 32.0, 24.0, 16.0, 8.0, 0.0])  # in, free end first
    b.shaft([6, 5, 4, 3, 2, 1], "steel", outer_diameter=6.0, inner_diameter=5.0)  # in
    b.disk(1, mass=0.4, polar_inertia=16.0, diametral_inertia=8.0)  # lbf·s²/in, lbf·s²·in
    b.support(6, name="clamp", kxx=1e10, kyy=1e10, kzz=1e10, krx=1e12, kry=1e12, krz=1e12)
    return b.build()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="out/py-reference", help="folder for pictures")
    out = pathlib.Path(parser.parse_args().output)
    out.mkdir(parents=True, exist_ok=True)

    model = reference_rotor()
    print(model)
    for i, mode in enumerate(rubdyn.modes(model, rpm=3000, count=6).modes):
        print(f"mode {i + 1}: {mode.natural_frequency_hz:9.3f} Hz  {mode.kind:<9} {mode.whirl}")
    diagram = rubdyn.campbell(model, rpm=np.linspace(0, 10000, 41))
    for c in diagram.critical_speeds:
        print(f"critical speed {c.rpm:8.2f} rpm ({diagram.labels[c.branch]}, {c.whirl})")
    response = rubdyn.unbalance_response(model, [dict(node=1, amount=0.2)],
                                         rpm=np.linspace(500, 6000, 111))
    rpm, peak = response.peak(1)
    print(f"unbalance response: largest orbit {peak:.4f} in at {rpm:.0f} rpm")
    response.plot().savefig(out / "bode.png", dpi=120)
    diagram.plot().figure.savefig(out / "campbell.png", dpi=120)
    forward = [c for c in diagram.critical_speeds if c.whirl == "forward"][0]
    assert abs(forward.rpm - 3012.53) < 0.01


if __name__ == "__main__":
    main()
