"""The sweep's compiled loop: the points of a chunk in one parallel loop (numba prange),
each integrated by the emitted pendulum module's loops called from compiled code and
classified there, with no Python per point.

A point is what :func:`enneper_sym.engine.simulate` runs for its scene, with the same
records (``Control``, ``Save``, ``Events``: the same steps, bit for bit) and the same
classification: the regime counts the ``over_top`` events after the transient (terminal
at the SPINNING_CROSSINGS-th when only the label is asked for: the label is then decided),
the locking ratio is :func:`enneper_sym.analysis.least_squares_slope` of the samples at the
scene's output times after the transient, over pi f.

Inputs: ``points`` = (``y0`` (n, 2), the effects' parameter arrays ``elastic`` (n, 2),
``damping`` (n, 1) or None, ``drive`` (n, 17) or None, the tabulated drive as ``tables``
(flat; table j is ``tables[table_start[j]:table_start[j + 1]]``, or None) with
``table_start``, ``table_of`` (n,), the drive frequency ``f`` (n,) (NaN without a drive),
``rtol``, ``atol``, ``max_steps``, ``duration``, ``transient``, ``dt`` (n,)); ``setup`` =
(the terminal count, 0 or SPINNING_CROSSINGS; the over_top event as (component, level,
period) rows; the output times of the locking ratio, ragged the same way: ``t_evals``,
``t_eval_start``, ``t_eval_of``, empty without it; whether to compute it; ``settle``, rad,
0 for off). Results:
``out_i`` (n, 4) = status, nfev, nsteps, crossings after the transient; ``out_f`` (n, 2) =
where the run ended, locking ratio (NaN when not asked, failed, or fewer than MIN_SAMPLES
samples).

Settled points (``setup``'s last entry ``settle`` > 0, label only, a drive, an explicit
pair): the run pauses at each whole drive period k/f (the loop's exact pause, so its steps
are the single run's) and keeps the state there (the pair's own interpolant). When the
samples j and j - 1 both repeat the samples p periods before them (theta modulo 2 pi to
``settle`` rad, omega to ``settle`` 2 pi f rad/s), the later no worse than the earlier, for
some p <= SETTLE_LAGS, the point is
on a periodic orbit of p drive periods (the equation is periodic in time with the drive):
every crossing over the top of its last cycle recurs every p periods, so the crossings
after the transient up to the duration are those already counted and those recurrences,
and the run stops there with status SETTLED (crossings capped at the terminal count, as a
run that goes on would stop). Chaotic or quasi-periodic points never settle and run as
before. Whether a label so decided is the one the whole run gives is measured, not
assumed: the phase-diagram bench against references that run every point through.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numba.core import types
from numba.extending import overload

from enneper_sym import integrators
from enneper_sym.analysis import MIN_SAMPLES, least_squares_slope

_pendulum = integrators.module_of("pendulum")
RESULTS_INT = ("status", "nfev", "nsteps", "crossings")
RESULTS_FLOAT = ("t_end", "locking_ratio")
#: A settled point's status: its label decided on a periodic orbit (see the module doc).
SETTLED = 3
#: The longest period (in drive periods) a settled orbit is looked for at: the locking
#: ratios' denominators (analysis.locking_fraction) go to 8.
SETTLE_LAGS = 8


def _row(a, i):
    """Row i of an effect's parameters, or None for an effect not called for."""


@overload(_row)
def _row_typed(a, i):
    # Chosen by type, not by an `is None` branch (Numba types that as Optional(array)):
    # a point's effects then have the types of a single run's, so the sweep compiles the
    # single run's integrators (shared through the cache) with the absent effects compiled
    # out, not a copy of them that tests for None at every evaluation.
    if isinstance(a, types.NoneType):
        return lambda a, i: None
    return lambda a, i: a[i]


def _table(tables, table_start, table_of, f, i):
    """Point i's tabulated drive (its table, at its frequency), or None."""


@overload(_table)
def _table_typed(tables, table_start, table_of, f, i):
    if isinstance(tables, types.NoneType):
        return lambda tables, table_start, table_of, f, i: None

    def table(tables, table_start, table_of, f, i):
        j = table_of[i]
        out = tables[table_start[j]:table_start[j + 1]].copy()
        out[0] = f[i]
        return out
    return table


@numba.njit(cache=True, error_model="numpy")
def _inputs(i, points, setup):
    """(y0, effects, Control, Save, Events, n fixed steps) of point i, as the Python front
    builds them for its scene."""
    (y0, elastic, damping, drive, tables, table_start, table_of, f, rtol, atol, max_steps,
     duration, transient, dt) = points
    stop, ev, t_evals, t_eval_start, t_eval_of, _, _ = setup
    effects = (elastic[i], _row(damping, i), _row(drive, i),
               _table(tables, table_start, table_of, f, i))
    control = _pendulum.Control(rtol[i], atol[i], 0.0, np.inf, 0.0, max_steps[i])
    if t_eval_of.shape[0] == 0:
        t_eval = np.empty(0)
    else:
        j = t_eval_of[i]
        t_eval = t_evals[t_eval_start[j]:t_eval_start[j + 1]].copy()
    save = _pendulum.Save(t_eval, False, True)
    events = _pendulum.Events(ev[0].astype(np.int64), ev[1].copy(), ev[2].copy(),
                              np.full(1, stop, dtype=np.int64), np.full(1, transient[i]))
    # the fixed-step methods' equal steps, as the Python front cuts them
    steps = max(1, int(math.ceil(duration[i] / dt[i] * (1 - 1e-12)))) if dt[i] > 0 else 0
    return y0[i], effects, control, save, events, steps


@numba.njit(cache=True, error_model="numpy")
def _classify(res, i, points, setup, out_i, out_f):
    f, transient, locking = points[7], points[12], setup[5]
    out_i[i, 0] = res.status
    out_i[i, 1] = res.nfev
    out_i[i, 2] = res.nsteps
    count = 0
    for j in range(res.ev_t.shape[0]):
        if res.ev_kind[j] == 0 and res.ev_t[j] >= transient[i]:
            count += 1
    out_i[i, 3] = count
    out_f[i, 0] = res.t_final
    ratio = np.nan
    if locking and res.status >= 0 and res.t.shape[0] >= MIN_SAMPLES:
        theta = np.ascontiguousarray(res.y[:, 0])
        ratio = least_squares_slope(res.t, theta) / (math.pi * f[i])
    out_f[i, 1] = ratio


@numba.njit(cache=True, error_model="numpy")
def _deviation(samples, j, p, omega_scale):
    """How far sample j is from sample j - p: max(|d theta| modulo 2 pi, |d omega| /
    omega_scale), rad."""
    d = samples[j, 0] - samples[j - p, 0]
    d -= 2.0 * math.pi * round(d / (2.0 * math.pi))
    return max(abs(d), abs(samples[j, 1] - samples[j - p, 1]) / omega_scale)


@numba.njit(cache=True, error_model="numpy")
def _period_of(samples, j, settle, omega_scale):
    """The least lag p <= SETTLE_LAGS at which samples j and j - 1 both repeat to settle,
    the later no worse than the earlier (a small deviation that grows, near an unstable
    orbit, is not settled), or 0."""
    for p in range(1, min(SETTLE_LAGS, j - 1) + 1):
        now = _deviation(samples, j, p, omega_scale)
        before = _deviation(samples, j - 1, p, omega_scale)
        if now <= settle and before <= settle and now <= before:
            return p
    return 0


@numba.njit(cache=True, error_model="numpy")
def _recurrences(crossings, n, t_sample, cycle, t_end, transient, duration):
    """How many times the crossings of the last cycle (t_sample - cycle, t_sample] recur
    after t_end (where the run stopped: later ones are not counted yet), at or after the
    transient and up to the duration, every cycle."""
    count = 0
    for j in range(n):
        c = crossings[j]
        if c <= t_sample - cycle or c > t_sample:
            continue
        first = max(1, math.floor((t_end - c) / cycle) + 1, math.ceil((transient - c) / cycle))
        last = math.floor((duration - c) / cycle)
        count += max(0, last - first + 1)
    return count


@numba.njit(cache=True, error_model="numpy")
def _settled(tab, i, points, setup, out_i, out_f):
    """Point i run in drive periods until it settles on a periodic orbit or ends."""
    y0, effects, _, _, _, _ = _inputs(i, points, setup)
    f, rtol, atol, max_steps = points[7][i], points[8][i], points[9][i], points[10][i]
    duration, transient = points[11][i], points[12][i]
    stop, ev, settle = setup[0], setup[1], setup[6]
    period = 1.0 / f
    n_samples = int(math.floor(duration * f * (1.0 + 1e-12)))
    times = np.arange(1, n_samples + 1) * period
    samples = np.empty((n_samples + 1, 2))
    samples[0] = y0
    crossings = np.empty(16)
    n_cross, after, nfev, nsteps, k = 0, 0, 0, 0, 0
    y, t, h, err_old = y0.copy(), 0.0, 0.0, 1e-4
    omega_scale = 2.0 * math.pi * f
    while True:
        control = _pendulum.Control(rtol, atol, 0.0, np.inf, 0.0, max_steps - nsteps)
        save = _pendulum.Save(times[k:].copy(), False, True)
        events = _pendulum.Events(ev[0].astype(np.int64), ev[1].copy(), ev[2].copy(),
                                  np.full(1, stop - after, dtype=np.int64), np.full(1, transient))
        t_pause = times[k] if k < n_samples else np.inf
        res = _pendulum.adaptive_erk(tab, y, t, duration, t_pause, h, err_old, control, save,
                                     events, effects)
        nfev += res.nfev
        nsteps += res.nsteps
        for j in range(res.ev_t.shape[0]):
            if res.ev_kind[j] == 0:
                if n_cross == crossings.shape[0]:
                    crossings = np.concatenate((crossings, np.empty(n_cross)))
                crossings[n_cross] = res.ev_t[j]
                n_cross += 1
                if res.ev_t[j] >= transient:
                    after += 1
        y, t, h, err_old = res.y_final, res.t_final, res.h_next, res.err_old
        status, p = res.status, 0
        for j in range(res.t.shape[0]):
            samples[k + 1] = res.y[j]
            k += 1
            if p == 0:
                p = _period_of(samples, k, settle, omega_scale)
        if status == _pendulum.STATUS_PAUSED and p > 0:
            ahead = _recurrences(crossings, n_cross, k * period, p * period, t, transient,
                                 duration)
            after, status = min(after + ahead, stop), SETTLED
        if status != _pendulum.STATUS_PAUSED:
            break
    out_i[i, 0] = status
    out_i[i, 1] = nfev
    out_i[i, 2] = nsteps
    out_i[i, 3] = after
    out_f[i, 0] = t
    out_f[i, 1] = np.nan


@numba.njit(cache=True, error_model="numpy", parallel=True)
def adaptive(tab, points, setup, out_i, out_f):
    """The explicit embedded pairs (dopri5, dop853): adaptive_erk per point (settled
    points in drive periods, see the module doc)."""
    settle = setup[6] > 0.0 and setup[0] > 0
    for i in numba.prange(out_i.shape[0]):
        if settle and points[7][i] > 0.0:
            _settled(tab, i, points, setup, out_i, out_f)
            continue
        y0, effects, control, save, events, _ = _inputs(i, points, setup)
        res = _pendulum.adaptive_erk(tab, y0, 0.0, points[11][i], np.inf, 0.0, 1e-4, control,
                                     save, events, effects)
        _classify(res, i, points, setup, out_i, out_f)


@numba.njit(cache=True, error_model="numpy", parallel=True)
def implicit(tab, points, setup, out_i, out_f):
    """The L-stable SDIRK pair (sdirk4): sdirk per point."""
    for i in numba.prange(out_i.shape[0]):
        y0, effects, control, save, events, _ = _inputs(i, points, setup)
        res = _pendulum.sdirk(tab, y0, 0.0, points[11][i], np.inf, 0.0, 1e-4, control, save,
                              events, effects)
        _classify(res, i, points, setup, out_i, out_f)


@numba.njit(cache=True, error_model="numpy", parallel=True)
def fixed(tab, points, setup, out_i, out_f):
    """Classical RK4 with fixed steps dt: fixed_erk per point."""
    for i in numba.prange(out_i.shape[0]):
        y0, effects, _, save, events, n = _inputs(i, points, setup)
        res = _pendulum.fixed_erk(tab, y0, 0.0, points[11][i], n, 0, n, points[10][i], save,
                                  events, effects)
        _classify(res, i, points, setup, out_i, out_f)


@numba.njit(cache=True, error_model="numpy", parallel=True)
def symplectic(tab, points, setup, out_i, out_f):
    """The splittings (verlet, yoshida4) of a conservative scene: splitting per point."""
    for i in numba.prange(out_i.shape[0]):
        y0, effects, _, save, events, n = _inputs(i, points, setup)
        res = _pendulum.splitting(tab, y0, 0.0, points[11][i], n, 0, n, points[10][i], save,
                                  events, effects)
        _classify(res, i, points, setup, out_i, out_f)


#: The kernel of each compiled method.
KERNELS = {"dopri5": adaptive, "dop853": adaptive, "sdirk4": implicit, "rk4": fixed,
           "verlet": symplectic, "yoshida4": symplectic}


def _guard():
    import sys

    from enneper_sym import _cache_guard, analysis, drive_table, equation

    _cache_guard.guard("sweep_kernel", _cache_guard.dispatchers_of(sys.modules[__name__]),
                       [__file__, _pendulum.__file__, analysis.__file__, equation.__file__,
                        drive_table.__file__, *_cache_guard.generated_sources()])


_guard()
