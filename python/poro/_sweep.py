"""``poro.sweep``: a grid of scenarios run as ``poro sweep`` runs it (the same cases, order,
validation and CSV row per case, docs/sweep.md), on the library's rayon pool or on Dask, one
task per case.
"""

from __future__ import annotations

import os
import sys
from typing import Any, Dict, List, Mapping, Optional, Union

from . import _poro

PathLike = Union[str, "os.PathLike[str]"]


def _run_case(case: int, text: str, name: str) -> str:
    """One Dask task: the ``sweep.csv`` row of case ``case`` of the sweep file ``text``."""
    return _poro.sweep_case(text, name, case)


class _TextProgress:
    """``done/total cases`` on standard error, where tqdm is not installed."""

    def __init__(self, total: int) -> None:
        self.total = total
        self.done = 0
        self._show()

    def _show(self) -> None:
        sys.stderr.write(f"\r{self.done}/{self.total} cases")
        sys.stderr.flush()

    def update(self, n: int = 1) -> None:
        self.done += n
        self._show()

    def close(self) -> None:
        sys.stderr.write("\n")


def _progress_bar(total: int):
    try:
        from tqdm.auto import tqdm
    except ImportError:
        return _TextProgress(total)
    return tqdm(total=total, unit="case")


def _dask_rows(client, plan, progress: bool) -> List[str]:
    """Every case as one Dask task; the rows gathered in case order. A worker lost mid-case
    makes the scheduler run its tasks again elsewhere; a case that fails numerically is an
    ``error`` row, not a failed task."""
    futures = client.map(
        _run_case,
        range(len(plan)),
        text=plan.text,
        name=plan.name,
        pure=False,
    )
    if progress:
        from distributed import as_completed

        bar = _progress_bar(len(futures))
        try:
            for _ in as_completed(futures):
                bar.update(1)
        finally:
            bar.close()
    return client.gather(futures)


def _table(rows: List[str]):
    """The rows as a pandas DataFrame with the columns of sweep.csv, or a list of dicts
    without pandas."""
    columns = _poro.sweep_columns()
    records: List[Dict[str, Any]] = [dict(zip(columns, _poro.sweep_row(r))) for r in rows]
    try:
        import pandas
    except ImportError:
        return records
    return pandas.DataFrame.from_records(records, columns=columns)


def sweep(
    grid: Union[Mapping[str, Any], PathLike],
    client=None,
    *,
    base: Optional[Mapping[str, Any]] = None,
    jobs: Optional[int] = None,
    progress: bool = True,
):
    """Runs a parameter sweep, as ``poro sweep`` does (docs/sweep.md).

    Parameters
    ----------
    grid : dict or path
        Scenario keys mapped to lists of values (the ``[grid]`` of a sweep file), e.g.
        ``{"amplitude": [0.01, 0.02], "period": ["0.1pi", "0.3pi"]}``; or the path of a sweep
        file. The cases are the Cartesian product, in the order of the scenario keys, the last
        key fastest; every case is validated before any runs (InputError naming the case and
        the parameter).
    client : dask.distributed.Client, optional
        Run every case as one Dask task on this client's cluster (a LocalCluster, a
        dask-jobqueue Slurm or PBS cluster, any scheduler); without it, on this machine's
        cores through the library's rayon pool.
    base : dict, optional
        Scenario keys shared by every case (the ``[base]`` table), with a dict ``grid``.
    jobs : int, optional
        Threads of a local sweep (default all cores).
    progress : bool
        Show a progress bar (tqdm where installed).

    Returns
    -------
    pandas.DataFrame, or a list of dicts without pandas
        One row per case in case order, with the columns of sweep.csv: ``case``, the scenario
        as run, ``status`` (``ok``, or ``error`` for a numerical failure, whose message is in
        ``error``), the piston extremes, mass error, energy balance, integrator statistics and
        ``wall_seconds``. No case is left out.
    """
    plan = _poro.SweepPlan(grid, base)
    if client is not None:
        rows = _dask_rows(client, plan, progress)
    elif progress:
        bar = _progress_bar(len(plan))
        try:
            rows = plan.run_local(jobs, bar.update)
        finally:
            bar.close()
    else:
        rows = plan.run_local(jobs, None)
    return _table(rows)
