"""The README's main example from Python: the reference rotor loses a fan blade at 6000 rpm and
spins down to rest in 1 s, through its first critical speed; then its Campbell diagram.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/blade_out.py --output out/py-example
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402

import rubdyn  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="out/py-example", help="folder for files and pictures")
    out = pathlib.Path(parser.parse_args().output)

    study = rubdyn.load_study(str(ROOT / "examples" / "blade_out" / "spin_down_6000rpm.toml"))
    result = rubdyn.run(study)
    peak = result.summary["probes"][0]
    print(f"{study.title}: {result.status}; peak radial displacement at node {peak['node']}: "
          f"{peak['max_radial_displacement']:.4f} in at t = {peak['time_of_max_s']:.4f} s "
          f"({result.rpm[np.searchsorted(result.time, peak['time_of_max_s'])]:.0f} rpm)")
    result.write(str(out / "blade_out"))  # the command line's files: CSV, HDF5, summary.json
    for kind in ("displacement", "orbit", "supports"):
        result.plot(kind=kind).figure.savefig(out / "blade_out" / f"py_{kind}.png", dpi=120)

    diagram = rubdyn.campbell(study.model, rpm=np.linspace(0, 10000, 41))
    for c in diagram.critical_speeds:
        print(f"critical speed {c.rpm:8.2f} rpm  {diagram.labels[c.branch]:>3} {c.whirl}")
    diagram.to_csv(str(out / "campbell"))
    diagram.plot().figure.savefig(out / "campbell" / "py_campbell.png", dpi=120)
    assert result.completed and len(diagram.critical_speeds) == 2
    print(f"wrote {out}/blade_out and {out}/campbell")


if __name__ == "__main__":
    main()
