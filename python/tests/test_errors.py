"""Bad input raises ``poro.InputError`` (a ValueError) and a numerical failure
``poro.NumericalError`` (a RuntimeError), each with the message ``poro run`` prints: every
bad-input case of the command line's tests (models/poro-cli/tests/it/cli.rs and
error_messages.rs) is run through both."""

import pytest

import poro
from conftest import CHEAP, cli, cli_message, cli_options

#: The bad inputs of the command line's tests, as keyword arguments.
BAD_INPUT = [
    dict(phi0=1.2),
    dict(phi0=0.5, amplitude=0.6),
    dict(amplitude=-0.1),
    dict(period=0),
    dict(period="fast"),
    dict(period=1e9),
    dict(n=1),
    dict(n=2),
    dict(rtol=0),
    dict(atol=-1e-9),
    dict(elasticity="rubber"),
    dict(integrator="euler"),
    dict(discretisation="spectral"),
    dict(periodic="shooting", cycles=2),
    dict(max_seconds=0),
    dict(target_error=1e-30),
]


def command_line_message(options, tmp_path):
    code, _, stderr = cli("run", *cli_options(options), "--out", tmp_path / "out")
    assert code == 2, stderr
    assert not (tmp_path / "out").exists()
    if stderr.startswith("poro: "):
        return cli_message(stderr)
    # A name the command-line parser refused: its line quotes the library's message.
    return stderr.split("': ", 1)[1].splitlines()[0]


@pytest.mark.parametrize("options", BAD_INPUT, ids=lambda o: ",".join(f"{k}={v}" for k, v in o.items()))
def test_bad_input_raises_input_error_with_the_message_of_poro_run(options, tmp_path):
    expected = command_line_message(options, tmp_path)
    with pytest.raises(poro.InputError) as raised:
        poro.run(**options, out=tmp_path / "py")
    assert str(raised.value) == expected
    assert isinstance(raised.value, ValueError)
    assert not (tmp_path / "py").exists()


@pytest.mark.parametrize(
    "text",
    ["phi0 = \n", "colour = 3\n", 'phi0 = "half"\n', 'discretisation = "chebychev"\n'],
)
def test_a_bad_scenario_file_is_named_with_its_line(text, tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    code, _, stderr = cli("run", path, "--out", tmp_path / "out")
    assert code == 2
    with pytest.raises(poro.InputError) as raised:
        poro.run(path)
    assert str(raised.value) == cli_message(stderr)
    assert "bad.toml: line 1" in str(raised.value)


def test_a_missing_scenario_file_is_named(tmp_path):
    code, _, stderr = cli("run", tmp_path / "none.toml", "--out", tmp_path / "out")
    with pytest.raises(poro.InputError) as raised:
        poro.run(tmp_path / "none.toml")
    assert (code, str(raised.value)) == (2, cli_message(stderr))


def test_a_bad_value_of_a_keyword_or_dict_names_its_key():
    with pytest.raises(poro.InputError, match=r'^parameter `phi0`: invalid type: string "half", expected f64$'):
        poro.run(phi0="half")
    with pytest.raises(poro.InputError, match=r"^parameter `colour`: unknown field `colour`"):
        poro.run({"colour": 3})
    with pytest.raises(TypeError):
        poro.run(colour=3)
    with pytest.raises(TypeError, match="keyword `probes`"):
        poro.run(probes=[object()])


def test_a_numerical_failure_raises_numerical_error_with_the_message_of_poro_run(tmp_path):
    # The pores close at the piston (docs/stability.md): exit code 3 of poro run.
    options = dict(phi0=0.3, amplitude=0.25, period="0.01pi", cycles=1)
    code, _, stderr = cli("run", *cli_options(options), "--out", tmp_path / "out")
    assert code == 3
    with pytest.raises(poro.NumericalError) as raised:
        poro.run(**options, out=tmp_path / "py")
    assert str(raised.value) == cli_message(stderr)
    assert "porosity" in str(raised.value)
    assert isinstance(raised.value, RuntimeError)
    assert not (tmp_path / "py").exists()


def test_analytic_and_units_refuse_bad_input_like_the_command_line(tmp_path):
    with pytest.raises(poro.InputError, match="^parameter `solution` = xyz is out of range: allowed one of lpe, et, vf, qs$"):
        poro.analytic("xyz")
    code, _, stderr = cli("analytic", "lpe", "--phi0", 1.5, "--out", tmp_path)
    with pytest.raises(poro.InputError) as raised:
        poro.analytic("lpe", phi0=1.5)
    assert (code, str(raised.value)) == (2, cli_message(stderr))
    args = dict(length=1e-3, permeability=1e-15, modulus=1e5, frequency=1.0, amplitude=1e-4,
                porosity=1.5)
    code, _, stderr = cli("units", *cli_options(args))
    with pytest.raises(poro.InputError) as raised:
        poro.units(**args)
    assert (code, str(raised.value)) == (2, cli_message(stderr))
    # The command line's parser reads a length with its unit and refuses -1 before the library
    # sees it (in clap's words); from Python the library names the parameter and its range.
    with pytest.raises(poro.InputError, match=r"^parameter L \(length\) \(m\) = -1 is outside "
                                              r"its allowed range \(0, ∞\)$"):
        poro.units(**{**args, "porosity": 0.8, "length": -1.0})


def test_cheap_scenario_runs():
    # The scenario the other tests perturb is itself valid.
    assert poro.run(**CHEAP).summary["cycles"] == 1
