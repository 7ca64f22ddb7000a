"""poro: periodic loading of a soft porous layer (large-deformation poroelasticity), from
Python.

The package is the library behind the ``poro`` command line (docs/cli.md), with the same
names, defaults, checks and messages; NumPy arrays come out, pandas frames and plots where
those packages are installed, and sweeps run on this machine or on Dask (docs/python.md).

>>> import poro
>>> r = poro.run(cycles=1, n=16, rtol=1e-6)
>>> r.sigma_piston.shape
(101,)
"""

from ._poro import InputError, NumericalError, __version__, figure, figure_names, units
from ._result import Fields, Result
from ._run import analytic, run
from ._sweep import sweep

__all__ = [
    "InputError",
    "NumericalError",
    "Fields",
    "Result",
    "analytic",
    "figure",
    "figure_names",
    "run",
    "sweep",
    "units",
    "__version__",
]
