#!/usr/bin/env python3
"""Peer: scipy's solve_ivp (BDF and Radau, analytic Jacobian) on the identical Brusselator systems.

Usage (normally through run_brusselator.sh, which first runs the Rust side):

    python3 brusselator_scipy.py --dir DIR [--runs K] [--tols 1e-4,...,1e-8]

DIR holds `brusselator_<setting>.json` and `brusselator_mol.csv` written by
`cargo run --release -p mol-benches --bin brusselator-work-precision`. Output:
`DIR/brusselator_scipy.csv` in the shared work-precision schema (benches/src/wp_csv.rs) and, on
standard output and in `DIR/brusselator_comparison.md`, the comparison at equal error.

The semi-discrete systems are mol-space's (Hairer & Wanner II, IV.1 eq. 1.6; alpha = 1/50; u = 1,
v = 3 at both ends; fields numbered node by node, u then v):

* finite volumes (uniform, 500 cells): interior face flux G = -alpha (u_R - u_L)/del; at a
  Dirichlet end the gradient of the quadratic through (xi_b, g) and the two nearest centres;
  f_i = -(G_{i+1/2} - G_{i-1/2})/V_i + S(u_i). The Jacobian (block-tridiagonal, constant
  diffusion plus the 2x2 reaction blocks) is given as a sparse matrix (scipy's sparse LU).
* Chebyshev collocation (degree 48, the exported D): f = -D (-alpha D u) + S at the interior
  nodes; the Dirichlet nodes are algebraic rows u_b = g in mol, eliminated here (scipy has no
  mass matrix), so scipy integrates the 94 interior unknowns. The Jacobian is dense.

Before timing, f is compared with the Rust one at the exported check states (relative max
difference below 1e-12). Each run: solve_ivp from t = 0 to 10 with rtol = atol = tol; the error
is the maximum relative deviation of u(0.25), u(0.5), v(0.25), v(0.5) (linear interpolation
between cell centres for finite volumes, node values for Chebyshev, as in Rust) from the
semi-discrete reference in the export; time = median of K runs (default 3).
"""

import argparse
import csv
import json
import math
import os
import sys
import time

import numpy as np
import scipy
import scipy.sparse as sp
from scipy.integrate import solve_ivp

HEADER = ("case,method,discretisation,n,rtol,atol,error_rms,error_max,seconds_median,runs,"
          "steps,rhs_evals,jacobian_evals,factorizations")


class System:
    """One exported Brusselator discretisation."""

    def __init__(self, data):
        self.setting = data["setting"]
        self.kind = data["discretisation"]
        self.n = data["n"]
        self.resolution = data["resolution"]
        self.alpha = data["alpha"]
        self.t_end = data["t_end"]
        self.reference = np.array(data["reference"])
        self.checks = data["checks"]
        y0 = np.array(data["y0"])
        self.g = np.array([1.0, 3.0])
        grid = data["grid"]
        if self.kind == "finite-volume":
            c = np.array(grid["centres"])
            f = np.array(grid["faces"])
            self.vol = f[1:] - f[:-1]
            self.dd = c[1:] - c[:-1]
            s1, s2 = c[0], c[1]
            self.a1 = s2 / (s1 * (s2 - s1))
            self.a2 = -s1 / (s2 * (s2 - s1))
            self.ab = -(self.a1 + self.a2)
            self.centres = c
            self.diffusion = self.fv_diffusion_matrix()
            self.y0 = y0
        else:
            self.d1 = np.array(grid["d1"])
            self.points = np.array(grid["points"])
            self.d2 = self.d1 @ self.d1
            self.y0 = y0.reshape(-1, 2)[1:-1].reshape(-1)

    # Finite volumes ---------------------------------------------------------------------------
    def fv_diffusion_matrix(self):
        """The constant matrix of the diffusion part, node-major (2 fields)."""
        n, a = self.n, self.alpha
        rows, cols, vals = [], [], []

        def add(i, j, v):
            for fld in range(2):
                rows.append(2 * i + fld)
                cols.append(2 * j + fld)
                vals.append(v)

        for k in range(1, n):  # interior face k between cells k-1 and k
            w = a / self.dd[k - 1]  # G = -w (u_k - u_{k-1}); f_{k-1} -= G/V, f_k += G/V
            add(k - 1, k - 1, -w / self.vol[k - 1])
            add(k - 1, k, w / self.vol[k - 1])
            add(k, k - 1, w / self.vol[k])
            add(k, k, -w / self.vol[k])
        # Boundary faces: left G = -alpha (ab g + a1 u0 + a2 u1), f_0 += G/V_0;
        # right G = alpha (ab g + a1 u_{n-1} + a2 u_{n-2}), f_{n-1} -= G/V.
        add(0, 0, -a * self.a1 / self.vol[0])
        add(0, 1, -a * self.a2 / self.vol[0])
        add(n - 1, n - 1, -a * self.a1 / self.vol[-1])
        add(n - 1, n - 2, -a * self.a2 / self.vol[-1])
        return sp.csc_matrix((vals, (rows, cols)), shape=(2 * n, 2 * n))

    def fv_rhs(self, y):
        u = y.reshape(-1, 2)
        a = self.alpha
        g = np.empty((self.n + 1, 2))
        g[1:-1] = -a * (u[1:] - u[:-1]) / self.dd[:, None]
        g[0] = -a * (self.ab * self.g + self.a1 * u[0] + self.a2 * u[1])
        g[-1] = a * (self.ab * self.g + self.a1 * u[-1] + self.a2 * u[-2])
        r = -(g[1:] - g[:-1]) / self.vol[:, None]
        return (r + source(u)).reshape(-1)

    # Chebyshev --------------------------------------------------------------------------------
    def full(self, y):
        """The interior unknowns with the Dirichlet values at both ends."""
        u = np.empty((self.n, 2))
        u[0] = u[-1] = self.g
        u[1:-1] = y.reshape(-1, 2)
        return u

    def cheb_rhs(self, y):
        u = self.full(y)
        grad = self.d1 @ u
        r = -(self.d1 @ (-self.alpha * grad))
        return (r + source(u))[1:-1].reshape(-1)

    # Both -------------------------------------------------------------------------------------
    def rhs(self, t, y):
        return self.fv_rhs(y) if self.kind == "finite-volume" else self.cheb_rhs(y)

    def jacobian(self, t, y):
        if self.kind == "finite-volume":
            return self.diffusion + sp.block_diag(reaction_blocks(y.reshape(-1, 2)), format="csc")
        u = self.full(y)
        m = self.n - 2
        jac = np.zeros((2 * m, 2 * m))
        inner = self.alpha * self.d2[1:-1, 1:-1]
        jac[0::2, 0::2] = inner
        jac[1::2, 1::2] = inner
        blocks = reaction_blocks(u[1:-1])
        for k in range(m):
            jac[2 * k:2 * k + 2, 2 * k:2 * k + 2] += blocks[k]
        return jac

    def values(self, y):
        """u(0.25), u(0.5), v(0.25), v(0.5)."""
        if self.kind == "finite-volume":
            u = y.reshape(-1, 2)
            c = self.centres
            out = []
            for fld in range(2):
                for x in (0.25, 0.5):
                    out.append(np.interp(x, c, u[:, fld]))
            return np.array(out)
        u = self.full(y)
        i25 = int(np.argmin(np.abs(self.points - 0.25)))
        i50 = int(np.argmin(np.abs(self.points - 0.5)))
        return np.array([u[i25, 0], u[i50, 0], u[i25, 1], u[i50, 1]])


def source(u):
    uu, vv = u[:, 0], u[:, 1]
    uuv = uu * uu * vv
    return np.stack([uuv - 4.0 * uu + 1.0, 3.0 * uu - uuv], axis=1)


def reaction_blocks(u):
    uu, vv = u[:, 0], u[:, 1]
    blocks = np.empty((len(uu), 2, 2))
    blocks[:, 0, 0] = 2.0 * uu * vv - 4.0
    blocks[:, 0, 1] = uu * uu
    blocks[:, 1, 0] = 3.0 - 2.0 * uu * vv
    blocks[:, 1, 1] = -uu * uu
    return blocks


def check(system):
    """Max relative difference of f from the Rust values at the check states."""
    worst = 0.0
    for c in system.checks:
        y = np.array(c["y"])
        f_rust = np.array(c["f"])
        if system.kind == "chebyshev":
            y = y.reshape(-1, 2)[1:-1].reshape(-1)
            f_rust = f_rust.reshape(-1, 2)[1:-1].reshape(-1)
        f = system.rhs(c["t"], y)
        worst = max(worst, np.max(np.abs(f - f_rust)) / np.max(np.abs(f_rust)))
    return worst


def check_jacobian(system):
    c = system.checks[0]
    y = np.array(c["y"])
    if system.kind == "chebyshev":
        y = y.reshape(-1, 2)[1:-1].reshape(-1)
    jac = system.jacobian(c["t"], y)
    jac = jac.toarray() if sp.issparse(jac) else jac
    fd = np.zeros_like(jac)
    for j in range(len(y)):
        d = 1e-6 * max(1.0, abs(y[j]))
        yp, ym = y.copy(), y.copy()
        yp[j] += d
        ym[j] -= d
        fd[:, j] = (system.rhs(0.0, yp) - system.rhs(0.0, ym)) / (2.0 * d)
    return np.max(np.abs(jac - fd)) / np.max(np.abs(fd))


def integrate(system, method, tol):
    """One run; without t_eval solve_ivp keeps every step, so that they can be counted, and its
    last state is the one at t_end."""
    sol = solve_ivp(system.rhs, (0.0, system.t_end), system.y0, method=method, rtol=tol,
                    atol=tol, jac=system.jacobian)
    if not sol.success:
        raise RuntimeError(sol.message)
    return system.values(sol.y[:, -1]), sol


def read_csv(path):
    with open(path) as fh:
        return list(csv.DictReader(line for line in fh if not line.startswith("#")))


def method_time(curve, error):
    """Time a method needs to reach `error`: its cheapest point at or below it, or the
    log-log interpolation between its two points around it."""
    best = math.inf
    curve = sorted(curve)
    for (e0, s0), (e1, s1) in zip(curve, curve[1:]):
        if 0 < e0 <= error <= e1:
            w = (math.log(error) - math.log(e0)) / (math.log(e1) - math.log(e0))
            best = min(best, math.exp((1 - w) * math.log(s0) + w * math.log(s1)))
    for e, s in curve:
        if e <= error:
            best = min(best, s)
    return best


def best_method(rows, error):
    """(time, method) of the fastest method of `rows` at `error`."""
    curves = {}
    for r in rows:
        curves.setdefault(r["method"], []).append((float(r["error_max"]), float(r["seconds_median"])))
    return min(((method_time(c, error), m) for m, c in curves.items()), default=(math.inf, ""))


def comparison(mol, peer):
    """Markdown table: at each error level reached by both, the fastest method of each."""
    lines = ["| setting | error (max rel.) | mol best | seconds | scipy best | seconds | ratio |",
             "|---|---|---|---|---|---|---|"]
    settings = sorted({(r["discretisation"], r["n"]) for r in mol}, reverse=True)
    for kind, n in settings:
        ours = [r for r in mol if (r["discretisation"], r["n"]) == (kind, n)]
        theirs = [r for r in peer if (r["discretisation"], r["n"]) == (kind, n)]
        for error in (1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9):
            (t_ours, m_ours), (t_theirs, m_theirs) = best_method(ours, error), best_method(theirs, error)
            if math.isinf(t_ours) or math.isinf(t_theirs):
                continue
            lines.append(f"| {kind} {n} | {error:.0e} | {m_ours} | {t_ours:.3g} | {m_theirs} | "
                         f"{t_theirs:.3g} | {t_theirs / t_ours:.1f} |")
    return "\n".join(lines)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dir", required=True)
    p.add_argument("--runs", type=int, default=3)
    p.add_argument("--tols", default="1e-4,1e-5,1e-6,1e-7,1e-8")
    p.add_argument("--methods", default="BDF,Radau")
    args = p.parse_args()
    if args.runs < 1:
        print("brusselator_scipy: --runs must be at least 1", file=sys.stderr)
        return 2
    print(f"# numpy {np.__version__}, scipy {scipy.__version__}", file=sys.stderr)
    records = []
    for setting in ("fv500", "cheb48"):
        with open(os.path.join(args.dir, f"brusselator_{setting}.json")) as fh:
            system = System(json.load(fh))
        worst = check(system)
        print(f"# {setting}: f vs Rust max rel diff {worst:.2e}; analytic Jacobian vs central "
              f"differences {check_jacobian(system):.2e}", file=sys.stderr)
        if not worst < 1e-12:
            print(f"brusselator_scipy: {setting}: the numpy system differs from the Rust one",
                  file=sys.stderr)
            return 1
        for method in args.methods.split(","):
            for tol in [float(t) for t in args.tols.split(",")]:
                seconds = []
                try:
                    for run in range(args.runs):
                        start = time.perf_counter()
                        values, sol = integrate(system, method, tol)
                        seconds.append(time.perf_counter() - start)
                        if run == 0:
                            first, counters = values, sol
                except RuntimeError as e:
                    print(f"# {setting} {method} tol={tol:g}: failed: {e}", file=sys.stderr)
                    continue
                rel = np.abs((first - system.reference) / system.reference)
                row = ["brusselator", f"scipy-{method.lower()}", system.kind, system.resolution,
                       f"{tol:e}", f"{tol:e}", f"{float(np.sqrt(np.mean(rel * rel))):e}",
                       f"{float(np.max(rel)):e}", f"{float(np.median(seconds)):e}", args.runs,
                       len(counters.t) - 1, counters.nfev, counters.njev, counters.nlu]
                print(",".join(str(x) for x in row), file=sys.stderr)
                records.append(row)
    out = os.path.join(args.dir, "brusselator_scipy.csv")
    with open(out + ".tmp", "w", newline="") as fh:
        fh.write(HEADER + "\n")
        csv.writer(fh, lineterminator="\n").writerows(records)
    os.replace(out + ".tmp", out)
    print(f"wrote {out}", file=sys.stderr)
    table = comparison(read_csv(os.path.join(args.dir, "brusselator_mol.csv")), read_csv(out))
    with open(os.path.join(args.dir, "brusselator_comparison.md"), "w") as fh:
        fh.write(table + "\n")
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(main())
