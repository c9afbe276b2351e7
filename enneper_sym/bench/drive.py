"""The tabulated drive against the exact one: torque error against cost per evaluation, and
the trajectories it gives.

For each drive_tolerance: the pieces the table needs and its measured error (relative to
max |Q|, :mod:`enneper_sym.drive_table`), the time to build it, the cost of one evaluation
of the whole right-hand side (``equation.rhs``, a compiled loop over 10^6 states, minimum
of repeats, process time) with the table and with the generated exact torque, and the
largest difference in theta from the exact drive over paper-bounded (10 s, not chaotic)
and the first 3 s of paper-spinning, both at rtol 1e-11.
"""

from __future__ import annotations

import time

import numba
import numpy as np

from enneper_sym import engine, equation, scene

TOLERANCES = (1e-4, 1e-6, 1e-8, 1e-10, 1e-12)
QUICK_TOLERANCES = (1e-6, 1e-9, 1e-12)
EVALUATIONS = 10**6
TRAJECTORIES = (("paper-bounded", None), ("paper-spinning", 3.0))
TIGHT = ["solver.rtol=1e-11", "solver.atol=1e-13"]


@numba.njit(error_model="numpy")  # not cached: a benchmark's loop
def _evaluate(effects, n):
    out = np.empty(2)
    y = np.empty(2)
    acc = 0.0
    for i in range(n):
        y[0] = 1e-3 * i
        y[1] = 0.3
        equation.rhs(1e-4 * i, y, effects, out)
        acc += out[1]
    return acc


def ns_per_evaluation(effects, repeats=5) -> float:
    _evaluate(effects, 10)
    best = np.inf
    for _ in range(repeats):
        start = time.process_time()
        _evaluate(effects, EVALUATIONS)
        best = min(best, time.process_time() - start)
    return 1e9 * best / EVALUATIONS


def _theta(name, duration, sets):
    extra = [] if duration is None else [f"time.duration={duration!r}",
                                         f"time.transient={duration / 4!r}"]
    return engine.simulate(scene.load(name, TIGHT + extra + sets)).theta


def run(quick=False, repeats=3) -> dict:
    s = scene.load("paper-phase-diagram", ['effects.magnet.drive_model="exact"'])
    elastic, damping = (s.sheet.inertia, s.sheet.stiffness), (s.sheet.damping,)
    drive = engine.effects_of(s)[2]
    exact_ns = ns_per_evaluation(equation.make_effects(elastic, damping, drive=drive), repeats)
    free_ns = ns_per_evaluation(equation.make_effects(elastic, damping), repeats)
    exact = {name: _theta(name, duration, []) for name, duration in TRAJECTORIES}
    rows = []
    for tol in QUICK_TOLERANCES if quick else TOLERANCES:
        start = time.perf_counter()
        table = engine.tabulate(drive, tol)
        build = time.perf_counter() - start
        row = dict(tolerance=tol, pieces=table.intervals, error=table.error,
                   build_ms=1e3 * build, table_kb=table.array.nbytes / 1024,
                   ns=ns_per_evaluation(equation.make_effects(elastic, damping,
                                                              drive_table=table.array),
                                        repeats))
        sets = ['effects.magnet.drive_model="tabulated"', f"effects.magnet.drive_tolerance={tol!r}"]
        for name, duration in TRAJECTORIES:
            row[f"dtheta_{name}"] = float(np.max(np.abs(_theta(name, duration, sets)
                                                        - exact[name])))
        rows.append(row)
    return dict(rows=rows, exact_ns=exact_ns, free_ns=free_ns)
