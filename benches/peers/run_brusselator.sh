#!/usr/bin/env bash
# The Brusselator work-precision comparison, in one run:
#   1. every mol integrator on finite volumes (N = 500) and Chebyshev (N = 48), and the export of
#      the identical systems (benches/src/bin/brusselator_work_precision.rs),
#   2. scipy's solve_ivp BDF and Radau with the analytic (sparse / dense) Jacobian on the same
#      systems (brusselator_scipy.py), in a venv with requirements.txt, which also prints the
#      comparison at equal error; skipped with a message where python3 is missing.
# Usage: benches/peers/run_brusselator.sh [DIR]   (default wp-out)
# Environment: PEERS_VENV (default ${XDG_CACHE_HOME:-$HOME/.cache}/mol-peers/venv), RUNS (5 for
# mol, the scipy runs take 3).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
dir="$(mkdir -p "${1:-wp-out}" && cd "${1:-wp-out}" && pwd)"
runs="${RUNS:-5}"
cd "$root"
cargo run --release -p mol-benches --bin brusselator-work-precision -- --out "$dir" --runs "$runs"
if ! command -v python3 >/dev/null 2>&1; then
  echo "run_brusselator.sh: python3 not found; skipping the scipy peer" >&2
  exit 0
fi
venv="${PEERS_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/mol-peers/venv}"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
"$venv/bin/pip" install --quiet -r "$here/requirements.txt"
# One thread, like the Rust solvers: BLAS threads would only compete.
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
"$venv/bin/python" "$here/brusselator_scipy.py" --dir "$dir"
