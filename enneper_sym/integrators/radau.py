"""SciPy's Radau IIA (order 5) on a system's compiled right-hand side, stepped from Python.

The one integrator here that is not compiled: a cross-check for the stiff systems (the
compiled implicit method is ``sdirk4``). SciPy's ``Radau`` solver is stepped one accepted
step at a time so that ``max_steps``, the output at t_eval, the events (located on its dense
output by Brent's method; terminal ones end the run) and the progress bar work as for every
other method. Statuses
are honest: SciPy's own failure message is reported with status -5 (or -2 when it is a
step-size underflow), a non-finite state with -3. Its Jacobian is SciPy's
finite-difference one; its counters nfev, njev, nlu are SciPy's.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import Radau
from scipy.optimize import brentq

from . import _core

UNDERFLOW = "step size is too small"


def solve_radau(run, bar):
    """(Result record, message or None) of ``run`` (see integrators._Run) by SciPy's Radau."""
    module, args, n = run.module, run.args, run.spec.size
    out = np.empty(n)

    def fun(t, y):
        module.rhs(t, np.ascontiguousarray(y), args, out)
        return out.copy()

    control = run.control
    if not (np.all(np.isfinite(run.y0)) and np.all(np.isfinite(fun(run.t0, run.y0)))):
        empty = np.empty(0)
        return _core.Result(empty, np.empty((0, n)), _core.STATUS_NONFINITE, 1, 0, 0, 0, 0,
                            run.t0, run.y0.copy(), 0.0, 0.0, empty, np.empty((0, n)),
                            np.empty(0, dtype=np.int64), np.empty(0, dtype=np.int64)), None
    solver = Radau(fun, run.t0, run.y0, run.t1, rtol=max(control.rtol, 100 * _core.EPS),
                   atol=control.atol, max_step=control.max_step,
                   first_step=control.first_step)
    t_eval = run.save.t
    ts, ys = ([run.t0], [run.y0.copy()]) if t_eval is None else ([], [])
    i_eval = 0
    if t_eval is not None:
        while i_eval < t_eval.size and t_eval[i_eval] <= run.t0:
            ts.append(t_eval[i_eval])
            ys.append(run.y0.copy())
            i_eval += 1
    events = [], [], [], []
    seen = np.zeros(run.events.terminal.shape[0], dtype=np.int64)
    status, message, steps = _core.STATUS_SUCCESS, None, 0
    while solver.status == "running":
        if steps >= run.max_steps:
            status = _core.STATUS_MAX_STEPS
            break
        t_old, y_old = solver.t, solver.y.copy()
        failure = solver.step()
        if solver.status == "failed":
            status = (_core.STATUS_STEP_UNDERFLOW if UNDERFLOW in (failure or "")
                      else -5)
            message = None if status == _core.STATUS_STEP_UNDERFLOW else \
                f"SciPy's Radau failed: {failure}"
            break
        steps += 1
        if not np.all(np.isfinite(solver.y)):
            status = _core.STATUS_NONFINITE
            break
        dense = solver.dense_output()
        first = len(events[0])
        _locate(run.events, t_old, solver.t, y_old, solver.y, dense, events)
        t_end, y_end = solver.t, solver.y.copy()
        if len(events[0]) > first and _terminal(run.events, events, first, seen):
            status, t_end, y_end = _core.STATUS_EVENT, events[0][-1], events[1][-1]
        if t_eval is None:
            ts.append(t_end)
            ys.append(y_end)
        else:
            while i_eval < t_eval.size and t_eval[i_eval] <= t_end:
                ts.append(t_eval[i_eval])
                ys.append(dense(t_eval[i_eval]))
                i_eval += 1
        if status == _core.STATUS_EVENT:
            break
        if bar is not None:
            bar.update(solver.t - run.t0 - bar.n)
    if bar is not None:
        bar.close()
    if status != _core.STATUS_EVENT:
        t_end, y_end = solver.t, solver.y.copy()
    ev_t, ev_y, ev_kind, ev_dir = events
    result = _core.Result(
        np.array(ts, dtype=float), np.array(ys, dtype=float).reshape(-1, n), status,
        solver.nfev, steps, 0, solver.njev, solver.nlu, float(t_end), y_end, 0.0,
        0.0, np.array(ev_t, dtype=float), np.array(ev_y, dtype=float).reshape(-1, n),
        np.array(ev_kind, dtype=np.int64), np.array(ev_dir, dtype=np.int64))
    return result, message


def _locate(spec, t_old, t_new, y_old, y_new, dense, events):
    """Append the events inside the step (same conventions as the compiled loops)."""
    for k in range(spec.component.shape[0]):
        comp, level, period = int(spec.component[k]), spec.level[k], spec.period[k]
        if period == 0.0:
            levels = [level]
        else:  # candidates around the step's range; the sign test keeps the crossed ones
            lo, hi = sorted(((y_old[comp] - level) / period, (y_new[comp] - level) / period))
            levels = [level + period * j for j in range(int(np.floor(lo)),
                                                        int(np.ceil(hi)) + 1)]
            if y_new[comp] < y_old[comp]:
                levels = levels[::-1]
        for lv in levels:
            a, b = y_old[comp] - lv, y_new[comp] - lv
            if not ((a < 0 <= b) or (a > 0 >= b)):
                continue
            t = t_new if b == 0 else brentq(lambda s: dense(s)[comp] - lv, t_old, t_new,
                                            xtol=4 * _core.EPS * max(1.0, abs(t_new)))
            events[0].append(t)
            events[1].append(dense(t))
            events[2].append(k)
            events[3].append(1 if b > a else -1)


def _terminal(spec, events, first, seen):
    """Whether a terminal event ends the run in this step (its records from ``first``): as
    the compiled loops' ``terminal_stop``, the stopping record is left last, nothing after
    it in time kept."""
    ev_t, ev_y, ev_kind, ev_dir = events
    stop = None
    for k in range(spec.terminal.shape[0]):
        if spec.terminal[k] <= 0:
            continue
        count = seen[k]
        for j in range(first, len(ev_t)):
            if ev_kind[j] == k and ev_t[j] >= spec.t_after[k]:
                count += 1
                if count == spec.terminal[k]:
                    if stop is None or ev_t[j] < ev_t[stop]:
                        stop = j
                    break
    if stop is None:
        for j in range(first, len(ev_t)):
            seen[ev_kind[j]] += ev_t[j] >= spec.t_after[ev_kind[j]]
        return False
    keep = [j for j in range(first, len(ev_t)) if j != stop and ev_t[j] <= ev_t[stop]] + [stop]
    for column in events:
        column[first:] = [column[j] for j in keep]
    return True
