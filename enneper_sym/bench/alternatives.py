"""The alternatives a user has, and the trajectory target.

``scipy.integrate.solve_ivp`` with a right-hand side that is (a) ``sympy.lambdify(...,
"numpy", cse=True)`` of the derivations' expressions (what a user would write: the
``pendulum_rhs`` kernel's outputs, plus the ``dipole_torque`` kernel's for a driven scene)
or (b) the generated, compiled one (``equation.rhs``), against the package's own compiled
integrators, dop853 with either interpolant (its own 7th-order continuous extension and
the cubic Hermite one). Same problem, same output times, same tolerances, the error of
every run measured against the same independent reference at the output times.
"""

from __future__ import annotations

import math

import numpy as np

from enneper_sym.bench.workprecision import INTERPOLANTS, best_time, errors, numba_rhs

SCIPY_METHODS = ("RK45", "DOP853", "LSODA", "Radau")
#: --quick: without Radau (1.6 s a run on the free scene, 16 s with its repeats)
QUICK_SCIPY_METHODS = SCIPY_METHODS[:3]
OURS = {"RK45": "dopri5", "DOP853": "dop853"}
#: The trajectory target's scenes at their shipped durations (paper-free-aged 2 s,
#: paper-spinning 10 s); the spinning one is chaotic, so its errors are compared over the
#: first SPINNING_DURATION s, which the reference resolves (workprecision.SPINNING_NOTE).
TRAJECTORIES = ("paper-free-aged", "paper-spinning")
#: --quick: the free scene only (the driven one needs the dipole torque's SymPy derivation
#: to lambdify, ~15 s of the quick bench's 90 s)
QUICK_TRAJECTORIES = TRAJECTORIES[:1]
#: Our dop853 tolerances for the equal-error comparison: half decades, rtol 1e-6 .. 1e-12.
LADDER = tuple(10.0 ** (-k / 2) for k in range(12, 25))
QUICK_LADDER = LADDER[::2]
#: Both sides of the trajectory target sample each timing for at least this long (s): ours
#: take 0.1-0.3 ms, and six samples of that (the earlier rule) were all slow ones in a run
#: where 1000 in a row gave a third less.
TARGET_MIN_TIME = 0.2


_RECORDS: dict = {}


def records(names):
    """The derivation records a user would lambdify, by registry name ("magnet",
    "magnet_radial"): seconds of SymPy each, so derived once per process (the missing
    ones in parallel processes)."""
    from enneper_sym.derive import build

    missing = [n for n in names if n not in _RECORDS]
    if missing:
        _RECORDS.update({n: out[4] for n, out in build.run_all(missing, keep=True).items()})
    return {n: _RECORDS[n] for n in names}


def pendulum_expressions():
    """(args, outputs) of the derivation's ``pendulum_rhs`` kernel: theta' = omega and the
    acceleration derive/dynamics.py solves from Euler-Lagrange with Rayleigh dissipation
    (its equation-of-motion step; the rest of that derivation, the plate's integrals, takes
    tens of seconds and is not needed here: tests/test_kernels.py checks the two agree)."""
    from enneper_sym.derive import dynamics as d

    return (d.theta, d.omega, d.I_s, d.beta_s, d.k_s), (d.omega, d._equation_of_motion([]))


def _kernel(record, name):
    return next(k for k in record.kernels if k.name == name)


def _torque_record(drive):
    return "magnet" if drive[-1] == 0.0 else "magnet_radial"  # the moment entry


def lambdified_rhs(effects):
    """A solve_ivp right-hand side from sympy.lambdify (numpy, cse=True) of the derivations'
    expressions: the pendulum, and the dipole torque over the inertia if the drive is on."""
    import sympy as sp

    drive = effects[2]
    args, outputs = pendulum_expressions()
    lam = sp.lambdify(args, list(outputs), "numpy", cse=True)
    inertia, stiffness = float(effects[0][0]), float(effects[0][1])
    beta = 0.0 if effects[1] is None else float(effects[1][0])
    if drive is None:
        def fun(t, y):
            return lam(y[0], y[1], inertia, beta, stiffness)

        return fun
    moment = _torque_record(drive)
    torque = _kernel(records((moment,))[moment], "dipole_torque")
    q = sp.lambdify(torque.symbols, torque.outputs[0], "numpy", cse=True)
    p = [float(v) for v in drive[:-1]]  # the torque's parameters (the last entry: moment)

    def driven(t, y):
        dtheta, domega = lam(y[0], y[1], inertia, beta, stiffness)
        return [dtheta, domega + q(y[0], t, *p) / inertia]

    return driven


def measure(c, theta_ref, *, rtol=1e-8, atol=1e-11, repeats=3, budget=10.0,
            methods=SCIPY_METHODS, window=None, min_time=0.0):
    """Rows: solve_ivp(method) with each right-hand side, at (rtol, atol); ``min_time``:
    see workprecision.best_time."""
    from scipy.integrate import solve_ivp

    rows = []
    rhs = {"lambdify": lambdified_rhs(c.effects),
           "generated numba": numba_rhs(c.effects)}
    y0 = np.array(c.y0, float)
    for method in methods:
        for label, fun in rhs.items():
            row = dict(case=c.name, solver=f"solve_ivp.{method} + {label} rhs", method=method,
                       interpolant="scipy", setting="rtol", value=rtol, status="ok",
                       message="", nfev=0, first_s=math.nan, time_s=math.nan,
                       compile_s=math.nan, err_final=math.nan, err_dense=math.nan,
                       err_resolved=math.nan)
            first, best, sol = best_time(
                lambda: solve_ivp(fun, c.t_span, y0, method=method, t_eval=c.t_eval,
                                  rtol=rtol, atol=atol), repeats, budget=budget,
                min_time=min_time)
            row.update(nfev=int(sol.nfev), first_s=first, time_s=best,
                       compile_s=max(0.0, first - best))
            if not sol.success:
                row.update(status="failed", message=sol.message)
            else:
                row.update(errors(sol.y[0], theta_ref, c.t_eval, window))
            rows.append(row)
    return rows


def trajectory_ratio(alternative_rows, ours_rows, case_name, rtol=1e-8, window=None,
                     alternative_case=None):
    """The 100x target: solve_ivp(DOP853) + lambdify rhs at ``rtol`` (on
    ``alternative_case``, default the same case: the exact drive of a tabulated one) against
    the cheapest of our dop853 runs on the case (either interpolant) whose error is equal or
    smaller; the error is the max over the output times (up to ``window``, see TRAJECTORIES).

    Returns a dict (their time and error, ours at the same rtol per interpolant, ours at
    equal or smaller error, the ratios), ``ours_equal_error`` None if nothing qualifies.
    """
    theirs = next(r for r in alternative_rows if r["case"] == (alternative_case or case_name)
                  and r["solver"] == "solve_ivp.DOP853 + lambdify rhs" and r["value"] == rtol)
    mine = [r for r in ours_rows if r["case"] == case_name and r["method"] == "dop853"
            and r["status"] == "ok"]

    def entry(r):
        return dict(rtol=r["value"], interpolant=r["interpolant"], time_s=r["time_s"],
                    err=r["err_resolved"], nfev=r["nfev"],
                    ratio=theirs["time_s"] / r["time_s"])

    same = {r["interpolant"]: entry(r) for r in mine if math.isclose(r["value"], rtol)}
    ok = [r for r in mine if r["err_resolved"] <= theirs["err_resolved"]]
    return dict(case=case_name, alternative_case=theirs["case"], rtol=rtol, window=window,
                duration=theirs.get("duration"),
                their_time_s=theirs["time_s"], their_err=theirs["err_resolved"],
                their_nfev=theirs["nfev"], ours_same_rtol=same,
                ours_equal_error=entry(min(ok, key=lambda r: r["time_s"])) if ok else None)


def trajectories(quick=False, repeats=3, log=print, scenes=None):
    """The trajectory target on each scene (and drive model): (rows, ratios)."""
    from enneper_sym.bench import workprecision

    scenes = scenes or (QUICK_TRAJECTORIES if quick else TRAJECTORIES)
    cases = []
    for name in scenes:
        duration = None
        if quick and name == "paper-spinning":
            duration = 2.0
        for model in drive_models(name):
            sets = [] if model == "exact" else [f"effects.magnet.drive_model={model}"]
            c = workprecision.case(name, duration, sets=sets)
            c.name = name if model == "exact" else f"{name} ({model} drive)"
            cases.append(c)
    needed = sorted({_torque_record(c.effects[2]) for c in cases
                     if c.effects[2] is not None and c.name == c.scene})
    if needed:
        log(f"  deriving the torque a user would lambdify: {', '.join(needed)} ...")
        records(needed)
    rows, ratios = [], []
    for c in cases:
        window = (workprecision.SPINNING_DURATION
                  if c.name.startswith("paper-spinning") and c.t_span[1] > 3.0 else None)
        theirs = []
        if c.name == c.scene:  # the exact drive: the reference and the user's alternative
            theta_ref, _, check = workprecision.reference(c, window)
            log(f"  {c.name} ({c.t_span[1]:g} s): reference self-check {check:.1e} rad")
            exact = theirs = measure(c, theta_ref, rtol=1e-8, atol=1e-11, repeats=repeats,
                                     methods=("DOP853",), window=window,
                                     min_time=TARGET_MIN_TIME)
        # a cheaper drive model answers the same question: its errors against the exact
        # drive's reference, its time against the same alternative (drive_models: exact first)
        ladder = QUICK_LADDER if quick else LADDER
        ours = workprecision.measure(c, theta_ref, methods=("dop853",), repeats=max(repeats, 5),
                                     settings={"dop853": [("rtol", v) for v in ladder]},
                                     interpolants=INTERPOLANTS, window=window,
                                     min_time=TARGET_MIN_TIME)
        for r in theirs + ours:
            r.update(duration=c.t_span[1], window=window)
        rows += theirs + ours
        ratios.append(trajectory_ratio(exact, ours, c.name, window=window,
                                       alternative_case=c.scene))
    return rows, ratios


def drive_models(scene_name):
    """The drive models to measure a scene with: "exact", and "tabulated" once the scene
    schema offers ``effects.magnet.drive_model`` (issue 13's cheaper drive) and the scene is
    driven."""
    from enneper_sym import scene as scenes

    s = scenes.load(scene_name)
    if "magnet" in s.effects and "drive_model" in scenes.SCHEMA["magnet"]:
        return ("exact", "tabulated")
    return ("exact",)
