"""Work-precision sets of the package's integrators on the shipped scenes.

In the spirit of DiffEqDevTools: every method at a ladder of tolerances (adaptive) or step
sizes (fixed step); the error is measured against a reference computed independently
(SciPy's own DOP853 implementation at rtol 1e-13, atol 1e-16, with the right-hand side
evaluated through the compiled ``equation.rhs``), at the final time and as the maximum over
the dense output ``t_eval``; the time is the minimum over repeated runs, the first call
(Numba compile or cache load) timed and reported apart (and among the runs: it is the
minimum only if it compiled nothing); a method that fails or refuses a case is a row with
its status and message, never dropped. dopri5 and dop853 run with each
interpolant (``SaveAt(interpolant=...)``): their own continuous extension and the cubic
Hermite one (no extra evaluations).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from enneper_sym import engine, equation
from enneper_sym import scene as scenes
from enneper_sym.integrators import ADAPTIVE, INTERPOLANTS, METHODS, SaveAt, solve

TOLERANCES = tuple(10.0 ** -k for k in range(3, 13))           # 1e-3 .. 1e-12
QUICK_TOLERANCES = (1e-3, 1e-5, 1e-7, 1e-9, 1e-11, 1e-12)
#: SciPy's Radau, stepped from Python, takes seconds a run at tight tolerances (at 1e-7,
#: 2 s of the 2 s spinning case: 12 s of the quick bench with its repeats).
QUICK_RADAU_TOLERANCES = (1e-3, 1e-5)
STEPS_PER_PERIOD = (8, 16, 32, 64, 128, 256, 512, 1024, 2048, 4096)
QUICK_STEPS_PER_PERIOD = (10, 30, 100, 300, 1000)
#: The spinning trajectory is chaotic: over the shipped 10 s the reference at rtol 1e-13 and
#: the same solve at rtol 1e-12 end 20 rad apart, so no error is resolved there. The
#: work-precision set uses the first SPINNING_DURATION s, where the reference is resolved.
SPINNING_DURATION = 3.0
SPINNING_NOTE = ("shortened from 10 s: chaotic (over 10 s the rtol 1e-13 and 1e-12 references "
                 "end 20 rad apart)")
REFERENCE = dict(method="DOP853", rtol=1e-13, atol=1e-16)
#: The methods whose outputs can come from either interpolant.
WITH_HERMITE = ("dopri5", "dop853")


@dataclass
class Case:
    """One trajectory problem: the scene it comes from and what solve() needs."""

    name: str
    scene: str
    effects: tuple
    y0: tuple
    t_span: tuple
    t_eval: np.ndarray
    period: float           # small-angle period 1/f0 (s), the unit of the fixed steps
    note: str = ""
    system: str = "pendulum"  # the integrator system the effects belong to


def case(scene_name: str, duration=None, label=None, undamped=False, sets=()) -> Case:
    """A Case from a shipped scene; ``duration`` (s) shortens it; ``undamped`` drops damping
    (so that the symplectic methods, which refuse damping, can be measured); ``sets``: more
    scene overrides (KEY=VALUE)."""
    sets = list(sets) + ([] if duration is None else [f"time.duration={duration!r}",
                                                      f"time.transient={0.25 * duration!r}"])
    s = scenes.load(scene_name, sets)
    effects = engine.effects_of(s)
    note = ""
    if undamped:
        effects = (effects[0], None) + tuple(effects[2:])
        note = "damping removed (conservative variant)"
    t_eval = engine.output_times(s)
    return Case(label or scene_name, scene_name, effects, (s.state["theta"], s.state["omega"]),
                (0.0, s.time["duration"]), t_eval, 1.0 / s.sheet.natural_frequency, note)


def cases(quick=False) -> list[Case]:
    """The free (aged, damped, and its undamped variant), spinning and bounded scenes."""
    short = (0.5, 2.0) if quick else (None, None)
    spinning = case("paper-spinning", 2.0 if quick else SPINNING_DURATION)
    spinning.note = SPINNING_NOTE
    return [case("paper-free-aged", short[0]),
            case("paper-free-aged", short[0], "paper-free-aged-undamped", undamped=True),
            spinning,
            case("paper-bounded", short[1])]


def numba_rhs(effects):
    """A solve_ivp right-hand side that calls the compiled, generated equation."""
    rhs = equation.rhs

    def fun(t, y):
        out = np.empty(2)
        rhs(t, y, effects, out)
        return out

    return fun


def reference(c: Case, window=None):
    """(theta on t_eval, seconds, self-check) from SciPy DOP853 at rtol 1e-13.

    The self-check is the max difference from the same solve at rtol 1e-12, atol 1e-15 (over
    the output times up to ``window``, if given): an estimate of the reference's own error
    (errors below it are not resolved).
    """
    from scipy.integrate import solve_ivp

    fun = numba_rhs(c.effects)
    start = time.perf_counter()
    ref = solve_ivp(fun, c.t_span, np.array(c.y0, float), t_eval=c.t_eval, **REFERENCE)
    seconds = time.perf_counter() - start
    if not ref.success:
        raise RuntimeError(f"reference failed on {c.name}: {ref.message}")
    check = solve_ivp(fun, c.t_span, np.array(c.y0, float), t_eval=c.t_eval,
                      method="DOP853", rtol=1e-12, atol=1e-15)
    return ref.y[0], seconds, errors(check.y[0], ref.y[0], c.t_eval, window)["err_resolved"]


def best_time(fn, repeats, budget=np.inf, min_time=0.0):
    """(first call s, min over it and the repeats s, last result): ``repeats`` repeats, more
    until they have taken ``min_time`` s (timeit's way: a few samples of a sub-millisecond
    call all catch some of a shared machine's stalls), none once over ``budget`` s. A first
    call that compiles (or loads the cache) is slower than the repeats, so not their
    minimum; one that does not is a sample like the others."""
    start = time.perf_counter()
    result = fn()
    first = time.perf_counter() - start
    best, spent, done = first, 0.0, 0
    while (done < repeats or spent < min_time) and spent <= budget:
        start = time.perf_counter()
        result = fn()
        dt = time.perf_counter() - start
        best, spent, done = min(best, dt), spent + dt, done + 1
    return first, best, result


def _settings(method, quick):
    if method in ADAPTIVE:
        quick_ladder = QUICK_RADAU_TOLERANCES if method == "radau" else QUICK_TOLERANCES
        return [("rtol", tol) for tol in (quick_ladder if quick else TOLERANCES)]
    return [("steps_per_period", n) for n in (QUICK_STEPS_PER_PERIOD if quick
                                              else STEPS_PER_PERIOD)]


def solver_label(method, interpolant="native"):
    return f"enneper_sym.{method}" + ("" if interpolant == "native" else f"+{interpolant}")


def errors(theta, theta_ref, t_eval, window=None):
    """err_final (at the last time), err_dense (max over the output times) and err_resolved
    (max over the output times up to ``window``, all of them without one)."""
    diff = np.abs(theta - theta_ref)
    inside = diff if window is None else diff[t_eval <= window]
    return dict(err_final=float(diff[-1]), err_dense=float(np.max(diff)),
                err_resolved=float(np.max(inside)))


def measure(c: Case, theta_ref, *, methods=METHODS, quick=False, repeats=3, settings=None,
            interpolants=None, window=None, min_time=0.0):
    """Rows (dicts) of the work-precision set of ``c``, one per method, interpolant and
    setting (``interpolants``: default both for WITH_HERMITE, the method's own otherwise;
    ``min_time``: see best_time)."""
    rows = []
    for method in methods:
        for interpolant in interpolants or (INTERPOLANTS if method in WITH_HERMITE
                                            else ("native",)):
            for kind, value in (settings or {}).get(method, _settings(method, quick)):
                rows.append(_row(c, theta_ref, method, interpolant, kind, value, repeats,
                                 window, min_time))
    return rows


def _row(c, theta_ref, method, interpolant, kind, value, repeats, window, min_time=0.0):
    row = dict(case=c.name, solver=solver_label(method, interpolant), method=method,
               interpolant=interpolant, setting=kind, value=value, status="ok", message="",
               nfev=0, first_s=math.nan, time_s=math.nan, compile_s=math.nan,
               err_final=math.nan, err_dense=math.nan, err_resolved=math.nan)
    if kind == "rtol":
        kw = dict(rtol=value, atol=value * 1e-3)
    else:
        kw = dict(dt=c.period / value)
    try:  # the output times validated in each timed call, as solve_ivp validates t_eval
        first, best, sol = best_time(
            lambda: solve(method, c.y0, c.t_span, save=SaveAt(c.t_eval, interpolant),
                          args=c.effects, system=c.system, **kw), repeats, budget=5.0,
            min_time=min_time)
    except ValueError as err:  # refused before running (e.g. symplectic + damping)
        row.update(status="refused", message=str(err))
        return row
    row.update(nfev=sol.nfev, first_s=first, time_s=best, compile_s=max(0.0, first - best))
    if not sol.success:
        row.update(status="failed", message=sol.message)
    elif not np.all(np.isfinite(sol.y[0])):
        row.update(status="failed", message="non-finite output")
    else:
        row.update(errors(sol.y[0], theta_ref, c.t_eval, window))
    return row


def run(quick=False, repeats=None, selected=None, log=print):
    """(rows, references) for every case; references: {case: (seconds, self-check)}."""
    repeats = repeats or (2 if quick else 3)
    rows, refs = [], {}
    for c in cases(quick):
        if selected and c.name not in selected:
            continue
        theta_ref, seconds, check = reference(c)
        refs[c.name] = dict(seconds=seconds, self_check=check, duration=c.t_span[1],
                            points=len(c.t_eval), note=c.note)
        log(f"  {c.name}: reference {seconds:.2f} s (self-check {check:.1e} rad)")
        rows += measure(c, theta_ref, quick=quick, repeats=repeats)
    return rows, refs
