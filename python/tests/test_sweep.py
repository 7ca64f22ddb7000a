"""``poro.sweep`` is ``poro sweep``: the same rows, locally (the library's rayon pool) and on
a Dask cluster of two worker processes (one task per case), where a case that fails is its
``error`` row and a worker killed mid-sweep loses no case."""

import os
import signal
import threading
import time

import pandas
import pytest

import poro
from conftest import cli

distributed = pytest.importorskip("distributed")

#: 24 cheap cases (one cycle on a coarse grid); case 4 (phi0 = 0.3, A = 0.02, T = 0.01 pi)
#: fails: the coarse grid cannot resolve the boundary layer at the piston.
BASE = {"n": 16, "cycles": 1, "rtol": 1e-6, "samples": 11}
GRID = {"phi0": [0.3, 0.5, 0.75], "amplitude": [0.01, 0.02], "period": ["0.01pi", "0.1pi", "0.3pi", "pi"]}
FAILING = 4


def sweep_file(path, base, grid):
    def toml(value):
        return "[" + ", ".join(toml(v) for v in value) + "]" if isinstance(value, list) else (
            f'"{value}"' if isinstance(value, str) else repr(value))

    lines = ["[base]"] + [f"{k} = {toml(v)}" for k, v in base.items()]
    lines += ["[grid]"] + [f"{k} = {toml(v)}" for k, v in grid.items()]
    path.write_text("\n".join(lines) + "\n")
    return path


def comparable(frame):
    """Everything but the wall time, which is the one column not fixed by the sweep file."""
    return frame.drop(columns=["wall_seconds"]).reset_index(drop=True)


@pytest.fixture(scope="module")
def local():
    return poro.sweep(GRID, base=BASE, progress=False)


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def test_the_local_sweep_is_the_sweep_csv_of_poro_sweep(local, tmp_path):
    path = sweep_file(tmp_path / "s.toml", BASE, GRID)
    code, _, stderr = cli("sweep", path, "--out", tmp_path / "out", "--jobs", 2)
    assert code == 0, stderr
    # The rows of sweep.csv read by the package's own row reader, into the same frame.
    lines = (tmp_path / "out" / "sweep.csv").read_text().splitlines()
    columns = poro._poro.sweep_columns()
    assert lines[0] == ",".join(columns)
    expected = pandas.DataFrame.from_records(
        [dict(zip(columns, poro._poro.sweep_row(line))) for line in lines[1:]], columns=columns
    )
    assert list(local.columns) == columns
    assert len(local) == 24
    assert comparable(local).equals(comparable(expected))
    # A sweep file gives the same sweep as the dicts.
    from_file = poro.sweep(path, progress=False)
    assert comparable(from_file).equals(comparable(local))


def test_a_failing_case_is_its_error_row_and_the_others_complete(local):
    status = list(local["status"])
    assert status[FAILING] == "error" and status.count("ok") == 23
    row = local.iloc[FAILING]
    assert (row["phi0"], row["amplitude"]) == (0.3, 0.02)
    assert row["error"].startswith("time integration: ")
    assert pandas.isna(row["cycles"]) and pandas.isna(row["steps"])


def test_dask_gives_the_local_sweep_row_for_row(local, client):
    on_dask = poro.sweep(GRID, client=client, base=BASE, progress=False)
    assert comparable(on_dask).equals(comparable(local))


def test_a_worker_killed_mid_sweep_loses_no_case(client):
    # Cases of ~0.1 s each (30 cycles), so the sweep is still running when a worker dies.
    base = {**BASE, "n": 24, "cycles": 30, "rtol": 1e-8}
    grid = {k: v for k, v in GRID.items()}
    grid["period"] = ["0.1pi", "0.3pi", "pi", "3pi"]
    expected = poro.sweep(grid, base=base, progress=False)
    killed = []

    def kill_a_busy_worker():
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline and not killed:
            busy = [w for w, tasks in client.processing().items() if tasks]
            if busy:
                pids = client.run(os.getpid, workers=busy[:1])
                for pid in pids.values():
                    os.kill(pid, signal.SIGKILL)
                    killed.append(pid)
            time.sleep(0.05)

    killer = threading.Thread(target=kill_a_busy_worker)
    killer.start()
    on_dask = poro.sweep(grid, client=client, base=base, progress=True)
    killer.join()
    assert killed, "no worker was killed while the sweep ran"
    assert len(on_dask) == 24
    assert comparable(on_dask).equals(comparable(expected))
    assert (on_dask["status"] == "ok").all()


def test_a_bad_case_is_refused_before_anything_runs():
    with pytest.raises(poro.InputError, match=r"^sweep file <grid>: case 1 \(amplitude = 0.6\): parameter `amplitude` = 0.6"):
        poro.sweep({"amplitude": [0.1, 0.6]}, base={"phi0": 0.5})
    with pytest.raises(poro.InputError, match="`probes` is not a sweep key"):
        poro.sweep({"amplitude": [0.1]}, base={"probes": [0.5]})
