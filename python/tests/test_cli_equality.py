"""``poro.run`` is ``poro run``: the same summary.json and the same numbers in every table, to
the last digit (both are the same library; a difference would be a second code path)."""

import csv
import json

import numpy as np
import pytest

import poro
from conftest import cli, cli_options

#: The figure-2 default and three others: a default finite-volume grid (with its a posteriori
#: check), the Lagrangian form with Radau IIA and probes, and the shooting method.
CASES = {
    "default": {},
    "finite-volume": dict(discretisation="finite-volume", amplitude=0.1, cycles=2),
    "lagrangian-radau5-probes": dict(
        formulation="lagrangian", integrator="radau5", phi0=0.6, amplitude=0.1,
        period="pi", n=24, probes=[0.25, 0.5],
    ),
    "shooting": dict(period="0.02pi", amplitude=0.05, periodic="shooting", rtol=1e-7),
}


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in row] for row in rows[1:]]


def without_wall_time(summary):
    stats = {k: v for k, v in summary["stats"].items() if k != "wall_seconds"}
    return {**summary, "stats": stats}


def text_without_wall_time(path):
    return [line for line in path.read_text().splitlines() if "wall_seconds" not in line]


@pytest.mark.parametrize("name", list(CASES))
def test_run_equals_poro_run_to_the_last_digit(name, tmp_path):
    options = CASES[name]
    code, _, stderr = cli("run", *cli_options(options), "--out", tmp_path / "cli")
    assert code == 0, stderr
    result = poro.run(**options, out=tmp_path / "py")

    summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert without_wall_time(result.summary) == without_wall_time(summary)

    files = ["cycle.csv", "profiles.csv"] + (["probes.csv"] if "probes" in options else [])
    assert sorted(result.tables) == sorted(f[: -len(".csv")] for f in files)
    for file in files:
        header, rows = read_table(tmp_path / "cli" / file)
        table = result.tables[file[: -len(".csv")]]
        assert list(table) == header
        for j, column in enumerate(header):
            assert np.array_equal(table[column], [row[j] for row in rows]), (file, column)
        # The files written through Python are the command line's, byte for byte.
        assert (tmp_path / "py" / file).read_bytes() == (tmp_path / "cli" / file).read_bytes()
    assert text_without_wall_time(tmp_path / "py" / "summary.json") == text_without_wall_time(
        tmp_path / "cli" / "summary.json"
    )


def test_the_arrays_are_the_columns_of_cycle_csv_and_the_profiles_are_2d(tmp_path):
    result = poro.run(**CASES["lagrangian-radau5-probes"])
    assert np.array_equal(result.t, result.tables["cycle"]["t"])
    assert np.array_equal(result.sigma_piston, result.tables["cycle"]["sigma_piston"])
    samples = result.scenario["samples"]
    assert result.t.shape == (samples,)
    # 11 snapshots (t_frac = 0, 0.1, ..., 1) of 101 evenly spaced X.
    assert result.profiles.phi.shape == (11, 101)
    assert np.array_equal(result.profiles.t_frac, np.arange(11) / 10)
    assert np.array_equal(result.profiles.X, np.arange(101) / 100)
    period = result.scenario["period"]
    np.testing.assert_allclose(
        result.profiles.t, result.t[0] + result.profiles.t_frac * period, rtol=1e-12
    )
    # Probes: samples x probes, at the X asked for and the sample times.
    assert result.probes.phi.shape == (samples, 2)
    assert list(result.probes.X) == [0.25, 0.5]
    assert np.array_equal(result.probes.t, result.t)
    # At the piston the solid moves with it: u_s(X = 0) = a, the first profile column.
    np.testing.assert_allclose(result.profiles.u_s[:, 0], result.profiles.x[:, 0], atol=1e-15)
