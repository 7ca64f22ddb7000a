"""The result of a run or of an analytical solution: NumPy arrays named like the columns of
the files ``poro run`` writes (docs/cli.md), the summary, a pandas frame and a plot.

Every quantity is dimensionless, as in the model: lengths in units of the relaxed length L,
time in units of the poroelastic time T_pe = mu L^2 / (k0 M) (``poro.units`` converts), stress
in units of the oedometric modulus M, velocities and fluxes in units of L / T_pe.
"""

from __future__ import annotations

from typing import Any, Dict, List, Mapping, Optional, Tuple

import numpy as np

#: Columns of cycle.csv: the piston series over the last cycle.
CYCLE_COLUMNS = ("t", "a", "phi_piston", "sigma_piston", "qf_piston", "qf_mid")


class Fields:
    """Fields on times x points: each field is a 2-D array, axis 0 the time, axis 1 the point.

    Attributes
    ----------
    X : 1-D array
        Lagrangian coordinates of the points (the relaxed position, 0 at the piston, 1 at the
        wall).
    t : 1-D array
        Times of the rows.
    x, phi, dphi, u_s, v_s, v_f, q_f, sigma, p : 2-D arrays
        Eulerian position x, porosity phi, porosity change dphi (relative to the mean
        porosity over the cycle), solid displacement u_s = x - X, solid velocity v_s, fluid
        velocity v_f, fluid flux q_f, effective stress sigma' and pressure p.
    """

    def __init__(
        self,
        columns: Mapping[str, np.ndarray],
        shape: Tuple[int, int],
        times: np.ndarray,
    ) -> None:
        self._arrays: Dict[str, np.ndarray] = {
            name: np.asarray(column).reshape(shape) for name, column in columns.items()
        }
        self.X: np.ndarray = self._arrays["X"][0]
        self.t: np.ndarray = np.asarray(times)

    def __getattr__(self, name: str) -> np.ndarray:
        arrays = self.__dict__.get("_arrays", {})
        if name in arrays:
            return arrays[name]
        raise AttributeError(name)

    def __getitem__(self, name: str) -> np.ndarray:
        return self._arrays[name]

    def keys(self):
        """The names of the 2-D fields (the columns of the file)."""
        return self._arrays.keys()

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._arrays))

    def __repr__(self) -> str:
        rows, points = next(iter(self._arrays.values())).shape
        return f"<poro.Fields: {rows} times x {points} points: {', '.join(self._arrays)}>"


class Result:
    """A periodic cycle of the model (``poro.run``), a history run of a non-periodic protocol
    (``poro.run`` with a step, ramp-hold or table waveform, stress control, an offset or
    ``t_end``), or an analytical solution (``poro.analytic``).

    Attributes
    ----------
    t, a, phi_piston, sigma_piston, qf_piston, qf_mid : 1-D arrays
        The columns of cycle.csv: time, piston position a(t), porosity phi(a, t), effective
        stress sigma'(a, t) and fluid flux q_f(a, t) at the piston, and q_f at X = 0.5, at
        ``samples`` times evenly over the last cycle (first and last at its ends). For a
        history run, the same columns of history.csv, from t = 0.
    history : dict or None
        history.csv as columns (a history run, or a periodic run with ``history=True``).
    summary : dict or None
        summary.json of the run (None for an analytical solution): parameters, grid, cycles,
        converged, periodic, stats, extremes, mass_error, energy, warnings (docs/cli.md).
    warnings : list of dict
        ``summary["warnings"]``: values outside the admissible range of the laws, a
        linearised run beyond the small-strain bound (empty when there are none).
    profiles : Fields or None
        profiles.csv as 2-D arrays: t_frac = 0, 0.1, ..., 1 of the last cycle (rows; also
        ``profiles.t_frac``) x 101 evenly spaced X (columns); None for a history run and
        when ``outputs`` leaves out ``profiles`` (they are then not computed).
    probes : Fields or None
        probes.csv as 2-D arrays, samples (rows) x probes (columns), when probes were asked
        for.
    tables : dict
        Each file's table as columns: ``tables["cycle"]``, ``tables["profiles"]``,
        ``tables["history"]``, ``tables["probes"]``, a dict of 1-D arrays in the file's row
        order (the tables the run has).
    """

    def __init__(self, raw: Mapping[str, Any]) -> None:
        self.summary: Optional[Dict[str, Any]] = raw["summary"]
        self.tables: Dict[str, Dict[str, np.ndarray]] = dict(raw["tables"])
        self.history: Optional[Dict[str, np.ndarray]] = self.tables.get("history")
        series = self.tables.get("cycle", self.history)
        self.t: np.ndarray = series["t"]
        self.a: np.ndarray = series["a"]
        self.phi_piston: np.ndarray = series["phi_piston"]
        self.sigma_piston: np.ndarray = series["sigma_piston"]
        self.qf_piston: np.ndarray = series["qf_piston"]
        self.qf_mid: np.ndarray = series["qf_mid"]
        shapes = raw["shapes"]
        self.profiles: Optional[Fields] = None
        if "profiles" in self.tables:
            self.profiles = Fields(
                self.tables["profiles"], shapes["profiles"], raw["profile_times"]
            )
            self.profiles.t_frac = self.profiles["t_frac"][:, 0]
        self.probes: Optional[Fields] = None
        if "probes" in self.tables:
            probes = self.tables["probes"]
            shape = shapes["probes"]
            self.probes = Fields(probes, shape, np.asarray(probes["t"]).reshape(shape)[:, 0])

    @property
    def warnings(self) -> List[Dict[str, Any]]:
        """The warnings of the run (``summary["warnings"]``; empty for an analytical solution
        and for a run without any): each a dict with ``kind`` (``porosity_out_of_range`` or
        ``small_strain``), ``quantity``, ``value``, ``bound``, ``X``, ``t``, ``file`` and the
        ``message`` ``poro run`` prints after ``warning:`` (docs/cli.md)."""
        return [] if self.summary is None else list(self.summary["warnings"])

    @property
    def scenario(self) -> Optional[Dict[str, Any]]:
        """The scenario as run (``summary["parameters"]``; None for an analytical solution)."""
        return None if self.summary is None else self.summary["parameters"]

    def to_pandas(self, table: Optional[str] = None):
        """The table ``cycle``, ``profiles``, ``history`` or ``probes`` as a pandas DataFrame
        with the columns and rows of its CSV file (default ``cycle``, or ``history`` for a
        history run). Needs pandas."""
        try:
            import pandas
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Result.to_pandas needs pandas: pip install pandas") from e
        if table is None:
            table = "cycle" if "cycle" in self.tables else "history"
        if table not in self.tables:
            raise KeyError(f"no table {table!r}: allowed {', '.join(self.tables)}")
        return pandas.DataFrame(self.tables[table])

    def plot(self, figure=None):
        """Draws the panels of the paper's figure 2 (``poro figure example``) for this cycle,
        in model units: profiles of u_s, dphi, v_s and v_f against X at t_frac = 0 ... 1 (dark
        to light), sigma'(a, t) against t/T over the cycle, and the loop sigma'(a, t) against
        a. A history run has no profiles: a(t), phi(a, t) and sigma'(a, t) against t. Returns
        the matplotlib Figure (``figure`` if given). Needs matplotlib."""
        try:
            import matplotlib.pyplot as plt
        except ImportError as e:  # pragma: no cover - depends on the environment
            raise ImportError("Result.plot needs matplotlib: pip install matplotlib") from e
        if self.profiles is None:
            return self._plot_history(plt, figure)
        fig = figure if figure is not None else plt.figure(figsize=(10, 11))
        axes = fig.subplots(3, 2)
        shades = plt.get_cmap("viridis")(np.linspace(0.0, 0.9, len(self.profiles.t)))
        for ax, (name, label) in zip(
            axes.flat[:4],
            [("u_s", "u_s"), ("dphi", "Δφ"), ("v_s", "v_s"), ("v_f", "v_f")],
        ):
            for row, colour in zip(self.profiles[name], shades):
                ax.plot(self.profiles.X, row, color=colour)
            ax.set_xlabel("X")
            ax.set_ylabel(label)
        period = self.t[-1] - self.t[0]
        phase = (self.t - self.t[0]) / period
        axes[2, 0].plot(phase, self.sigma_piston, color="black")
        axes[2, 0].set_xlabel("(t − t0)/T")
        axes[2, 0].set_ylabel("σ'(a, t)")
        axes[2, 1].plot(self.a, self.sigma_piston, color="black")
        axes[2, 1].set_xlabel("a")
        axes[2, 1].set_ylabel("σ'(a, t)")
        fig.tight_layout()
        return fig

    def _plot_history(self, plt, figure):
        fig = figure if figure is not None else plt.figure(figsize=(8, 9))
        axes = fig.subplots(3, 1, sharex=True)
        for ax, (column, label) in zip(
            axes, [(self.a, "a"), (self.phi_piston, "φ(a, t)"), (self.sigma_piston, "σ'(a, t)")]
        ):
            ax.plot(self.t, column, color="black")
            ax.set_ylabel(label)
        axes[-1].set_xlabel("t")
        fig.tight_layout()
        return fig

    def __repr__(self) -> str:
        if self.summary is None:
            return f"<poro.Result: analytical solution, {len(self.t)} samples>"
        s = self.summary
        p = s["parameters"]
        if "protocol" in s:
            q = s["protocol"]
            return (
                f"<poro.Result: phi0 = {p['phi0']}, {q['control']} control, {q['waveform']} "
                f"waveform, {len(self.t)} rows to t = {q['t_end']:.6g}>"
            )
        return (
            f"<poro.Result: phi0 = {p['phi0']}, A = {p['amplitude']}, T = {p['period']:.6g}, "
            f"{s['cycles']} cycles, converged = {s['converged']}>"
        )
