#!/usr/bin/env python3
"""Cost of `poro run --target-error E` over the cheapest sufficient configuration.

Usage: python3 benches/target_error_cost.py [--poro target/release/poro] [--target 1e-6]

For each case below (off the measured front: other laws, phi0, A, T), runs
`poro run --target-error E --cycles 10` and reads its achieved error against a converged
reference (Chebyshev degree 96, BDF at rtol 1e-12, checked against degree 128 at rtol 1e-12)
and its total wall time (`error_estimate.seconds`: all runs of the refinement). Then scans
Chebyshev n in {8, 12, 16, 24, 32, 48, 64, 96} x rtol in {1e-5, ..., 1e-11} (BDF,
atol = 1e-2 rtol) for the fastest configuration whose actual error is at most E (the
cheapest sufficient one, known only with the reference: what an oracle would pick), timed by
`stats.wall_seconds`. Prints one line per case: achieved error, estimate, runs, seconds, the
cheapest sufficient configuration and its seconds, and the ratio. Standard library only.
"""

import argparse
import json
import math
import os
import subprocess
import tempfile

CASES = [
    ("hencky", "kozeny-carman", 0.75, 0.2, "0.1pi"),
    ("neo-hookean", "kozeny-carman", 0.7, 0.2, "1"),
    ("linear", "power-law", 0.6, 0.1, "2"),
    ("log-neo-hookean", "constant", 0.8, 0.1, "0.7"),
    ("hencky", "power-law", 0.65, 0.15, "5"),
]


def run(poro, case, extra, out):
    elasticity, permeability, phi0, amplitude, period = case
    args = [poro, "run", "--elasticity", elasticity, "--permeability", permeability,
            "--phi0", str(phi0), "--amplitude", str(amplitude), "--period", period,
            "--cycles", "10", "--out", out] + extra
    subprocess.run(args, check=True, capture_output=True)
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out, "cycle.csv")) as f:
        phi = [float(line.split(",")[2]) for line in f.read().splitlines()[1:]]
    return phi, summary


def rms_relative(x, y):
    return math.sqrt(sum(((a - b) / b) ** 2 for a, b in zip(x, y)) / len(y))


def chebyshev(n, rtol):
    return ["--discretisation", "chebyshev", "--n", str(n), "--integrator", "bdf",
            "--rtol", repr(rtol), "--atol", repr(1e-2 * rtol)]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--poro", default="target/release/poro")
    parser.add_argument("--target", type=float, default=1e-6)
    args = parser.parse_args()
    e = args.target
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        for case in CASES:
            reference, _ = run(args.poro, case, chebyshev(96, 1e-12), out)
            finer, _ = run(args.poro, case, chebyshev(128, 1e-12), out)
            check = rms_relative(reference, finer)
            phi, summary = run(args.poro, case, ["--target-error", repr(e)], out)
            estimate = summary["error_estimate"]
            error = rms_relative(phi, finer)
            best = None
            for n in (8, 12, 16, 24, 32, 48, 64, 96):
                for k in range(5, 12):
                    rtol = 10.0 ** -k
                    try:
                        p, s = run(args.poro, case, chebyshev(n, rtol), out)
                    except subprocess.CalledProcessError:
                        continue
                    seconds = s["stats"]["wall_seconds"]
                    if rms_relative(p, finer) <= e and (best is None or seconds < best[2]):
                        best = (n, rtol, seconds)
            label = "{} x {}, phi0 {}, A {}, T {}".format(*case)
            print(f"{label}: reference check {check:.1e}; target-error: error {error:.2e}, "
                  f"estimate {estimate['value']:.2e}, {estimate['runs']} runs, "
                  f"{estimate['seconds']:.3f} s; cheapest sufficient: n {best[0]}, "
                  f"rtol {best[1]:.0e}, {best[2]:.3f} s; ratio {estimate['seconds'] / best[2]:.1f}")


if __name__ == "__main__":
    main()
