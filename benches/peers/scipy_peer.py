#!/usr/bin/env python3
"""Peer: scipy's BDF, Radau and LSODA on the identical discretisation of the figure-2 case.

Usage (normally through run.sh, which also exports the systems):

    python3 scipy_peer.py --dir DIR [--runs K] [--systems NAME,NAME] [--rtols 1e-6,1e-7,1e-8]

DIR holds `system_<discretisation>_<n>.json` written by the Rust exporter
(`cargo run --release -p mol-benches --bin export_system`) and the work-precision reference
`reference_figure2.csv` (phase, phi_piston). Output: `DIR/peer_scipy.csv` in the shared
work-precision schema (benches/src/wp_csv.rs).

The semi-discrete system is the model's (Eulerian form in conserved variables y = h*phi, h = 1 - a,
integrated in z = y - m(t), m = phi0 - a, so that sum w_k z_k stays 0):

* finite volumes (uniform; arithmetic face mean): face flux
  G_{k} = -D_f (u_r - u_l)/(del h) - v(xi_k) u_f, v(xi) = a'(1 - xi), G_0 = -a', G_N = 0,
  r_i = -(G_{i+1} - G_i)/V_i; the Jacobian is tridiagonal, given to BDF and Radau as a sparse
  matrix (scipy's sparse LU) and to LSODA in banded form (lband = uband = 1);
* Chebyshev collocation with the prescribed boundary flux substituted before differentiating:
  G = -D(u) (D1 u)/h - v u, G~ = G with G~_0 = -a', G~_N = 0, r = -D1 G~; the Jacobian
  -D1 diag(G_u) - D1 diag(G_uxi) D1 (boundary entries zeroed) is dense. D1 and the points are
  the Rust operator's own, read from the export ("the same matrices").

Both: u = y/h; in conserved form f = r (the residual of d(hu)/dt) and df/dz = (dr/du)/h;
the shift subtracts m'(t) = -a' from every row.
Constitutive laws (paper eqs 2.15, 2.16): Hencky sigma'(J) = ln J / J, J = (1 - phi0)/(1 - phi);
Kozeny-Carman k = (1 - phi0)^2/phi0^3 * phi^3/(1 - phi)^2; D(phi) = (1 - phi) k dsigma'/dphi.

Before timing, the right-hand side is compared with the Rust one at the exported check states
(relative max difference must be below 1e-10, round-off of the differencing), and the piston
porosity reconstruction likewise. Each run: one integration of 10 cycles from rest with
max_step = T/10 (the model's cap), stepping the scipy OdeSolver object directly so that
accepted steps can be counted, phi(a, t) at the 101 phases of the 10th cycle from the step's
dense output; time = median of K runs (default 5).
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
from scipy.integrate import BDF, LSODA, Radau

CYCLES = 10
SAMPLES = 101
HEADER = ("case,method,discretisation,n,rtol,atol,error_rms,error_max,seconds_median,runs,"
          "steps,rhs_evals,jacobian_evals,factorizations")


class Model:
    """The figure-2 system of one exported grid."""

    def __init__(self, data):
        self.phi0 = data["phi0"]
        self.amp = data["amplitude"]
        self.period = data["period"]
        self.kind = data["discretisation"]
        self.n = data["n"]
        self.omega = 2.0 * math.pi / self.period
        solid0 = 1.0 - self.phi0
        self.kc = solid0 * solid0 / self.phi0 ** 3
        if self.kind == "finite-volume":
            self.faces = np.array(data["faces"])
            self.centres = np.array(data["centres"])
            self.vol = np.array(data["volumes"])
            c, f = self.centres, self.faces
            self.dl = f[1:-1] - c[:-1]
            self.dr = c[1:] - f[1:-1]
            self.dd = self.dl + self.dr
            self.map = 1.0 - f[1:-1]
            m = len(c)
            self.rows = np.concatenate([np.arange(m), np.arange(1, m), np.arange(m - 1)])
            self.cols = np.concatenate([np.arange(m), np.arange(m - 1), np.arange(1, m)])
        else:
            self.points = np.array(data["points"])
            self.d1 = np.array(data["d1"])
            self.map = 1.0 - self.points
        self.z0 = np.array(data["z0"])
        self.checks = data["checks"]

    def loading(self, t):
        a = 0.5 * self.amp * (1.0 - math.cos(self.omega * t))
        adot = math.pi * self.amp / self.period * math.sin(self.omega * t)
        return a, adot

    def diffusivity(self, phi):
        """D(phi) and D'(phi) (Hencky x Kozeny-Carman)."""
        solid0 = 1.0 - self.phi0
        solid = 1.0 - phi
        j = solid0 / solid
        lj = np.log(j)
        inv = 1.0 / j
        s1j = (1.0 - lj) * inv * inv
        s2j = (2.0 * lj - 3.0) * inv * inv * inv
        j_phi = j * j / solid0
        j_phiphi = 2.0 * j * j * j / (solid0 * solid0)
        s1 = s1j * j_phi
        s2 = s2j * j_phi * j_phi + s1j * j_phiphi
        phi2 = phi * phi
        k = self.kc * phi2 * phi / (solid * solid)
        k1 = self.kc * phi2 * (3.0 - phi) / (solid * solid * solid)
        value = solid * k * s1
        first = -k * s1 + solid * k1 * s1 + solid * k * s2
        return value, first

    def field(self, t, z):
        a, adot = self.loading(t)
        h = 1.0 - a
        return (z + (self.phi0 - a)) / h, h, adot

    def rhs(self, t, z):
        u, h, adot = self.field(t, z)
        dv, _ = self.diffusivity(u)
        if self.kind == "finite-volume":
            dl, dr, dd = self.dl, self.dr, self.dd
            ul, ur = u[:-1], u[1:]
            df = (dr * dv[:-1] + dl * dv[1:]) / dd
            grad = (ur - ul) / dd
            uf = (dr * ul + dl * ur) / dd
            v = adot * self.map
            g = np.empty(self.n + 1)
            g[0] = -adot
            g[-1] = 0.0
            g[1:-1] = -df * grad / h - v * uf
            r = -(g[1:] - g[:-1]) / self.vol
        else:
            grad = self.d1 @ u
            g = -dv * grad / h - adot * self.map * u
            g[0] = -adot
            g[-1] = 0.0
            r = -(self.d1 @ g)
        return r + adot

    def jac_parts(self, t, z):
        """Finite volumes: (diagonal, sub, super) of df/dz."""
        u, h, adot = self.field(t, z)
        dv, dd_u = self.diffusivity(u)
        dl, dr, dd = self.dl, self.dr, self.dd
        ul, ur = u[:-1], u[1:]
        df = (dr * dv[:-1] + dl * dv[1:]) / dd
        dfl = dr * dd_u[:-1] / dd
        dfr = dl * dd_u[1:] / dd
        grad = (ur - ul) / dd
        adv = -adot * self.map
        gl = -dfl * grad / h + df / (h * dd) + adv * dr / dd
        gr = -dfr * grad / h - df / (h * dd) + adv * dl / dd
        vol = self.vol
        # Face k (1..N-1) between cells l = k-1 and r = k: row l gets -dG/V_l, row r +dG/V_r.
        diag = np.zeros(self.n)
        diag[:-1] += -gl / vol[:-1]
        diag[1:] += gr / vol[1:]
        sup = -gr / vol[:-1]   # (l, r)
        sub = gl / vol[1:]     # (r, l)
        return diag / h, sub / h, sup / h

    def jac_sparse(self, t, z):
        diag, sub, sup = self.jac_parts(t, z)
        data = np.concatenate([diag, sub, sup])
        return sp.csc_matrix((data, (self.rows, self.cols)), shape=(self.n, self.n))

    def jac_banded(self, t, z):
        diag, sub, sup = self.jac_parts(t, z)
        packed = np.zeros((3, self.n))
        packed[0, 1:] = sup
        packed[1, :] = diag
        packed[2, :-1] = sub
        return packed

    def jac_dense(self, t, z):
        u, h, adot = self.field(t, z)
        dv, dd_u = self.diffusivity(u)
        grad = self.d1 @ u
        g_u = -dd_u * grad / h - adot * self.map
        g_g = -dv / h
        g_u[0] = g_u[-1] = 0.0
        g_g[0] = g_g[-1] = 0.0
        jac = -(self.d1 * g_u[None, :]) - self.d1 @ (g_g[:, None] * self.d1)
        return jac / h

    def piston_phi(self, t, z):
        u, _, _ = self.field(t, z)
        if self.kind == "chebyshev":
            return u[0]
        f = self.faces
        a = np.array([[1.0, 0.5 * (f[k] + f[k + 1]),
                       (f[k] ** 2 + f[k] * f[k + 1] + f[k + 1] ** 2) / 3.0] for k in range(3)])
        return np.linalg.solve(a, u[:3])[0]

    def name(self):
        return self.kind


def check(model):
    """Max relative differences of rhs and piston porosity against the Rust values."""
    worst_f, worst_phi = 0.0, 0.0
    for c in model.checks:
        z = np.array(c["z"])
        f_rust = np.array(c["f"])
        f = model.rhs(c["t"], z)
        scale = max(np.max(np.abs(f_rust)), 1e-300)
        worst_f = max(worst_f, np.max(np.abs(f - f_rust)) / scale)
        phi = model.piston_phi(c["t"], z)
        worst_phi = max(worst_phi, abs(phi - c["phi_piston"]) / abs(c["phi_piston"]))
    return worst_f, worst_phi


def check_jacobian(model):
    """Max relative difference of the analytic Jacobian from central differences at one state."""
    c = model.checks[1]
    t, z = c["t"], np.array(c["z"])
    jac = model.jac_sparse(t, z).toarray() if model.kind == "finite-volume" else model.jac_dense(t, z)
    fd = np.zeros_like(jac)
    for j in range(len(z)):
        dz = 1e-6 * max(1.0, abs(z[j]))
        zp, zm = z.copy(), z.copy()
        zp[j] += dz
        zm[j] -= dz
        fd[:, j] = (model.rhs(t, zp) - model.rhs(t, zm)) / (2.0 * dz)
    return np.max(np.abs(jac - fd)) / np.max(np.abs(fd))


def integrate(model, method, rtol):
    """One run: phi(a, t) at the samples of the last cycle and the counters."""
    period = model.period
    t_end = CYCLES * period
    atol = 1e-2 * rtol
    common = dict(rtol=rtol, atol=atol, max_step=period / 10.0)
    if method == "scipy-lsoda":
        if model.kind == "finite-volume":
            solver = LSODA(model.rhs, 0.0, model.z0, t_end, jac=model.jac_banded,
                           lband=1, uband=1, **common)
        else:
            solver = LSODA(model.rhs, 0.0, model.z0, t_end, jac=model.jac_dense, **common)
    else:
        cls = BDF if method == "scipy-bdf" else Radau
        jac = model.jac_sparse if model.kind == "finite-volume" else model.jac_dense
        solver = cls(model.rhs, 0.0, model.z0, t_end, jac=jac, **common)
    last = (CYCLES - 1) * period
    times = [last + period * k / (SAMPLES - 1) for k in range(SAMPLES)]
    phi = []
    steps = 0
    while solver.status == "running":
        t_old = solver.t
        message = solver.step()
        if solver.status == "failed":
            raise RuntimeError(f"{method} rtol={rtol}: {message}")
        steps += 1
        if solver.t >= last and len(phi) < SAMPLES:
            dense = solver.dense_output()
            while len(phi) < SAMPLES and times[len(phi)] <= solver.t * (1.0 + 1e-15):
                tk = times[len(phi)]
                zk = solver.y if tk >= solver.t else dense(max(tk, t_old))
                phi.append(model.piston_phi(tk, zk))
    if len(phi) < SAMPLES or not np.all(np.isfinite(phi)):
        # LSODA can run on with a non-finite state instead of failing (its stiff/non-stiff
        # switch at loose tolerance on Chebyshev 300): a failed run, not a point.
        raise RuntimeError(f"{method} rtol={rtol}: non-finite or missing samples")
    counters = dict(steps=steps, rhs_evals=solver.nfev, jacobian_evals=solver.njev,
                    factorizations=getattr(solver, "nlu", 0) or 0)
    return np.array(phi), counters


def read_reference(path):
    with open(path) as fh:
        rows = [line for line in fh if not line.startswith("#")]
    return np.array([float(r.split(",")[1]) for r in rows[1:]])


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--dir", required=True)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--systems", default="finite-volume_400,finite-volume_1600,chebyshev_300")
    p.add_argument("--rtols", default="1e-6,1e-7,1e-8")
    p.add_argument("--methods", default="scipy-bdf,scipy-radau,scipy-lsoda")
    args = p.parse_args()
    if args.runs < 1:
        print("scipy_peer: --runs must be at least 1", file=sys.stderr)
        return 2
    reference = read_reference(os.path.join(args.dir, "reference_figure2.csv"))
    print(f"# numpy {np.__version__}, scipy {scipy.__version__}", file=sys.stderr)
    records = []
    for name in args.systems.split(","):
        with open(os.path.join(args.dir, f"system_{name}.json")) as fh:
            model = Model(json.load(fh))
        worst_f, worst_phi = check(model)
        print(f"# {name}: rhs vs Rust max rel diff {worst_f:.2e}, piston phi {worst_phi:.2e}",
              file=sys.stderr)
        # Round-off of the differencing, relative to max |f|: finite volumes difference O(1)
        # face fluxes (a few eps); Chebyshev multiplies by D1 twice, whose norm ~ N^2 amplifies
        # the round-off of the fluxes (N^2 * 1e-14: 4e-11 at N = 64, 9e-10 at N = 300).
        bound = 1e-12 if model.kind == "finite-volume" else 1e-14 * model.n ** 2
        if not (worst_f < bound and worst_phi < 1e-13):
            print(f"scipy_peer: {name}: the numpy system differs from the Rust one", file=sys.stderr)
            return 1
        if model.n <= 400:
            print(f"# {name}: analytic Jacobian vs central differences {check_jacobian(model):.2e}",
                  file=sys.stderr)
        for method in args.methods.split(","):
            for rtol in [float(r) for r in args.rtols.split(",")]:
                seconds = []
                try:
                    for run in range(args.runs):
                        start = time.perf_counter()
                        phi, counters = integrate(model, method, rtol)
                        seconds.append(time.perf_counter() - start)
                        if run == 0:
                            rel = np.abs((phi - reference) / reference)
                            error_rms = float(np.sqrt(np.mean(rel * rel)))
                            error_max = float(np.max(rel))
                            first = counters
                except RuntimeError as e:
                    print(f"# {name} {method} rtol={rtol:g}: failed: {e}", file=sys.stderr)
                    continue
                row = [
                    "figure2", method, model.kind, model.n, f"{rtol:e}", f"{1e-2 * rtol:e}",
                    f"{error_rms:e}", f"{error_max:e}", f"{float(np.median(seconds)):e}",
                    args.runs, first["steps"], first["rhs_evals"], first["jacobian_evals"],
                    first["factorizations"],
                ]
                print(",".join(str(x) for x in row), file=sys.stderr)
                records.append(row)
    out = os.path.join(args.dir, "peer_scipy.csv")
    with open(out + ".tmp", "w", newline="") as fh:
        fh.write(HEADER + "\n")
        csv.writer(fh, lineterminator="\n").writerows(records)
    os.replace(out + ".tmp", out)
    print(f"wrote {out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
