#!/usr/bin/env bash
# Makes the pictures of docs/protocols.md: four history runs of `poro run --outputs
# history,plots`, each picture (run.png) copied to docs/protocols/, and the checks beside each
# picture measured on its history.csv and summary.json (the script fails if one is not met).
#
# Usage (from anywhere): docs/protocols/make.sh
# The binary is $PORO if set, else target/release/poro (built if missing).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
poro="${PORO:-target/release/poro}"
if [[ ! -x "$poro" ]]; then
    cargo build --release -p poro-cli
fi
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

run() {
    local name="$1"
    shift
    "$poro" run "$@" --outputs history,plots --out "$work/$name" >/dev/null
    cp "$work/$name/run.png" "docs/protocols/$name.png"
}

# The mass error of a run's summary.json.
mass_error() {
    awk -F': ' '/"mass_error"/ { gsub(/[ ,]/, "", $2); print $2 }' "$work/$1/summary.json"
}

# 1. Creep: a load step S = 1e-4 on a linear layer with constant permeability.
run creep --phi0 0.5 --control stress --waveform step --amplitude 1e-4 \
    --elasticity linear --permeability constant --discretisation finite-volume --n 200 \
    --rtol 1e-11 --atol 1e-13 --t-end 1 --samples 51
# U(t) = a(t)/a(inf), a(inf) = 1 - 1/(1 + S), against Terzaghi's U_T(t) = 1 - sum 2/M^2
# exp(-M^2 t), M = (2m + 1) pi/2, over t >= 0.02; the bound 1.5 S + 2e-5 of the model's test.
awk -F, -v s=1e-4 'NR > 1 && $1 >= 0.02 {
    pi = atan2(0, -1); sum = 0
    for (m = 0; m < 200; m++) { M = (2 * m + 1) * pi / 2; sum += 2 / (M * M) * exp(-M * M * $1) }
    d = $2 / (1 - 1 / (1 + s)) - (1 - sum); if (d < 0) d = -d; if (d > worst) worst = d
} END {
    printf "creep: max |U - U_Terzaghi| = %.2e over t = 0.02 ... 1 (bound %.2e)\n", worst, 1.5 * s + 2e-5
    if (!(worst < 1.5 * s + 2e-5)) exit 1
}' "$work/creep/history.csv"

# 2. Relaxation: a displacement ramp-hold from the offset 0.1 by 0.05 over 0.5, held to
# equilibrium (Hencky, Kozeny-Carman, phi0 = 0.5).
run relaxation --phi0 0.5 --waveform ramp-hold --ramp-time 0.5 --amplitude 0.05 --offset 0.1 \
    --n 24 --rtol 1e-9 --atol 1e-11 --samples 101
awk -F, -v mass="$(mass_error relaxation)" 'NR == 2 { first = $3 } NR > 1 { a = $2; phi = $3; s = $4 }
END {
    start = 0.4 / 0.9; end = 0.35 / 0.85; j = 0.85; relaxed = log(j) / j
    d0 = first - start; if (d0 < 0) d0 = -d0
    d1 = phi - end; if (d1 < 0) d1 = -d1
    d2 = s - relaxed; if (d2 < 0) d2 = -d2
    printf "relaxation: |phi(0) - 4/9| = %.1e, a(end) = %s, |phi(end) - 0.35/0.85| = %.1e, ", d0, a, d1
    printf "|sigma(end) - ln(0.85)/0.85| = %.1e, mass error %s\n", d2, mass
    if (!(d0 < 1e-14 && a == 0.1 + 0.05 && d1 < 2e-9 && d2 < 5e-9 && mass < 1e-13)) exit 1
}' "$work/relaxation/history.csv"

# 3. Pre-load and oscillation: the static offset 0.1, then the paper's sine of amplitude 0.1
# and period 0.3 pi, for t_end = 3 (about three cycles; Hencky, Kozeny-Carman, phi0 = 0.75).
run preload-oscillation --offset 0.1 --amplitude 0.1 --period 0.3pi --t-end 3 --samples 301
awk -F, -v mass="$(mass_error preload-oscillation)" 'NR == 2 { first = $3; s0 = $4 } END {
    start = 0.65 / 0.9; d0 = first - start; if (d0 < 0) d0 = -d0
    d1 = s0 - log(0.9) / 0.9; if (d1 < 0) d1 = -d1
    printf "preload-oscillation: |phi(0) - 0.65/0.9| = %.1e, |sigma(0) - ln(0.9)/0.9| = %.1e, mass error %s\n", d0, d1, mass
    if (!(d0 < 1e-14 && d1 < 1e-14 && mass < 1e-13)) exit 1
}' "$work/preload-oscillation/history.csv"

# 4. A layered tissue: docs/protocols/cartilage.toml (docs/cli.md), a creep load S = 0.2 on
# three zones (thickness h, phi0, modulus factor m) of linear elasticity, m (1 - 1/J) = -S:
# a(inf) = 1 - sum h_i/(1 + S/m_i), within rtol (1 - a) + atol at equilibrium; at the end each
# zone's probe has phi = 1 - (1 - phi0_i)(1 + S/m_i) and sigma' = -S.
run layered-tissue docs/protocols/cartilage.toml
awk -F, -v mass="$(mass_error layered-tissue)" 'NR > 1 { a = $2 } END {
    s = 0.2; exact = 1 - (0.2 / (1 + s / 0.4) + 0.5 / (1 + s) + 0.3 / (1 + s / 2.5))
    d = a - exact; if (d < 0) d = -d
    printf "layered-tissue: a(end) = %s, |a - a(inf)| = %.1e (bound %.1e), mass error %s\n", a, d, 1e-9 * (1 - exact) + 1e-11, mass
    if (!(d <= 1e-9 * (1 - exact) + 1e-11 && mass < 1e-14)) exit 1
}' "$work/layered-tissue/history.csv"
tail -n 3 "$work/layered-tissue/probes.csv" | awk -F, 'BEGIN {
    s = 0.2; phi0[1] = 0.85; m[1] = 0.4; phi0[2] = 0.8; m[2] = 1; phi0[3] = 0.7; m[3] = 2.5
} {
    phi = 1 - (1 - phi0[NR]) * (1 + s / m[NR]); d = $4 - phi; if (d < 0) d = -d; if (d > worst) worst = d
    e = $10 + s; if (e < 0) e = -e; if (e > worst_s) worst_s = e
    printf "  X = %s: phi = %.10f (exact %.10f)\n", $2, $4, phi
} END {
    printf "  max |phi - exact| = %.1e, max |sigma + S| = %.1e over the three zones\n", worst, worst_s
    if (!(worst < 1e-8 && worst_s < 1e-8)) exit 1
}'
