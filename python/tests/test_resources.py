"""Resources: 1,000 runs do not grow resident memory by more than 10 MB; the GIL is released
while the model runs; Ctrl-C (SIGINT) stops a long run within a second, writing nothing."""

import os
import signal
import sys
import threading
import time

import pytest

import poro
from conftest import CHEAP

#: The cheapest run: degree-4 Chebyshev, one cycle, three samples.
TINY = {**CHEAP, "n": 4, "rtol": 1e-4, "atol": 1e-6, "samples": 3}


def resident_bytes() -> int:
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) * 1024
    raise RuntimeError("no VmRSS in /proc/self/status")


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="reads /proc/self/status")
def test_a_thousand_runs_do_not_grow_resident_memory_by_10_mb():
    for _ in range(50):  # allocator pools, NumPy and the thread machinery warm up
        poro.run(**TINY)
    before = resident_bytes()
    for _ in range(1000):
        result = poro.run(**TINY)
        assert result.summary["cycles"] == 1
    grown = resident_bytes() - before
    assert grown <= 10 * 2**20, f"resident memory grew by {grown / 2**20:.1f} MB"


def test_the_gil_is_released_while_the_model_runs():
    # Runs of the model on another thread for 0.5 s (back to back, each ~0.1 s); this thread
    # keeps running Python meanwhile. With the GIL held by a run it would stall for that run.
    finished = threading.Event()
    failures = []

    def runs():
        try:
            end = time.perf_counter() + 0.5
            while time.perf_counter() < end:
                poro.run(**{**CHEAP, "cycles": 200, "n": 24})
        except Exception as error:  # reported below: a failing run must not hang this thread
            failures.append(error)
        finally:
            finished.set()

    runner = threading.Thread(target=runs)
    started = time.perf_counter()
    runner.start()
    longest, last = 0.0, time.perf_counter()
    while not finished.is_set():
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
        sum(range(1000))
    runner.join()
    assert not failures, f"the runs failed: {failures[0]!r}"
    duration = time.perf_counter() - started
    assert longest < 0.1 * duration, f"this thread stalled {longest:.3f} s of {duration:.3f} s"


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
def test_sigint_stops_a_long_run_within_a_second_and_writes_nothing(tmp_path):
    sent = []

    def interrupt():
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.3, interrupt)
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        # Thousands of cycles: minutes, were it not interrupted.
        poro.run(cycles=100000, out=tmp_path / "out")
    stopped = time.perf_counter() - sent[0]
    timer.join()
    assert stopped < 1.0, f"KeyboardInterrupt {stopped:.3f} s after SIGINT"
    assert not (tmp_path / "out").exists()
    # The package still works after an interrupt.
    assert poro.run(**CHEAP).summary["cycles"] == 1


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
def test_sigint_stops_a_local_sweep():
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    started = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        poro.sweep({"amplitude": [0.01, 0.02, 0.03, 0.04]}, base={"cycles": 100000},
                   progress=False)
    timer.join()
    assert time.perf_counter() - started < 1.3
