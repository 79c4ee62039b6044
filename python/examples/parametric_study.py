"""A parametric study in Python: the 16-blade plowing rub of the paper's Figs. 11-14 at
9000 rpm, for three plowing coefficients D and two structural damping levels, on two threads;
peak tip displacement against D, one curve per damping.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/parametric_study.py --output out/py-sweep
"""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")

import rubdyn  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="out/py-sweep", help="folder for files and pictures")
    parser.add_argument("--duration", type=float, default=0.1, help="simulated time per case (s)")
    args = parser.parse_args()
    out = pathlib.Path(args.output)

    study = rubdyn.load_study(str(ROOT / "examples" / "paper" / "fig11_plowing_base.toml"))
    study["transient.duration"] = args.duration
    result = rubdyn.sweep(study, {"interaction.plowing.coefficient": [2e-5, 1e-4, 5e-4],
                                  "damping.g": [0.02, 0.05]},
                          threads=2, progress=lambda done, total: print(f"{done}/{total} cases"))
    table = result.table()
    for row in table:
        print(f"D = {row['interaction.plowing.coefficient']:.0e}  g = {row['damping.g']:.2f}  "
              f"{row['status']:<10} peak {row['max_radial_displacement']:.4f} in")
    result.to_csv(str(out))
    ax = result.plot("interaction.plowing.coefficient", "max_radial_displacement",
                     curves="damping.g", log_x=True)
    ax.figure.savefig(out / "peak_vs_plowing.png", dpi=120)
    assert len(table) == 6
    print(f"wrote {out}/results.csv and {out}/peak_vs_plowing.png")


if __name__ == "__main__":
    main()
