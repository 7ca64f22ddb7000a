"""Type stubs of the extension module ``poro._poro`` (python/src): the library ``poro_cli``
for Python. Use the package ``poro``; its functions wrap these.

Every quantity is dimensionless: lengths in units of the relaxed length L, time in units of
the poroelastic time T_pe = mu L^2 / (k0 M), stress in units of the oedometric modulus M.
"""

import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Tuple, Union

import numpy as np

__version__: str

class InputError(ValueError):
    """Bad input (exit code 2 of ``poro``): names the parameter, its value and the range."""

class NumericalError(RuntimeError):
    """A numerical failure (exit code 3 of ``poro``): the typed error and what to change."""

#: A finished run: ``summary`` (summary.json, or None for an analytical solution), ``tables``
#: (``cycle``, ``profiles``, ``probes``: column name -> 1-D array in file row order),
#: ``shapes`` (``profiles``: snapshots x points; ``probes``: samples x probes) and
#: ``profile_times`` (time of each profile snapshot).
RawResult = Dict[str, Any]

def run(
    scenario: Union[str, os.PathLike, Mapping[str, Any], None],
    options: Mapping[str, Any],
    target_error: Optional[float] = None,
    max_seconds: Optional[float] = None,
    out: Union[str, os.PathLike, None] = None,
) -> RawResult:
    """``poro run``: the scenario (file path or dict of keys) with ``options`` (scenario keys)
    over it; ``out`` also writes its files. The GIL is released; Ctrl-C stops it."""

def analytic(kind: str, options: Mapping[str, Any]) -> RawResult:
    """``poro analytic KIND``: ``lpe``, ``et``, ``vf`` or ``qs`` for the scenario keys in
    ``options`` (phi0, amplitude, period, elasticity, samples)."""

def units(
    *,
    length: float,
    modulus: float,
    frequency: float,
    amplitude: float,
    porosity: float,
    permeability: Optional[float] = None,
    hydraulic_permeability: Optional[float] = None,
    viscosity: float = 1e-3,
) -> Dict[str, Any]:
    """``poro units``: length L (m), intrinsic permeability k0 (m², with viscosity mu, Pa s)
    or hydraulic permeability k0/mu (m^4/(N s)), exactly one; aggregate modulus H_A = M (Pa),
    frequency f (Hz), peak piston compression (m), relaxed porosity ->
    {"T_pe": seconds, "A": amplitude / L, "T": (1/f) / T_pe, "hydraulic_permeability": k0/mu,
    "run": the poro run line, "notes": warnings about the inputs}."""

def figure(
    name: str, out: Union[str, os.PathLike] = "poro-figures", quick: bool = False, dpi: int = 100
) -> None:
    """``poro figure NAME --out OUT [--quick] [--dpi DPI]``: PNG, SVG and CSV files of a figure of the paper."""

def figure_names() -> List[str]:
    """The figure names ``figure`` takes besides ``all``, in the paper's order."""

def analytic_names() -> List[str]:
    """The names ``analytic`` takes."""

def scenario_keys() -> List[str]:
    """The scenario keys, in their documented order (the keywords of ``poro.run``)."""

class SweepPlan:
    """A sweep read and validated: a dict ``grid`` of lists (with a dict ``base``) or the path
    of a sweep file."""

    def __init__(
        self,
        grid: Union[Mapping[str, Any], str, os.PathLike],
        base: Optional[Mapping[str, Any]] = None,
    ) -> None: ...
    @property
    def name(self) -> str:
        """The file name, or ``<grid>``."""
    @property
    def text(self) -> str:
        """The TOML text of the sweep file."""
    @property
    def hash(self) -> str:
        """The sweep hash of sweep.json."""
    def __len__(self) -> int: ...
    def run_local(
        self, jobs: Optional[int] = None, progress: Optional[Callable[[int], Any]] = None
    ) -> List[str]:
        """Every case on the rayon pool; the sweep.csv rows in case order."""

def sweep_case(text: str, name: str, case: int) -> str:
    """The sweep.csv row of case ``case`` of the sweep file ``text`` (one Dask task)."""

def sweep_columns() -> List[str]:
    """The columns of sweep.csv."""

def sweep_row(row: str) -> List[Union[int, float, bool, str, None]]:
    """The typed values of a sweep.csv row (None for an empty field)."""
