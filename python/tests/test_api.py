"""The rest of the API: pandas frames and plots of a result, ``poro.analytic``,
``poro.units`` and ``poro.figure`` against the command line, and the type stubs against the
extension module."""

import ast
import csv
import inspect
import struct
from pathlib import Path

import numpy as np
import pytest

import poro
from conftest import CHEAP, cli, cli_options


def read_table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], np.array([[float(x) for x in row] for row in rows[1:]])


def test_to_pandas_is_the_table_of_the_file(tmp_path):
    pandas = pytest.importorskip("pandas")
    result = poro.run(**CHEAP, probes=[0.5], out=tmp_path)
    for table in ("cycle", "profiles", "probes"):
        header, rows = read_table(tmp_path / f"{table}.csv")
        frame = result.to_pandas(table)
        assert isinstance(frame, pandas.DataFrame)
        assert list(frame.columns) == header
        assert np.array_equal(frame.to_numpy(), rows)
    with pytest.raises(KeyError, match="no table 'nothing'"):
        result.to_pandas("nothing")


def test_plot_draws_the_six_panels_of_figure_2():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    result = poro.run(**CHEAP)
    figure = result.plot()
    assert len(figure.axes) == 6
    # Each profile panel has a curve per snapshot; the loop panel is sigma'(a, t) against a.
    assert len(figure.axes[0].lines) == len(result.profiles.t) == 11
    x, y = figure.axes[5].lines[0].get_data()
    assert np.array_equal(x, result.a) and np.array_equal(y, result.sigma_piston)


@pytest.mark.parametrize("kind", ["lpe", "et", "vf", "qs"])
def test_analytic_is_poro_analytic(kind, tmp_path):
    options = dict(phi0=0.6, amplitude=0.02, period="0.5pi", samples=21)
    code, _, stderr = cli("analytic", kind, *cli_options(options), "--out", tmp_path)
    assert code == 0, stderr
    result = poro.analytic(kind, **options)
    assert result.summary is None
    for table in ("cycle", "profiles"):
        header, rows = read_table(tmp_path / f"{table}.csv")
        columns = result.tables[table]
        assert list(columns) == header
        assert np.array_equal(np.column_stack([columns[c] for c in header]), rows), table
    assert result.t.shape == (21,)
    period = 0.5 * np.pi
    np.testing.assert_allclose(result.profiles.t, result.t[0] + result.profiles.t_frac * period,
                               rtol=1e-12)


def test_units_is_poro_units():
    args = dict(length=1e-3, permeability=1e-15, modulus=1e5, frequency=1.0, amplitude=1e-4,
                porosity=0.8)
    code, stdout, stderr = cli("units", *cli_options(args))
    assert code == 0, stderr
    units = poro.units(**args)
    # T_pe = mu L^2 / (k0 M) = 1e-3 * 1e-6 / (1e-15 * 1e5) = 10 s; A = 0.1; T = 1 s / T_pe.
    scales = {key: units[key] for key in ("T_pe", "A", "T")}
    assert scales == pytest.approx({"T_pe": 10.0, "A": 0.1, "T": 0.1}, rel=1e-12)
    # k0/mu with water's viscosity 1e-3 Pa s.
    assert units["hydraulic_permeability"] == pytest.approx(1e-12, rel=1e-12)
    # The command line prints seven digits of the same numbers and the same run line.
    lines = stdout.splitlines()
    printed = {line.split(" = ")[0]: float(line.split(" = ")[1].split()[0])
               for line in lines[:3]}
    assert printed == pytest.approx(scales, rel=5e-7)
    assert units["run"] in lines
    assert units["run"] == "poro run --phi0 0.8 --amplitude 0.1 --period 0.1"
    # The keyword `permeability` states its unit (m^2): no note that 1e-15 may have been meant
    # as a hydraulic permeability, which the command line adds for a bare number.
    assert units["notes"] == []
    assert "--hydraulic-permeability" in stderr


def test_figure_writes_the_files_of_poro_figure(tmp_path, capsys):
    code, _, stderr = cli("figure", "table-tpe", "--quick", "--out", tmp_path / "cli")
    if code == 1 and "font" in stderr:
        pytest.skip("no TrueType font for the figure text (see README)")
    assert code == 0, stderr
    poro.figure("table-tpe", out=tmp_path / "py", quick=True)
    assert "table-tpe" in capsys.readouterr().out
    names = sorted(p.name for p in (tmp_path / "cli").iterdir())
    assert names == sorted(p.name for p in (tmp_path / "py").iterdir())
    for name in names:
        if name.endswith(".csv"):
            assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    assert "example" in poro.figure_names()
    with pytest.raises(poro.InputError, match="^unknown figure `nothing`: allowed all, example"):
        poro.figure("nothing", out=tmp_path / "none")
    with pytest.raises(poro.InputError, match="^parameter `dpi` = 20 is out of range: allowed 50 to 1200"):
        poro.figure("table-tpe", out=tmp_path / "none", quick=True, dpi=20)
    # --dpi 200 doubles the PNG's width and height (bytes 16-23 of the IHDR chunk).
    code, _, stderr = cli("figure", "table-tpe", "--quick", "--dpi", "200", "--out", tmp_path / "cli200")
    assert code == 0, stderr
    poro.figure("table-tpe", out=tmp_path / "py200", quick=True, dpi=200)
    size = lambda d: struct.unpack(">II", (d / "table-tpe.png").read_bytes()[16:24])
    w, h = size(tmp_path / "cli")
    assert size(tmp_path / "cli200") == size(tmp_path / "py200") == (2 * w, 2 * h)


def stub_names(path: Path):
    tree = ast.parse(path.read_text())
    return {
        node.name
        for node in tree.body
        if isinstance(node, (ast.FunctionDef, ast.ClassDef))
    } | {
        target.id
        for node in tree.body
        if isinstance(node, ast.AnnAssign)
        for target in [node.target]
        if isinstance(target, ast.Name)
    }


def test_the_stubs_describe_the_extension_module():
    stubs = stub_names(Path(poro.__file__).parent / "_poro.pyi")
    public = {name for name in dir(poro._poro) if not name.startswith("__")} | {"__version__"}
    assert stubs == public


def test_help_names_the_units_and_defaults():
    doc = inspect.getdoc(poro.run)
    for text in ("T_pe", "Default 0.75", '"0.3pi"', "InputError", "KeyboardInterrupt"):
        assert text in doc
    assert "(m²)" in inspect.getdoc(poro.units)


def test_warnings_name_a_linearised_run_outside_its_regime():
    # The linearised case of docs/cli.md, "Warnings": φ at the piston reaches 1.3552.
    result = poro.run(
        phi0=0.8, amplitude=0.05, period=5e-4, formulation="linearised", n=48,
        outputs=["cycle"],
    )
    kinds = [w["kind"] for w in result.warnings]
    assert kinds == ["porosity_out_of_range", "small_strain"]
    phi = result.warnings[0]
    assert phi["value"] == pytest.approx(1.3552, abs=5e-5)
    assert phi["value"] == result.phi_piston.max()
    assert phi["bound"] == 1.0 and phi["file"] == "cycle.csv" and phi["X"] == 0.0
    assert "φ = 1.3552" in phi["message"]
    # ψ = (φ0 − φ)/(1 − φ0) at the piston's compression minimum of φ, or its maximum.
    strain = result.warnings[1]
    worst = max(abs(0.8 - result.phi_piston.min()), abs(0.8 - result.phi_piston.max())) / 0.2
    assert abs(strain["value"]) == pytest.approx(worst, rel=1e-12)
    assert result.summary["warnings"] == result.warnings
    assert poro.run(**CHEAP).warnings == []
