"""What a transient costs through Python against the C++ API (issue goal: at most 10 % more).

The same study file (by default the README blade-out: 50 000 steps, 1 s at 2e-5 s) is run alternately,
A B A B …, through rubdyn.run() in this process (build, run and the numpy arrays of the result:
time and the probe history) and through rubdyn::run() in a C++ program
(build/bench/rubdyn_bench_run_study), which reports its own time per run. Medians of both and
their ratio are printed; both run on the same machine in the same minutes.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--rounds 15]
"""

import argparse
import pathlib
import statistics
import subprocess
import time

import rubdyn

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--study", default=str(ROOT / "examples" / "blade_out" /
                                                "spin_down_6000rpm.toml"))
    parser.add_argument("--timer", default=str(ROOT / "build" / "bench" / "rubdyn_bench_run_study"))
    parser.add_argument("--rounds", type=int, default=15)
    args = parser.parse_args()

    study = rubdyn.load_study(args.study)
    rubdyn.run(study)  # warm: the first run pays for page faults and caches on both sides
    subprocess.run([args.timer, args.study, "1"], check=True, capture_output=True)
    python_times, cpp_times = [], []
    for _ in range(args.rounds):
        start = time.perf_counter()
        result = rubdyn.run(study)
        histories = (result.time, result.probe(result.probes[0]))
        python_times.append(time.perf_counter() - start)
        out = subprocess.run([args.timer, args.study, "1"], check=True, capture_output=True,
                             text=True).stdout.split()
        cpp_times.append(float(out[0]))
        assert int(out[1]) == result.stats["steps"] and out[2] == result.status
        del histories
    py, cpp = statistics.median(python_times), statistics.median(cpp_times)
    print(f"study: {args.study} ({result.stats['steps']} steps, {len(result.time)} recorded times)")
    print(f"C++ API  rubdyn::run: median {cpp * 1e3:8.2f} ms over {args.rounds} runs")
    print(f"Python   rubdyn.run:  median {py * 1e3:8.2f} ms over {args.rounds} runs")
    print(f"ratio Python / C++: {py / cpp:.3f} (goal <= 1.10)")


if __name__ == "__main__":
    main()
