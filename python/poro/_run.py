"""``poro.run`` and ``poro.analytic``: the keyword arguments of the command line's options,
handed to the library as they are (it resolves, validates and runs them as ``poro run`` does).
"""

from __future__ import annotations

import os
from typing import Any, Mapping, Optional, Sequence, Union

from . import _poro
from ._result import Result

PathLike = Union[str, "os.PathLike[str]"]


def _given(values: Mapping[str, Any], keys: Sequence[str]) -> dict:
    """The values of ``keys`` that are not None (unset keys take the library's defaults)."""
    return {k: values[k] for k in keys if values[k] is not None}


def run(
    scenario: Union[PathLike, Mapping[str, Any], None] = None,
    *,
    phi0: Optional[float] = None,
    amplitude: Optional[float] = None,
    period: Union[float, str, None] = None,
    elasticity: Optional[str] = None,
    permeability: Optional[str] = None,
    formulation: Optional[str] = None,
    discretisation: Optional[str] = None,
    n: Optional[int] = None,
    integrator: Optional[str] = None,
    rtol: Optional[float] = None,
    atol: Optional[float] = None,
    cycles: Optional[int] = None,
    samples: Optional[int] = None,
    periodic_tol: Optional[float] = None,
    max_cycles: Optional[int] = None,
    probes: Optional[Sequence[float]] = None,
    periodic: Optional[str] = None,
    ramp_cycles: Optional[int] = None,
    thickness: Union[float, str, None] = None,
    aggregate_modulus: Union[float, str, None] = None,
    hydraulic_permeability: Union[float, str, None] = None,
    intrinsic_permeability: Union[float, str, None] = None,
    viscosity: Union[float, str, None] = None,
    displacement: Union[float, str, None] = None,
    frequency: Union[float, str, None] = None,
    control: Optional[str] = None,
    waveform: Optional[str] = None,
    ramp_time: Union[float, str, None] = None,
    table: Optional[PathLike] = None,
    offset: Optional[float] = None,
    t_end: Union[float, str, None] = None,
    history: Optional[bool] = None,
    outputs: Optional[Sequence[str]] = None,
    drainage: Optional[str] = None,
    layer: Optional[Sequence[Mapping[str, Any]]] = None,
    target_error: Optional[float] = None,
    max_seconds: Optional[float] = None,
    out: Optional[PathLike] = None,
) -> Result:
    """Runs the model to its periodic regime (or a fixed number of cycles), or a history run of
    a non-periodic protocol, as ``poro run``.

    Every keyword is the ``poro run`` option (or scenario key) of the same name, with the same
    default, allowed range and messages (docs/cli.md); a keyword left at None takes the
    default. Keywords override ``scenario``. All quantities are dimensionless: lengths in
    units of the relaxed length L, time in units of T_pe = mu L^2 / (k0 M) (see
    ``poro.units``), stress in units of M.

    Parameters
    ----------
    scenario : path or dict, optional
        A scenario file (TOML) or a dict of its keys.
    phi0 : float
        Relaxed porosity, in (0, 1). Default 0.75.
    amplitude : float
        A, the peak compression of the piston a(t) = (A/2)(1 - cos 2 pi t/T), in (0, phi0).
        Default 0.2.
    period : float or str
        T, in [1e-8, 1e8] (units of T_pe); a number or a multiple of pi such as "0.3pi".
        Default 0.3 pi.
    elasticity : str
        "linear", "hencky" (default), "neo-hookean", "log-neo-hookean" (any case).
    permeability : str
        "kozeny-carman" (default), "power-law", "constant".
    formulation : str
        "eulerian" (default), "lagrangian", "linearised".
    discretisation : str
        "chebyshev" (default), "finite-volume".
    n : int
        Chebyshev degree (default max(48, ceil(3.5/sqrt(T))), at least 4) or number of finite
        volumes (default from an error estimate, at least 400; at least 8); at most 4096.
    integrator : str
        "bdf" (default), "radau5", "sdirk".
    rtol, atol : float
        Tolerances of the time integration, in (0, 1). Defaults 1e-8 and 1e-10.
    cycles : int
        0 (default): until periodic; otherwise exactly this many cycles.
    samples : int
        Samples of the last cycle (the length of ``Result.t``), 3 ... 100000. Default 101.
    periodic_tol : float
        Cycle-to-cycle RMS relative difference of phi that counts as periodic. Default
        min(rtol, 3e-6 T).
    max_cycles : int
        Cycle budget when integrating until periodic. Default 10000.
    probes : sequence of float
        Lagrangian coordinates X in [0, 1] of the time series in ``Result.probes``.
    periodic : str
        "auto" (default), "transient", "shooting": how the periodic regime is reached.
    ramp_cycles : int
        The amplitude grows smoothly from 0 to A over this many cycles (``--ramp-cycles``),
        in 0..=100000. Default 0: the full amplitude from t = 0.
    thickness, aggregate_modulus, hydraulic_permeability, intrinsic_permeability, viscosity : float or str
        A dimensional scenario (docs/cli.md): L [m], H_A = M [Pa], k0/mu [m^4/(N s)] (or k0
        [m^2] with mu [Pa s], water by default); numbers in SI units or strings with a unit
        ("2mm", "0.5MPa", "1e-15m^4/Ns"). The run is the dimensionless twin; the summary
        records the SI values and T_pe.
    displacement : float or str
        Peak piston compression [m] of a dimensional scenario, instead of ``amplitude``.
    frequency : float or str
        Loading frequency [Hz] of a dimensional scenario (or the period as a time, "10s"),
        instead of ``period``.
    control, waveform, ramp_time, table, offset, t_end, history : str, float, path or bool
        The loading protocol, as ``poro run``'s options of the same names (docs/protocols.md).
        The periodic sine under displacement control without offset or t_end (the default)
        runs to its periodic regime; every other protocol is a history run from t = 0, whose
        Result holds history.csv's columns (``Result.history``) and no profiles.
        ``history=True`` also computes the history of a periodic run from rest.
    outputs : sequence of str
        The files ``out`` writes, among "cycle", "profiles", "history", "plots" (default
        cycle, profiles, plots); the arrays of the result are returned whatever it is.
    drainage : str
        Which ends of the layer are permeable: "piston" (default), "wall", "both".
    layer : list of dict
        A layered material, from the piston to the base: one dict per ``[[layer]]`` table of a
        scenario file (keys ``thickness``, ``phi0``, ``elasticity``, ``permeability``,
        ``modulus_factor``, ``permeability_factor``; docs/cli.md, "Layered materials"). A
        layered material runs history protocols, in the Lagrangian form on finite volumes.
    target_error : float
        Pick the cheapest measured configuration with RMS relative error of phi(a, t) at most
        this (``--target-error``); explicit keywords override the pick. The run is then
        refined until its error, estimated against a finer rerun, is at most this;
        ``summary["error_estimate"]`` records the estimate, and its ``met`` is False when the
        target could not be reached within the budget (where ``poro run`` exits 3, the last
        run is returned).
    max_seconds : float
        Wall-clock budget in seconds (default 3600): past it, NumericalError.
    out : path
        Also write summary.json and the outputs of the scenario (default cycle.csv,
        profiles.csv, run.png, run.svg; and probes.csv) there, as ``poro run --out`` does,
        after the run succeeded (the picture needs the font of docs/cli.md).

    Returns
    -------
    Result
        The arrays of the last cycle and the summary.

    Raises
    ------
    InputError
        Bad input (exit code 2 of ``poro``), with the command line's message.
    NumericalError
        A numerical failure (exit code 3), with the typed error and what to change.
    KeyboardInterrupt
        On Ctrl-C, within a fraction of a second; nothing is written.

    The GIL is released while the model runs.
    """
    options = _given(locals(), _poro.scenario_keys())
    if "table" in options:
        options["table"] = os.fspath(options["table"])
    return Result(
        _poro.run(
            scenario,
            options,
            target_error=target_error,
            max_seconds=max_seconds,
            out=None if out is None else os.fspath(out),
        )
    )


def analytic(
    kind: str,
    *,
    phi0: Optional[float] = None,
    amplitude: Optional[float] = None,
    period: Union[float, str, None] = None,
    elasticity: Optional[str] = None,
    samples: Optional[int] = None,
) -> Result:
    """An analytical solution of the paper's section 3 over one cycle, in the arrays of a run,
    as ``poro analytic`` writes it (docs/cli.md).

    Parameters
    ----------
    kind : str
        "lpe" (full linear poroelasticity, the first cycle starting after t = 3), "et" (early
        time), "vf" (very fast loading), "qs" (quasi-static, with ``elasticity``).
    phi0, amplitude, period, elasticity, samples
        As for ``poro.run`` (same defaults, ranges and messages).

    Returns
    -------
    Result
        With ``summary`` None and no probes.
    """
    options = _given(locals(), ("phi0", "amplitude", "period", "elasticity", "samples"))
    return Result(_poro.analytic(kind, options))
