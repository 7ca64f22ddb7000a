"""Shared helpers of the tests of the Python package: the ``poro`` binary the package is
compared with, and a cheap scenario.

The binary is ``$PORO_BIN``, else ``target/debug/poro`` of this repository (built by
``cargo test --workspace``, which ``.ci/run`` runs before these tests).
"""

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]

#: A scenario of a few milliseconds: one cycle on a coarse grid.
CHEAP = dict(phi0=0.5, amplitude=0.05, n=16, cycles=1, rtol=1e-6, atol=1e-8, samples=11)


def poro_binary() -> Path:
    path = Path(os.environ.get("PORO_BIN", REPO / "target" / "debug" / "poro"))
    if not path.exists():
        pytest.fail(f"the poro binary {path} is missing: cargo build -p poro-cli (or set PORO_BIN)")
    return path


def cli(*args, cwd=None):
    """Runs ``poro ARGS``; its exit code, standard output and standard error."""
    done = subprocess.run(
        [str(poro_binary()), *map(str, args)], cwd=cwd, capture_output=True, text=True
    )
    return done.returncode, done.stdout, done.stderr


def cli_message(stderr: str) -> str:
    """The message of a failed ``poro`` command: its standard error without ``poro: ``."""
    assert stderr.startswith("poro: "), stderr
    return stderr[len("poro: "):].rstrip("\n")


def cli_options(options: dict) -> list:
    """Keyword arguments as ``poro run`` options (``--key value``, lists comma-joined)."""
    args = []
    for key, value in options.items():
        if isinstance(value, (list, tuple)):
            value = ",".join(map(str, value))
        args += [f"--{key.replace('_', '-')}", str(value)]
    return args
