#!/usr/bin/env bash
# The peers of the poroelastic work-precision study, in one run:
#   1. the Rust export of the systems (benches/src/bin/export_system.rs),
#   2. diffsol's BDF/ESDIRK34/TR-BDF2 and the model's own BDF on the identical finite-volume
#      system (benches/benches/peer_diffsol.rs),
#   3. scipy's BDF/Radau/LSODA on the identical discretisations (scipy_peer.py), in a venv
#      with requirements.txt; skipped with a message where python3 is missing.
# Usage: benches/peers/run.sh [DIR]   (default wp-out; DIR/reference_figure2.csv is reused if
# present, e.g. from poro-work-precision, otherwise computed by step 2)
# Environment: PEERS_VENV (default ${XDG_CACHE_HOME:-$HOME/.cache}/mol-peers/venv), RUNS (5).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
dir="$(mkdir -p "${1:-wp-out}" && cd "${1:-wp-out}" && pwd)"
runs="${RUNS:-5}"
cd "$root"
cargo run --release -p mol-benches --bin export_system -- --out "$dir" \
  --grid finite-volume:400 --grid finite-volume:1600 --grid chebyshev:64 --grid chebyshev:300
cargo bench -p mol-benches --bench peer_diffsol -- --out "$dir" --runs "$runs"
if ! command -v python3 >/dev/null 2>&1; then
  echo "run.sh: python3 not found; skipping the scipy peer" >&2
  exit 0
fi
venv="${PEERS_VENV:-${XDG_CACHE_HOME:-$HOME/.cache}/mol-peers/venv}"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
"$venv/bin/pip" install --quiet -r "$here/requirements.txt"
# One thread, like the Rust solvers (faer with Par::Seq): BLAS threads would only compete.
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1
"$venv/bin/python" "$here/scipy_peer.py" --dir "$dir" --runs "$runs" \
  --systems finite-volume_400,finite-volume_1600,chebyshev_64,chebyshev_300
