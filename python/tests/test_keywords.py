"""Every keyword of ``poro.run`` reaches the library: one test per option, each checking the
scenario as run (``summary["parameters"]``) and, where it is cheap to see, the effect."""

import inspect
import json
import math
import pathlib

import numpy as np
import pytest

import poro
from conftest import CHEAP, cli, cli_options


def run(**changes):
    return poro.run(**{**CHEAP, **changes})


def test_the_keywords_are_the_scenario_keys_and_the_run_options():
    keywords = [
        name
        for name, p in inspect.signature(poro.run).parameters.items()
        if p.kind is inspect.Parameter.KEYWORD_ONLY
    ]
    extras = ["target_error", "max_seconds", "out"]
    assert keywords == poro._poro.scenario_keys() + extras


@pytest.mark.parametrize(
    "key, value, expected",
    [
        ("phi0", 0.6, 0.6),
        ("amplitude", 0.03, 0.03),
        ("period", "0.2pi", 0.2 * math.pi),
        ("elasticity", "Linear", "linear"),
        ("permeability", "constant", "constant"),
        ("formulation", "linearised", "linearised"),
        ("integrator", "sdirk", "sdirk"),
        ("rtol", 1e-5, 1e-5),
        ("atol", 1e-7, 1e-7),
        ("periodic_tol", 1e-3, 1e-3),
        ("periodic", "transient", "transient"),
        ("ramp_cycles", 2, 2),
    ],
)
def test_a_scenario_keyword_is_the_scenario_as_run(key, value, expected):
    assert run(**{key: value}).scenario[key] == expected


def test_n_and_discretisation():
    r = run(discretisation="finite-volume", n=40)
    assert (r.scenario["discretisation"], r.scenario["n"]) == ("finite-volume", 40)
    assert r.summary["grid"]["description"] == "40 uniform cells"
    assert run(n=20).summary["grid"]["description"] == "Chebyshev degree 20"


def test_cycles_and_samples():
    r = run(cycles=3, samples=7)
    assert (r.summary["cycles"], r.scenario["cycles"]) == (3, 3)
    assert r.t.shape == (7,)
    # The samples span the last cycle, [2T, 3T].
    period = r.scenario["period"]
    np.testing.assert_allclose([r.t[0], r.t[-1]], [2 * period, 3 * period], rtol=1e-12)


def test_max_cycles_bounds_a_run_until_periodic():
    r = run(cycles=0, max_cycles=2, periodic="transient", periodic_tol=1e-12)
    assert (r.summary["cycles"], r.summary["converged"]) == (2, False)
    assert r.scenario["max_cycles"] == 2


def test_probes():
    r = run(probes=np.array([0.0, 0.5]))
    assert r.scenario["probes"] == [0.0, 0.5]
    # The probe at X = 0 is the piston.
    np.testing.assert_array_equal(r.probes.phi[:, 0], r.phi_piston)
    assert run().probes is None


def test_a_scenario_file_or_dict_with_keywords_over_it(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text('phi0 = 0.6\namplitude = 0.04\nperiod = "0.2pi"\nn = 12\ncycles = 1\n')
    from_file = poro.run(path, n=16, samples=11)
    from_dict = poro.run(
        {"phi0": 0.6, "amplitude": 0.04, "period": "0.2pi", "n": 12, "cycles": 1},
        n=16,
        samples=11,
    )
    for r in (from_file, from_dict):
        p = r.scenario
        assert (p["phi0"], p["amplitude"], p["n"], p["samples"]) == (0.6, 0.04, 16, 11)
    assert np.array_equal(from_file.sigma_piston, from_dict.sigma_piston)
    code, _, stderr = cli("run", path, "--n", 16, "--samples", 11, "--out", tmp_path / "cli")
    assert code == 0, stderr
    summary = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert summary["parameters"] == from_file.scenario


def test_target_error_picks_what_the_command_line_picks(tmp_path, capsys):
    options = dict(amplitude=0.2, period="0.3pi", cycles=1)
    r = poro.run(**options, target_error=1e-4)
    code, stdout, stderr = cli("run", *cli_options(options), "--target-error", "1e-4",
                               "--out", tmp_path)
    assert code == 0, stderr
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert r.scenario == summary["parameters"]
    # The line naming the pick goes to sys.stdout, as the command line prints it.
    picked = [line for line in stdout.splitlines() if "--target-error" in line]
    assert picked and capsys.readouterr().out.splitlines() == picked


def test_max_seconds_is_the_wall_clock_budget():
    # The time reached depends on the machine; the budget is named as `poro run` names it.
    with pytest.raises(poro.NumericalError, match="wall-clock budget of 0.02 s exhausted at t = "):
        run(cycles=100000, max_seconds=0.02)


def test_out_writes_the_files_of_poro_run(tmp_path):
    run(out=tmp_path / "out", probes=[0.5])
    names = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert names == [
        "cycle.csv", "probes.csv", "profiles.csv", "run.png", "run.svg", "summary.json"
    ]


def test_outputs_and_history_choose_the_files_of_out(tmp_path):
    r = run(out=tmp_path / "out", outputs=["cycle"], history=True)
    names = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert names == ["cycle.csv", "history.csv", "summary.json"]
    assert r.scenario["outputs"] == ["cycle", "history"]
    # history.csv runs from t = 0 to the end of the last cycle, whose samples are cycle.csv's.
    header, *rows = (tmp_path / "out" / "history.csv").read_text().splitlines()
    assert header == "t,a,phi_piston,sigma_piston,qf_piston,qf_mid"
    history = np.array([[float(x) for x in row.split(",")] for row in rows])
    assert history[0, 0] == 0.0
    np.testing.assert_allclose(history[-1, 0], r.t[-1], rtol=1e-12)


def test_drainage_through_both_ends_halves_the_drainage_path():
    piston = run(drainage="piston")
    both = run(drainage="both")
    assert (piston.scenario["drainage"], both.scenario["drainage"]) == ("piston", "both")
    # The base drains too: the fluid leaves through X = 1, so the flux there is not zero.
    assert np.max(np.abs(both.profiles.q_f[:, -1])) > 1e-3
    np.testing.assert_allclose(piston.profiles.q_f[:, -1], 0.0, atol=1e-9)


CARTILAGE = pathlib.Path(__file__).resolve().parents[2] / "docs" / "protocols" / "cartilage.toml"


def test_a_layered_creep_test_settles_to_the_exact_static_settlement():
    # The three zones of docs/protocols/cartilage.toml as keywords: linear elasticity, so each
    # zone settles to J_i = 1/(1 + S/m_i) and a(inf) = 1 - sum h_i/(1 + S/m_i).
    zones = [
        dict(thickness=0.2, phi0=0.85, modulus_factor=0.4, permeability_factor=3.0),
        dict(thickness=0.5, phi0=0.8),
        dict(thickness=0.3, phi0=0.7, modulus_factor=2.5, permeability_factor=0.3),
    ]
    load = 0.2
    r = poro.run(
        layer=zones, control="stress", waveform="step", amplitude=load, elasticity="linear",
        permeability="kozeny-carman", n=100, rtol=1e-9, atol=1e-11, samples=51,
        probes=[0.1, 0.45, 0.85],
    )
    exact = 1 - sum(z["thickness"] / (1 + load / z.get("modulus_factor", 1.0)) for z in zones)
    assert r.summary["protocol"]["final_settlement"] == pytest.approx(exact, rel=1e-14)
    assert abs(r.a[-1] - exact) <= 1e-9 * (1 - exact) + 1e-11
    assert len(r.summary["parameters"]["layers"]) == 3
    # The porosity jumps from zone to zone: phi_i = 1 - (1 - phi0_i)(1 + S/m_i) at the end.
    ends = [1 - (1 - z["phi0"]) * (1 + load / z.get("modulus_factor", 1.0)) for z in zones]
    np.testing.assert_allclose(r.probes.phi[-1], ends, atol=1e-8)
    # The same material from the scenario file of the worked example.
    from_file = poro.run(CARTILAGE)
    np.testing.assert_array_equal(from_file.a, r.a)
    with pytest.raises(poro.InputError, match="chebyshev"):
        poro.run(layer=zones, control="stress", waveform="step", amplitude=load,
                 discretisation="chebyshev")


def test_a_creep_test_is_the_history_run_of_poro_run(tmp_path):
    options = dict(
        phi0=0.5, elasticity="linear", permeability="constant", discretisation="finite-volume",
        n=40, control="stress", waveform="step", amplitude=0.01, t_end=2.0, samples=41,
        probes=[0.0, 0.5],
    )
    r = poro.run(**options, out=tmp_path / "py")
    assert r.profiles is None and r.summary["protocol"]["waveform"] == "step"
    assert r.t[0] == 0.0 and r.t[-1] == 2.0
    # Under a load step, the effective stress at the drained piston is the load at once.
    np.testing.assert_allclose(r.sigma_piston[1:], -0.01, rtol=1e-6)
    # The settlement grows towards the exact static one, never past it.
    assert np.all(np.diff(r.a) >= -1e-12)
    assert r.a[-1] <= r.summary["protocol"]["final_settlement"] + 1e-12
    # The probe at X = 0 is the piston, sample for sample.
    np.testing.assert_array_equal(r.probes.t, r.t)
    np.testing.assert_array_equal(r.probes.phi[:, 0], r.phi_piston)
    code, _, stderr = cli("run", *cli_options(options), "--out", tmp_path / "cli")
    assert code == 0, stderr
    for name in ("history.csv", "probes.csv", "summary.json"):
        py, rs = (tmp_path / d / name for d in ("py", "cli"))
        if name == "summary.json":
            a, b = json.loads(py.read_text()), json.loads(rs.read_text())
            a["stats"].pop("wall_seconds"), b["stats"].pop("wall_seconds")
            assert a == b
        else:
            assert py.read_text() == rs.read_text()
    with pytest.raises(poro.InputError, match="target-error"):
        poro.run(**options, target_error=1e-4)
