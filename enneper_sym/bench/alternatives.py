"""The alternatives a user has: ``scipy.integrate.solve_ivp`` with a right-hand side that is
(a) ``sympy.lambdify(..., "numpy", cse=True)`` of the derivation's expressions (what a user
would write) or (b) the generated, compiled one (``equation.rhs``), against the package's own
compiled integrators. Same problem, same tolerances, same reference.
"""

from __future__ import annotations

import math

import numpy as np

from enneper_sym.bench.workprecision import best_time, numba_rhs

SCIPY_METHODS = ("RK45", "DOP853", "LSODA", "Radau")
OURS = {"RK45": "dopri5", "DOP853": "dop853"}


def pendulum_expressions():
    """(args, outputs) of the derivation's ``pendulum_rhs`` kernel (runs derive/dynamics.py,
    tens of seconds of SymPy: what a user would lambdify)."""
    from enneper_sym.derive import dynamics

    kernel = next(k for k in dynamics.derive().kernels if k.name == "pendulum_rhs")
    return tuple(kernel.args), tuple(kernel.outputs)


def lambdified_rhs(effects):
    """A solve_ivp right-hand side from sympy.lambdify (numpy, cse=True): no drive."""
    import sympy as sp

    if effects[2] is not None:
        raise ValueError("the lambdified alternative covers the undriven pendulum only")
    args, outputs = pendulum_expressions()
    lam = sp.lambdify(args, list(outputs), "numpy", cse=True)
    inertia, stiffness = float(effects[0][0]), float(effects[0][1])
    beta = 0.0 if effects[1] is None else float(effects[1][0])

    def fun(t, y):
        return lam(y[0], y[1], inertia, beta, stiffness)

    return fun


def measure(c, theta_ref, *, rtol=1e-8, atol=1e-11, repeats=3, budget=10.0):
    """Rows: solve_ivp(method) with each right-hand side, at (rtol, atol)."""
    from scipy.integrate import solve_ivp

    rows = []
    rhs = {"lambdify": lambdified_rhs(c.effects),
           "generated numba": numba_rhs(c.effects)}
    y0 = np.array(c.y0, float)
    for method in SCIPY_METHODS:
        for label, fun in rhs.items():
            row = dict(case=c.name, solver=f"solve_ivp.{method} + {label} rhs", method=method,
                       setting="rtol", value=rtol, status="ok", message="", nfev=0,
                       first_s=math.nan, time_s=math.nan, compile_s=math.nan,
                       err_final=math.nan, err_dense=math.nan)
            first, best, sol = best_time(
                lambda: solve_ivp(fun, c.t_span, y0, method=method, t_eval=c.t_eval,
                                  rtol=rtol, atol=atol), repeats, budget=budget)
            row.update(nfev=int(sol.nfev), first_s=first, time_s=best,
                       compile_s=max(0.0, first - best))
            if not sol.success:
                row.update(status="failed", message=sol.message)
            else:
                diff = np.abs(sol.y[0] - theta_ref)
                row.update(err_final=float(diff[-1]), err_dense=float(np.max(diff)))
            rows.append(row)
    return rows


def trajectory_ratio(alternative_rows, ours_rows, case_name, rtol=1e-8):
    """The 100x target: solve_ivp(DOP853) + lambdify rhs at ``rtol`` against the cheapest of
    our dop853 runs on the same case whose dense error is equal or smaller.

    Returns a dict (their time and error, ours, the ratio), or None if nothing qualifies.
    """
    theirs = next(r for r in alternative_rows if r["case"] == case_name
                  and r["solver"] == "solve_ivp.DOP853 + lambdify rhs" and r["value"] == rtol)
    ok = [r for r in ours_rows if r["case"] == case_name and r["method"] == "dop853"
          and r["status"] == "ok" and r["err_dense"] <= theirs["err_dense"]]
    same = [r for r in ours_rows if r["case"] == case_name and r["method"] == "dop853"
            and r["value"] == rtol and r["status"] == "ok"]
    out = dict(case=case_name, rtol=rtol, their_time_s=theirs["time_s"],
               their_err=theirs["err_dense"], ours_same_rtol=None, ours_equal_error=None)
    if same:
        out["ours_same_rtol"] = dict(rtol=same[0]["value"], time_s=same[0]["time_s"],
                                     err=same[0]["err_dense"],
                                     ratio=theirs["time_s"] / same[0]["time_s"])
    if ok:
        best = min(ok, key=lambda r: r["time_s"])
        out["ours_equal_error"] = dict(rtol=best["value"], time_s=best["time_s"],
                                       err=best["err_dense"],
                                       ratio=theirs["time_s"] / best["time_s"])
    return out
