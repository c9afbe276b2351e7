"""The run-time cost of each effect: the same trajectory loop with effects added one by one.

Fixed-step RK4 with the same number of steps for every combination, so the time per step
is the cost of the right-hand side the combination compiles in. Time is the minimum over
repeats; the first call (compile, or load from Numba's cache) is reported apart.
"""

from __future__ import annotations

import time

import numpy as np

from enneper_sym import equation as E
from enneper_sym.integrators import solve


def _drive():
    values = dict(f=4.0, r_m=0.04, phi_m=0.0, theta_bar=0.0, c=0.7, R=0.05, d=0.05,
                  m1=0.05, m2=1.0, mu0=4e-7 * np.pi, a_h=1.0, a_t=0.0, a_z=0.0,
                  b_h=0.0, b_t=0.0, b_z=1.0)
    return E.drive_parameters("normal", **values)


def combinations():
    """(label, effects) from the elastic restoring alone up to every effect (shaking and
    gravity are derived not to act on theta: nothing of theirs is compiled)."""
    elastic = [2e-6, 3e-4]
    rows = [("elastic", E.make_effects(elastic)),
            ("elastic+damping", E.make_effects(elastic, damping=[1e-8]))]
    rows.append(("elastic+damping+drive", E.make_effects(elastic, damping=[1e-8], drive=_drive())))
    return rows


def compare(steps=200_000, repeats=5, method="rk4"):
    """Rows (label, first call s, best s, ns per step, ns per rhs evaluation)."""
    rows = []
    t1 = 1.0
    dt = t1 / steps
    for label, effects in combinations():
        kw = dict(args=effects, t_eval=[t1])
        if method == "rk4":
            kw["dt"] = dt
        else:
            kw.update(rtol=1e10, atol=1e10, first_step=dt, max_step=dt)
        start = time.perf_counter()
        sol = solve(method, [0.3, 0.0], (0.0, t1), **kw)
        first = time.perf_counter() - start
        best = np.inf
        for _ in range(repeats):
            start = time.perf_counter()
            sol = solve(method, [0.3, 0.0], (0.0, t1), **kw)
            best = min(best, time.perf_counter() - start)
        rows.append((label, first, best, 1e9 * best / sol.nsteps, 1e9 * best / sol.nfev))
    return rows


def main(steps=200_000, repeats=5, method="rk4"):
    print(f"{method}, {steps} steps, best of {repeats}")
    print(f"{'effects':40s} {'first call s':>12s} {'best s':>9s} {'ns/step':>9s} {'ns/rhs':>8s}")
    for label, first, best, per_step, per_rhs in compare(steps, repeats, method):
        print(f"{label:40s} {first:12.3f} {best:9.4f} {per_step:9.1f} {per_rhs:8.1f}")


if __name__ == "__main__":
    main()
