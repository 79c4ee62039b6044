"""Runs and sweeps from Python: a progress function can stop them, Ctrl-C interrupts them
cleanly with what was computed, and the GIL is released while they run."""

import os
import signal
import threading
import time

import pytest

import rubdyn
from conftest import BLADE_OUT


def long_study():
    study = rubdyn.load_study(str(BLADE_OUT))
    study["transient.duration"] = 1.0
    study["transient.time_step"] = 4.0e-7  # 2.5M steps: about 3 s
    study["output.every"] = 50
    return study


def test_progress_reports_times_and_can_stop_a_run():
    seen = []

    def progress(t):
        seen.append(t)
        return len(seen) < 3  # stop at the third call

    result = rubdyn.run(long_study(), progress=progress)
    assert result.status == "interrupted"
    assert len(seen) == 3 and seen == sorted(seen) and seen[-1] > 0
    assert 0 < result.time[-1] < 1.0
    assert result.probe(1).shape == (len(result.time), 6)


def test_ctrl_c_interrupts_a_run_and_keeps_the_result():
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    with pytest.raises(rubdyn.Interrupted) as interrupted:
        rubdyn.run(long_study())
    timer.join()
    assert time.monotonic() - started < 5.0
    result = interrupted.value.result
    assert result.status == "interrupted"
    assert 0 < result.time[-1] < 1.0


def test_other_python_threads_run_during_a_run():
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.01)

    worker = threading.Thread(target=count)
    study = long_study()
    study["transient.duration"] = 0.3
    worker.start()
    result = rubdyn.run(study)
    stop.set()
    worker.join()
    assert result.status == "completed"
    assert result.wall_time > 0.3
    # With the GIL held for the whole run the counter would stop (one or two ticks); free, it
    # ticks every 10 ms: at least 10 even on a loaded machine.
    assert len(ticks) >= 10


def test_exception_in_progress_stops_the_run_and_propagates():
    def progress(t):
        raise RuntimeError("from the callback")

    with pytest.raises(RuntimeError, match="from the callback"):
        rubdyn.run(long_study(), progress=progress)


def test_a_progress_answer_without_a_truth_value_raises_and_the_run_stops():
    # progress's answer is read as a condition (falsy stops); an array of two has no truth value.
    import numpy as np
    with pytest.raises(ValueError, match="truth value"):
        rubdyn.run(long_study(), progress=lambda t: np.array([1, 2]))
