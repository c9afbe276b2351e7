"""The forced Mathieu equation of the small-angle drive (derive/mathieu.py): the compiled integrator loops.

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Template: enneper_sym/integrators/template.py, inlining enneper_sym/integrators/_core.py; see the template for the methods.
Sources sha256: 47514ae07a16196f (enneper_sym/integrators/_core.py, enneper_sym/integrators/_tableaus.py, enneper_sym/integrators/template.py, generated/mathieu.py)
"""


import math
from collections import namedtuple

import numba
import numpy as np


# system binding (mathieu)
from enneper_sym.generated.mathieu import MATHIEU_SYSTEM_SIZE as N_STATE
from enneper_sym.generated.mathieu import mathieu_system as rhs


# ---- inlined from enneper_sym/integrators/_core.py
STATUS_SUCCESS = 0
STATUS_PAUSED = 1
STATUS_EVENT = 2
STATUS_MAX_STEPS = -1
STATUS_STEP_UNDERFLOW = -2
STATUS_NONFINITE = -3
STATUS_NEWTON = -4

EPS = np.finfo(np.float64).eps

Control = namedtuple("Control", "rtol atol first_step max_step pi_beta max_steps")
Save = namedtuple("Save", "t_eval steps native")
Events = namedtuple("Events", "component level period terminal t_after")
Result = namedtuple("Result", "t y status nfev nsteps nrejected njev nlu t_final y_final "
                              "h_next err_old ev_t ev_y ev_kind ev_dir")


# inlined into its callers (Numba's IR): a call passes each array as seven values, and at
# one call per output point and component that was 2/3 of writing t_eval (13 -> 5 ns a
# point of a two-component state, the same values bit for bit)
@numba.njit(cache=True, error_model="numpy", _nrt=False, inline="always")
def interp_component(x, y_old, F, m, comp):
    """One component of the Hairer-form interpolant at x (m coefficient rows in F):
    y_old + x (F0 + (1-x) (F1 + x (F2 + (1-x) (F3 + ...)))), innermost first, the rows in
    pairs (no parity test per row)."""
    x1 = 1.0 - x
    i = m - 1
    acc = 0.0
    if i % 2 == 1:
        acc = F[i, comp] * x1
        i -= 1
    while i > 0:
        acc = ((acc + F[i, comp]) * x + F[i - 1, comp]) * x1
        i -= 2
    return y_old[comp] + (acc + F[0, comp]) * x


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def hermite_F(y_old, y_new, f_old, f_new, h, F):
    """Rows F0..F2 of the interpolant: the cubic Hermite part every method shares."""
    for c in range(y_old.shape[0]):
        dy = y_new[c] - y_old[c]
        F[0, c] = dy
        F[1, c] = h * f_old[c] - dy
        F[2, c] = 2.0 * dy - h * (f_old[c] + f_new[c])


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _brent(y_old, F, m, comp, level, ga, gb):
    """Root of interp_component(x) - level on [0, 1], ga, gb its values at 0, 1 (bracketing).

    Brent's zeroin (inverse quadratic interpolation, secant, bisection).
    """
    a = 0.0
    b = 1.0
    fa = ga
    fb = gb
    if fb == 0.0:
        return 1.0
    c = a
    fc = fa
    d = b - a
    e = d
    for _ in range(200):
        if (fb > 0.0) == (fc > 0.0):
            c = a
            fc = fa
            d = b - a
            e = d
        if abs(fc) < abs(fb):
            a = b
            b = c
            c = a
            fa = fb
            fb = fc
            fc = fa
        tol = 2.0 * EPS * abs(b) + 1e-300
        tol = max(tol, 2.0 * EPS)
        xm = 0.5 * (c - b)
        if abs(xm) <= tol or fb == 0.0:
            break
        if abs(e) >= tol and abs(fa) > abs(fb):
            s = fb / fa
            if a == c:
                p = 2.0 * xm * s
                q = 1.0 - s
            else:
                q = fa / fc
                r = fb / fc
                p = s * (2.0 * xm * q * (q - r) - (b - a) * (r - 1.0))
                q = (q - 1.0) * (r - 1.0) * (s - 1.0)
            if p > 0.0:
                q = -q
            else:
                p = -p
            if 2.0 * p < min(3.0 * xm * q - abs(tol * q), abs(e * q)):
                e = d
                d = p / q
            else:
                d = xm
                e = d
        else:
            d = xm
            e = d
        a = b
        fa = fb
        if abs(d) > tol:
            b += d
        elif xm > 0.0:
            b += tol
        else:
            b -= tol
        fb = interp_component(b, y_old, F, m, comp) - level
    return min(max(b, 0.0), 1.0)


@numba.njit(cache=True, error_model="numpy")
def _crosses(a, b):
    """A sign change from a (start of a step) to b (its end); b exactly zero counts."""
    return (a < 0.0 and b >= 0.0) or (a > 0.0 and b <= 0.0)


@numba.njit(cache=True, error_model="numpy")
def _sectors(ya, yb, level, period):
    """(ua, ub): the positions of ya, yb in units of period relative to level."""
    return (ya - level) / period, (yb - level) / period


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def event_in_step(y_old, y_new, comp, level, period):
    """Whether the event (component comp crossing level + j period) happens in the step."""
    if period == 0.0:
        return _crosses(y_old[comp] - level, y_new[comp] - level)
    ua, ub = _sectors(y_old[comp], y_new[comp], level, period)
    return math.floor(ua) != math.floor(ub) or math.ceil(ua) != math.ceil(ub)


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def needs_dense(t_new, y_old, y_new, t_eval, i_eval, ev_comp, ev_level, ev_period):
    """Whether the step ending at t_new needs its interpolant (output or an event inside)."""
    if i_eval < t_eval.shape[0] and t_eval[i_eval] <= t_new:
        return True
    for k in range(ev_comp.shape[0]):
        if event_in_step(y_old, y_new, ev_comp[k], ev_level[k], ev_period[k]):
            return True
    return False


@numba.njit(cache=True, error_model="numpy")
def _grow_events(ev_t, ev_y, ev_kind, ev_dir, n_ev, extra):
    if n_ev + extra <= ev_t.shape[0]:
        return ev_t, ev_y, ev_kind, ev_dir
    cap = max(2 * ev_t.shape[0], n_ev + extra + 16)
    t2 = np.empty(cap)
    y2 = np.empty((cap, ev_y.shape[1]))
    k2 = np.empty(cap, dtype=np.int64)
    d2 = np.empty(cap, dtype=np.int64)
    t2[:n_ev] = ev_t[:n_ev]
    y2[:n_ev] = ev_y[:n_ev]
    k2[:n_ev] = ev_kind[:n_ev]
    d2[:n_ev] = ev_dir[:n_ev]
    return t2, y2, k2, d2


@numba.njit(cache=True, error_model="numpy")
def _record(ev_t, ev_y, ev_kind, ev_dir, n_ev, t_old, h, x, y_old, F, m, kind, direction):
    ev_t, ev_y, ev_kind, ev_dir = _grow_events(ev_t, ev_y, ev_kind, ev_dir, n_ev, 1)
    ev_t[n_ev] = t_old + x * h
    for c in range(y_old.shape[0]):
        ev_y[n_ev, c] = interp_component(x, y_old, F, m, c)
    ev_kind[n_ev] = kind
    ev_dir[n_ev] = direction
    return ev_t, ev_y, ev_kind, ev_dir, n_ev + 1


@numba.njit(cache=True, error_model="numpy")
def locate_events(t_old, h, y_old, y_new, F, m, ev_comp, ev_level, ev_period,
                  ev_t, ev_y, ev_kind, ev_dir, n_ev):
    """Find the events inside the step on its interpolant; append them in event order."""
    for k in range(ev_comp.shape[0]):
        comp = ev_comp[k]
        level = ev_level[k]
        period = ev_period[k]
        a = y_old[comp] - level
        b = y_new[comp] - level
        if period == 0.0:
            if not _crosses(a, b):
                continue
            direction = 1 if b > a else -1
            x = 1.0 if b == 0.0 else _brent(y_old, F, m, comp, level, a, b)
            ev_t, ev_y, ev_kind, ev_dir, n_ev = _record(
                ev_t, ev_y, ev_kind, ev_dir, n_ev, t_old, h, x, y_old, F, m, k, direction)
            continue
        ua, ub = _sectors(y_old[comp], y_new[comp], level, period)
        if ub > ua:
            j_first = math.floor(ua) + 1.0
            j_last = math.floor(ub)
            step = 1.0
            direction = 1
        else:
            j_first = math.ceil(ua) - 1.0
            j_last = math.ceil(ub)
            step = -1.0
            direction = -1
        count = int(round((j_last - j_first) * step)) + 1
        for i in range(count):
            lv = level + period * (j_first + i * step)
            ga = y_old[comp] - lv
            gb = y_new[comp] - lv
            x = 1.0 if gb == 0.0 else _brent(y_old, F, m, comp, lv, ga, gb)
            ev_t, ev_y, ev_kind, ev_dir, n_ev = _record(
                ev_t, ev_y, ev_kind, ev_dir, n_ev, t_old, h, x, y_old, F, m, k, direction)
    return ev_t, ev_y, ev_kind, ev_dir, n_ev


@numba.njit(cache=True, error_model="numpy")
def any_terminal(ev_terminal):
    for k in range(ev_terminal.shape[0]):
        if ev_terminal[k] > 0:
            return True
    return False


@numba.njit(cache=True, error_model="numpy")
def terminal_stop(ev_t, ev_y, ev_kind, ev_dir, first, n_ev, ev_terminal, ev_after, ev_seen,
                  t_eval, i_eval, t_new, y_new):
    """Count the events a step found (records first..n_ev-1) towards the terminal ones.

    Returns (n_ev, i_eval, t_new, stopped). When an occurrence completes a terminal count
    (the earliest in time that does), the run ends there: its time is returned as t_new,
    its state written into y_new, it stays the last record, and the records after it in
    time and the outputs beyond it are dropped. Called only for a step with events (its
    arrays cost reference counting), never every step.
    """
    i_stop = -1
    t_stop = np.inf
    for k in range(ev_terminal.shape[0]):
        if ev_terminal[k] <= 0:
            continue
        seen = ev_seen[k]
        for j in range(first, n_ev):  # a kind's records are in time order
            if ev_kind[j] == k and ev_t[j] >= ev_after[k]:
                seen += 1
                if seen == ev_terminal[k]:
                    if ev_t[j] < t_stop:
                        t_stop = ev_t[j]
                        i_stop = j
                    break
    if i_stop < 0:
        for j in range(first, n_ev):
            if ev_t[j] >= ev_after[ev_kind[j]]:
                ev_seen[ev_kind[j]] += 1
        return n_ev, i_eval, t_new, False
    stop_y = ev_y[i_stop].copy()
    stop_kind = ev_kind[i_stop]
    stop_dir = ev_dir[i_stop]
    kept = first
    for j in range(first, n_ev):  # in place (kept <= j): the records up to the stop
        if j != i_stop and ev_t[j] <= t_stop:
            ev_t[kept] = ev_t[j]
            ev_y[kept] = ev_y[j]
            ev_kind[kept] = ev_kind[j]
            ev_dir[kept] = ev_dir[j]
            kept += 1
    ev_t[kept] = t_stop
    ev_y[kept] = stop_y
    ev_kind[kept] = stop_kind
    ev_dir[kept] = stop_dir
    while i_eval > 0 and t_eval[i_eval - 1] > t_stop:
        i_eval -= 1
    for c in range(y_new.shape[0]):
        y_new[c] = stop_y[c]
    return kept + 1, i_eval, t_stop, True


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def write_t_eval(t_old, t_new, h, y_old, y_new, F, m, t_eval, i_eval, ys):
    """Write the requested outputs in (t_old, t_new]; returns the next index into t_eval."""
    while i_eval < t_eval.shape[0] and t_eval[i_eval] <= t_new:
        te = t_eval[i_eval]
        if te == t_new:
            for c in range(y_new.shape[0]):
                ys[i_eval, c] = y_new[c]
        else:
            x = (te - t_old) / h
            for c in range(y_new.shape[0]):
                ys[i_eval, c] = interp_component(x, y_old, F, m, c)
        i_eval += 1
    return i_eval


@numba.njit(cache=True, error_model="numpy")
def append_step(ts, ys, n, t, y):
    """Append (t, y) to the growing per-step output; returns the (maybe new) arrays."""
    if n >= ts.shape[0]:
        cap = 2 * ts.shape[0] + 16
        t2 = np.empty(cap)
        y2 = np.empty((cap, ys.shape[1]))
        t2[:n] = ts[:n]
        y2[:n] = ys[:n]
        ts = t2
        ys = y2
    ts[n] = t
    for c in range(y.shape[0]):
        ys[n, c] = y[c]
    return ts, ys


@numba.njit(cache=True, error_model="numpy")
def outputs_init(t0, y0, save):
    """Output arrays of a run: (ys at t_eval, next t_eval index, step times, step states).

    Outputs requested at t0 itself are written before any step; with ``save.steps`` the
    step output starts with (t0, y0).
    """
    n = y0.shape[0]
    t_eval = save.t_eval
    ys = np.empty((t_eval.shape[0], n))
    i_eval = 0
    while i_eval < t_eval.shape[0] and t_eval[i_eval] <= t0:
        for c in range(n):
            ys[i_eval, c] = y0[c]
        i_eval += 1
    ts_steps = np.empty(0)
    ys_steps = np.empty((0, n))
    if save.steps:
        ts_steps, ys_steps = append_step(ts_steps, ys_steps, 0, t0, y0)
    return ys, i_eval, ts_steps, ys_steps


@numba.njit(cache=True, error_model="numpy")
def event_buffers(n):
    """Empty event records (times, states, kinds, directions) for a state of size n."""
    return (np.empty(8), np.empty((8, n)), np.empty(8, dtype=np.int64),
            np.empty(8, dtype=np.int64), 0)


@numba.njit(cache=True, error_model="numpy")
def step_events(t, t_new, h, y, y_new, F, m, t_eval, i_eval, events, ev_seen, ev_t, ev_y,
                ev_kind, ev_dir, n_ev):
    """The events of one accepted step, located on its interpolant, and the terminal ones
    counted: (ev_t, ev_y, ev_kind, ev_dir, n_ev, i_eval, t_new, stopped), see terminal_stop.

    The loops call it only when the run has events: passing and returning the growing
    event arrays costs reference counting, which a run without events should not pay on
    every step with outputs.
    """
    n_before = n_ev
    ev_t, ev_y, ev_kind, ev_dir, n_ev = locate_events(
        t, h, y, y_new, F, m, events.component, events.level, events.period, ev_t, ev_y,
        ev_kind, ev_dir, n_ev)
    stopped = False
    if n_ev > n_before and any_terminal(events.terminal):
        n_ev, i_eval, t_new, stopped = terminal_stop(
            ev_t, ev_y, ev_kind, ev_dir, n_before, n_ev, events.terminal, events.t_after,
            ev_seen, t_eval, i_eval, t_new, y_new)
    return ev_t, ev_y, ev_kind, ev_dir, n_ev, i_eval, t_new, stopped


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def advance(y, y_new, f, f_new):
    """Move to the accepted step's state and slope."""
    for c in range(y.shape[0]):
        y[c] = y_new[c]
        f[c] = f_new[c]


@numba.njit(cache=True, error_model="numpy")
def finish(save, ts_steps, ys_steps, n_steps, i_eval, ys, status, nfev, nsteps, nrejected,
           njev, nlu, t, y, h_next, err_old, ev_t, ev_y, ev_kind, ev_dir, n_ev):
    """The Result record: outputs (every step, or at t_eval), counters, events, resume state."""
    if save.steps:
        t_out = ts_steps[:n_steps].copy()
        y_out = ys_steps[:n_steps].copy()
    else:
        t_out = save.t_eval[:i_eval].copy()  # never the caller's array itself
        y_out = ys if i_eval == ys.shape[0] else ys[:i_eval].copy()  # ys is the run's own
    return Result(t_out, y_out, status, nfev, nsteps, nrejected, njev, nlu, t, y.copy(),
                  h_next, err_old, ev_t[:n_ev].copy(), ev_y[:n_ev].copy(),
                  ev_kind[:n_ev].copy(), ev_dir[:n_ev].copy())


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def scaled_rms(v, y_old, y_new, atol, rtol):
    """||v / (atol + rtol max(|y_old|, |y_new|))||_rms."""
    acc = 0.0
    n = v.shape[0]
    for c in range(n):
        sc = atol + max(abs(y_old[c]), abs(y_new[c])) * rtol
        acc += (v[c] / sc) ** 2
    return math.sqrt(acc / n)


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def all_finite(v):
    for i in range(v.shape[0]):
        if not math.isfinite(v[i]):
            return False
    return True


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def lu_factor(a, piv):
    """In-place LU with partial pivoting of the small dense matrix a (Doolittle)."""
    n = a.shape[0]
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(a[i, k]) > abs(a[p, k]):
                p = i
        piv[k] = p
        if p != k:
            for j in range(n):
                a[k, j], a[p, j] = a[p, j], a[k, j]
        if a[k, k] == 0.0:
            return False
        for i in range(k + 1, n):
            a[i, k] /= a[k, k]
            for j in range(k + 1, n):
                a[i, j] -= a[i, k] * a[k, j]
    return True


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def lu_solve(lu, piv, b):
    """Solve (LU) x = b in place in b, with the pivots of lu_factor."""
    n = lu.shape[0]
    for k in range(n):
        p = piv[k]
        if p != k:
            b[k], b[p] = b[p], b[k]
    for i in range(n):
        for j in range(i):
            b[i] -= lu[i, j] * b[j]
    for i in range(n - 1, -1, -1):
        for j in range(i + 1, n):
            b[i] -= lu[i, j] * b[j]
        b[i] /= lu[i, i]


# ---- the template's loops
SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0
NEWTON_ITERATIONS = 7
NEWTON_TOLERANCE = 0.03  # of the scaled step tolerance (Hairer's kappa)


@numba.njit(cache=True, error_model="numpy")
def initial_step(t0, y0, f0, t1, args, atol, rtol, max_step, order):
    """Hairer's HINIT (SciPy's select_initial_step); one extra evaluation of the rhs."""
    n = y0.shape[0]
    length = t1 - t0
    d0 = 0.0
    d1 = 0.0
    for c in range(n):
        sc = atol + abs(y0[c]) * rtol
        d0 += (y0[c] / sc) ** 2
        d1 += (f0[c] / sc) ** 2
    d0 = math.sqrt(d0 / n)
    d1 = math.sqrt(d1 / n)
    if d0 < 1e-5 or d1 < 1e-5 or not (math.isfinite(d0) and math.isfinite(d1)):
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    h0 = min(h0, length)
    y1 = np.empty(n)
    for c in range(n):
        y1[c] = y0[c] + h0 * f0[c]
    f1 = np.empty(n)
    rhs(t0 + h0, y1, args, f1)
    d2 = 0.0
    for c in range(n):
        sc = atol + abs(y0[c]) * rtol
        d2 += ((f1[c] - f0[c]) / sc) ** 2
    d2 = math.sqrt(d2 / n) / h0
    if not math.isfinite(d2):
        return min(h0 * 1e-3, length, max_step)
    if d1 <= 1e-15 and d2 <= 1e-15:
        h1 = max(1e-6, h0 * 1e-3)
    else:
        h1 = (0.01 / max(d1, d2)) ** (1.0 / (order + 1))
    h = min(100.0 * h0, h1, length, max_step)
    if not (h > 0.0 and math.isfinite(h)):
        h = min(1e-6, length, max_step)
    return h


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _stage_state(y, K, a, s, h, out):
    for c in range(y.shape[0]):
        acc = 0.0
        for j in range(s):
            acc += a[s, j] * K[j, c]
        out[c] = y[c] + h * acc


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _combine(K, w, count, h, out):
    """out = h sum_{j < count} w_j K_j."""
    for c in range(K.shape[1]):
        acc = 0.0
        for j in range(count):
            acc += w[j] * K[j, c]
        out[c] = h * acc


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def erk_stages(a, b, c, stages, t, y, h, K, args, y_new, work):
    """The stages of one explicit RK step (K[0] = f(t, y) given): y_new and the FSAL
    stage K[stages] = f(t + h, y_new)."""
    for s in range(1, stages):
        _stage_state(y, K, a, s, h, work)
        rhs(t + c[s] * h, work, args, K[s])
    _combine(K, b, stages, h, work)
    for i in range(y.shape[0]):
        y_new[i] = y[i] + work[i]
    rhs(t + h, y_new, args, K[stages])


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _erk_error(e, e3, n_k, K, h, y, y_new, atol, rtol, work):
    """The scaled error estimate of the step (Hairer's DOP853 form when e3 is given)."""
    if e3.shape[0] == 0:
        _combine(K, e, n_k, h, work)
        return scaled_rms(work, y, y_new, atol, rtol)
    e5n = 0.0
    e3n = 0.0
    for c in range(y.shape[0]):
        sc = atol + max(abs(y[c]), abs(y_new[c])) * rtol
        a5 = 0.0
        a3 = 0.0
        for j in range(n_k):
            a5 += e[j] * K[j, c]
            a3 += e3[j] * K[j, c]
        e5n += (a5 / sc) ** 2
        e3n += (a3 / sc) ** 2
    if e5n == 0.0 and e3n == 0.0:
        return 0.0
    return abs(h) * e5n / math.sqrt((e5n + 0.01 * e3n) * y.shape[0])


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _erk_dense(a, c, d, stages, dense_stages, t, y, y_new, f, f_new, h, K, args, F, native,
               work):
    """Interpolant rows of an accepted step; returns how many (3: cubic Hermite)."""
    hermite_F(y, y_new, f, f_new, h, F)
    if not native or d.shape[0] == 0:
        return 3
    first = stages + 1
    for s in range(first, first + dense_stages):
        _stage_state(y, K, a, s, h, work)
        rhs(t + c[s] * h, work, args, K[s])
    for r in range(d.shape[0]):
        _combine(K, d[r], d.shape[1], h, work)
        for i in range(y.shape[0]):
            F[3 + r, i] = work[i]
    return 3 + d.shape[0]


@numba.njit(cache=True, error_model="numpy")
def _start(t0, y0, t1, h0, args, atol, rtol, max_step, order):
    """(y, f, h, status, nfev) of an adaptive run starting at (t0, y0): the slope there and,
    for h0 <= 0, Hairer's initial step."""
    y = y0.copy()
    f = np.empty(y0.shape[0])
    rhs(t0, y, args, f)
    nfev = 1
    status = STATUS_SUCCESS
    if not all_finite(f) or not all_finite(y):
        status = STATUS_NONFINITE
    h = h0
    if status == 0 and h <= 0.0 and t1 > t0:
        h = initial_step(t0, y, f, t1, args, atol, rtol, max_step, order)
        nfev += 1
    return y, f, h, status, nfev


@numba.njit(cache=True, error_model="numpy")
def _power(err, q):
    """err ** -q; by three square roots for q = 1/8 (DOP853's I controller): ~80 ns less a
    step than a pow call (7 % of a sweep point of the two-state pendulum), within 2 ulp of
    the exact power (pow: 1 ulp; a step size needs no more)."""
    if q == 0.125:
        return 1.0 / math.sqrt(math.sqrt(math.sqrt(err)))
    return err ** (-q)


@numba.njit(cache=True, error_model="numpy")
def _next_step(err, hh, rejected, err_old, alpha, exponent, pi_beta):
    """The step-size controller: (accepted, next h, err_old) after a step hh with scaled
    error err (see the module doc)."""
    if err <= 1.0:
        if err == 0.0:
            factor = MAX_FACTOR
        else:
            factor = SAFETY * _power(err, alpha)
            if pi_beta != 0.0:  # the plain I controller (the default) needs no second pow
                factor *= err_old ** pi_beta
            factor = min(MAX_FACTOR, factor)
        if rejected:
            factor = min(1.0, factor)
        return True, hh * factor, max(err, 1e-4)
    return False, hh * max(MIN_FACTOR, SAFETY * _power(err, exponent)), err_old


@numba.njit(cache=True, error_model="numpy")
def adaptive_erk(tab, y0, t0, t1, t_pause, h0, err_old, control, save, events, args):
    """An embedded explicit RK pair with error control from (t0, y0) over [t0, t1].

    h0 <= 0 chooses the initial step (HINIT); err_old is the controller's memory (1e-4 at a
    start)."""
    a, b, c, e, e3, d = tab.a, tab.b, tab.c, tab.e, tab.e3, tab.d  # read once (see _core)
    stages, dense_stages = tab.stages, tab.dense_stages
    atol, rtol, max_step, pi_beta = control.atol, control.rtol, control.max_step, control.pi_beta
    t_eval, native = save.t_eval, save.native
    ev_comp, ev_level, ev_period = events.component, events.level, events.period
    n = y0.shape[0]
    exponent = 1.0 / (tab.error_order + 1)
    alpha = exponent - 0.75 * pi_beta  # Hairer's Lund stabilization; 0: plain I
    n_k = stages + 1
    K = np.zeros((a.shape[0], n))
    f_new = K[stages]  # the FSAL stage: f at the step's end
    F = np.zeros((3 + d.shape[0], n))
    y_new = np.empty(n)
    work = np.empty(n)
    t = t0
    ys, i_eval, ts_steps, ys_steps = outputs_init(t0, y0, save)
    n_out = 1 if save.steps else 0
    ev_t, ev_y, ev_kind, ev_dir, n_ev = event_buffers(n)
    has_events = ev_comp.shape[0] > 0
    ev_seen = np.zeros(ev_comp.shape[0], dtype=np.int64)
    y, f, h, status, nfev = _start(t0, y0, t1, h0, args, atol, rtol, max_step, tab.error_order)
    nsteps = 0
    nrejected = 0
    n_nonfinite = 0
    while status == 0 and t < t1:
        if t >= t_pause:
            status = STATUS_PAUSED
            break
        if nsteps >= control.max_steps:
            status = STATUS_MAX_STEPS
            break
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        h = min(h, max_step)
        if h < min_step:
            h = min_step
        rejected = False
        while True:
            if h < min_step:
                status = STATUS_STEP_UNDERFLOW
                break
            t_new = t + h
            if t_new > t1:
                t_new = t1
            hh = t_new - t
            for i in range(n):
                K[0, i] = f[i]
            erk_stages(a, b, c, stages, t, y, hh, K, args, y_new, work)
            nfev += stages
            err = _erk_error(e, e3, n_k, K, hh, y, y_new, atol, rtol, work)
            # +inf err (an overflowing estimate of a finite state) is an ordinary rejection
            if math.isnan(err) or not all_finite(y_new) or not all_finite(f_new):
                n_nonfinite += 1
                nrejected += 1
                if n_nonfinite >= 20:
                    status = STATUS_NONFINITE
                    break
                h = hh * MIN_FACTOR
                rejected = True
                continue
            n_nonfinite = 0
            accepted, h, err_old = _next_step(err, hh, rejected, err_old, alpha, exponent,
                                              pi_beta)
            if accepted:
                break
            rejected = True
            nrejected += 1
        if status != 0:
            break
        nsteps += 1
        if needs_dense(t_new, y, y_new, t_eval, i_eval, ev_comp, ev_level, ev_period):
            m = _erk_dense(a, c, d, stages, dense_stages, t, y, y_new, f, f_new, hh, K, args,
                           F, native, work)
            if m > 3:
                nfev += dense_stages
            i_eval = write_t_eval(t, t_new, hh, y, y_new, F, m, t_eval, i_eval, ys)
            if has_events:
                ev_t, ev_y, ev_kind, ev_dir, n_ev, i_eval, t_new, stopped = step_events(
                    t, t_new, hh, y, y_new, F, m, t_eval, i_eval, events, ev_seen, ev_t, ev_y,
                    ev_kind, ev_dir, n_ev)
                status = STATUS_EVENT if stopped else status
        advance(y, y_new, f, f_new)
        if save.steps:
            ts_steps, ys_steps = append_step(ts_steps, ys_steps, n_out, t_new, y)
            n_out += 1
        t = t_new
    return finish(save, ts_steps, ys_steps, n_out, i_eval, ys, status, nfev, nsteps,
                  nrejected, 0, 0, t, y, h, err_old, ev_t, ev_y, ev_kind, ev_dir, n_ev)


@numba.njit(cache=True, error_model="numpy")
def _grid_time(t_grid, t1, n, i, h):
    """t_i of n equal steps h = (t1 - t_grid)/n from t_grid to t1 (computed, not
    accumulated; the last one is t1 exactly)."""
    if i == n:
        return t1
    return t_grid + i * h


@numba.njit(cache=True, error_model="numpy")
def fixed_erk(tab, y0, t_grid, t1, n, i_start, i_stop, max_steps, save, events, args):
    """An explicit RK tableau with n equal steps of [t_grid, t1], steps i_start..i_stop-1
    (i_stop < n pauses there); outputs and events on the cubic Hermite interpolant."""
    a, b, c, stages = tab.a, tab.b, tab.c, tab.stages  # read once (see _core)
    t_eval = save.t_eval
    ev_comp, ev_level, ev_period = events.component, events.level, events.period
    dim = y0.shape[0]
    K = np.zeros((a.shape[0], dim))
    f_new = K[stages]  # the FSAL stage: f at the step's end
    F = np.zeros((3, dim))
    y = y0.copy()
    y_new = np.empty(dim)
    work = np.empty(dim)
    f = np.empty(dim)
    h_grid = (t1 - t_grid) / n
    t = _grid_time(t_grid, t1, n, i_start, h_grid)
    ys, i_eval, ts_steps, ys_steps = outputs_init(t, y0, save)
    n_out = 1
    ev_t, ev_y, ev_kind, ev_dir, n_ev = event_buffers(dim)
    has_events = ev_comp.shape[0] > 0
    ev_seen = np.zeros(ev_comp.shape[0], dtype=np.int64)
    status = STATUS_SUCCESS
    rhs(t, y, args, f)
    nfev = 1
    if not all_finite(f) or not all_finite(y):
        status = STATUS_NONFINITE
    nsteps = 0
    i = i_start
    while status == 0 and i < n:
        if i >= i_stop:
            status = STATUS_PAUSED
            break
        if nsteps >= max_steps:
            status = STATUS_MAX_STEPS
            break
        t_new = _grid_time(t_grid, t1, n, i + 1, h_grid)
        hh = t_new - t
        for k in range(dim):
            K[0, k] = f[k]
        erk_stages(a, b, c, stages, t, y, hh, K, args, y_new, work)
        nfev += stages
        nsteps += 1
        i += 1
        if not (all_finite(y_new) and all_finite(f_new)):
            status = STATUS_NONFINITE
            break
        if needs_dense(t_new, y, y_new, t_eval, i_eval, ev_comp, ev_level, ev_period):
            hermite_F(y, y_new, f, f_new, hh, F)
            i_eval = write_t_eval(t, t_new, hh, y, y_new, F, 3, t_eval, i_eval, ys)
            if has_events:
                ev_t, ev_y, ev_kind, ev_dir, n_ev, i_eval, t_new, stopped = step_events(
                    t, t_new, hh, y, y_new, F, 3, t_eval, i_eval, events, ev_seen, ev_t, ev_y,
                    ev_kind, ev_dir, n_ev)
                status = STATUS_EVENT if stopped else status
        advance(y, y_new, f, f_new)
        if save.steps:
            ts_steps, ys_steps = append_step(ts_steps, ys_steps, n_out, t_new, y)
            n_out += 1
        t = t_new
    return finish(save, ts_steps, ys_steps, n_out, i_eval, ys, status, nfev, nsteps, 0, 0, 0,
                  t, y, 0.0, 0.0, ev_t, ev_y, ev_kind, ev_dir, n_ev)


@numba.njit(cache=True, error_model="numpy")
def splitting(scheme, y0, t_grid, t1, n, i_start, i_stop, max_steps, save, events, args):
    """Symplectic kick-drift-kick composition with n equal steps (see the module doc).

    Per step: kick b_0, drift a_0, kick b_1, ..., drift a_{s-1}, kick b_s, with
    ``v += b_i h a(q)`` and ``q += a_i h v``; the last kick's acceleration is the next step's
    first (one evaluation per drift). The acceleration must depend on the positions alone
    (no damping, no time-dependent drive): the Python front refuses other systems' args.
    """
    drift, kick = scheme.drift, scheme.kick  # read once (see _core)
    t_eval = save.t_eval
    ev_comp, ev_level, ev_period = events.component, events.level, events.period
    dim = y0.shape[0]
    half = dim // 2
    s = drift.shape[0]
    y = y0.copy()
    y_new = np.empty(dim)
    f_old = np.empty(dim)
    f_new = np.empty(dim)
    F = np.zeros((3, dim))
    h_grid = (t1 - t_grid) / n
    t = _grid_time(t_grid, t1, n, i_start, h_grid)
    ys, i_eval, ts_steps, ys_steps = outputs_init(t, y0, save)
    n_out = 1
    ev_t, ev_y, ev_kind, ev_dir, n_ev = event_buffers(dim)
    has_events = ev_comp.shape[0] > 0
    ev_seen = np.zeros(ev_comp.shape[0], dtype=np.int64)
    status = STATUS_SUCCESS
    rhs(t, y, args, f_old)
    nfev = 1
    if not all_finite(f_old) or not all_finite(y):
        status = STATUS_NONFINITE
    nsteps = 0
    i = i_start
    while status == 0 and i < n:
        if i >= i_stop:
            status = STATUS_PAUSED
            break
        if nsteps >= max_steps:
            status = STATUS_MAX_STEPS
            break
        t_new = _grid_time(t_grid, t1, n, i + 1, h_grid)
        hh = t_new - t
        for c in range(dim):
            y_new[c] = y[c]
            f_new[c] = f_old[c]
        tau = t
        for j in range(s):
            for c in range(half):
                y_new[half + c] += kick[j] * hh * f_new[half + c]
            for c in range(half):
                y_new[c] += drift[j] * hh * y_new[half + c]
            tau += drift[j] * hh
            rhs(tau, y_new, args, f_new)
        for c in range(half):
            y_new[half + c] += kick[s] * hh * f_new[half + c]
            f_new[c] = y_new[half + c]  # dq/dt at the synchronized state
        nfev += s
        nsteps += 1
        i += 1
        if not (all_finite(y_new) and all_finite(f_new)):
            status = STATUS_NONFINITE
            break
        if needs_dense(t_new, y, y_new, t_eval, i_eval, ev_comp, ev_level, ev_period):
            hermite_F(y, y_new, f_old, f_new, hh, F)
            i_eval = write_t_eval(t, t_new, hh, y, y_new, F, 3, t_eval, i_eval, ys)
            if has_events:
                ev_t, ev_y, ev_kind, ev_dir, n_ev, i_eval, t_new, stopped = step_events(
                    t, t_new, hh, y, y_new, F, 3, t_eval, i_eval, events, ev_seen, ev_t, ev_y,
                    ev_kind, ev_dir, n_ev)
                status = STATUS_EVENT if stopped else status
        advance(y, y_new, f_old, f_new)
        if save.steps:
            ts_steps, ys_steps = append_step(ts_steps, ys_steps, n_out, t_new, y)
            n_out += 1
        t = t_new
    return finish(save, ts_steps, ys_steps, n_out, i_eval, ys, status, nfev, nsteps, 0, 0, 0,
                  t, y, 0.0, 0.0, ev_t, ev_y, ev_kind, ev_dir, n_ev)


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _jacobian(t, y, f, args, J, work, fw):
    """Forward-difference Jacobian df/dy at (t, y) (f = f(t, y) given); N evaluations."""
    n = y.shape[0]
    for c in range(n):
        work[c] = y[c]
    for j in range(n):
        delta = math.sqrt(2.220446049250313e-16 * max(1e-5, abs(y[j])))
        work[j] = y[j] + delta
        rhs(t, work, args, fw)
        for i in range(n):
            J[i, j] = (fw[i] - f[i]) / delta
        work[j] = y[j]


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _sdirk_stages(a, c, gamma, t, y, f, h, J, M, piv, K, args, atol, rtol, base, work, fw):
    """Solve the implicit stages of one step by simplified Newton on M = I - h gamma J
    (factored once), each started from the previous stage's slope (the first from f(t, y));
    returns (converged, evaluations)."""
    n = y.shape[0]
    g = h * gamma
    for i in range(n):
        for j in range(n):
            M[i, j] = (1.0 if i == j else 0.0) - g * J[i, j]
    if not lu_factor(M, piv):
        return False, 0
    nfev = 0
    for s in range(c.shape[0]):
        _stage_state(y, K, a, s, h, base)  # y + h sum_{j<s} a_sj k_j
        for i in range(n):
            K[s, i] = f[i] if s == 0 else K[s - 1, i]
        converged = False
        for _ in range(NEWTON_ITERATIONS):
            for i in range(n):
                work[i] = base[i] + g * K[s, i]
            rhs(t + c[s] * h, work, args, fw)
            nfev += 1
            for i in range(n):
                fw[i] = fw[i] - K[s, i]  # residual f(Y) - k
            lu_solve(M, piv, fw)
            for i in range(n):
                K[s, i] += fw[i]
                fw[i] *= g  # the change of the stage value
            size = scaled_rms(fw, base, work, atol, rtol)
            if not math.isfinite(size):
                return False, nfev
            if size <= NEWTON_TOLERANCE:
                converged = True
                break
        if not converged:
            return False, nfev
    return True, nfev


@numba.njit(cache=True, error_model="numpy")
def sdirk(tab, y0, t0, t1, t_pause, h0, err_old, control, save, events, args):
    """A singly diagonally implicit RK pair with error control (stiff systems).

    Each step: a fresh forward-difference Jacobian, one LU of I - h gamma J, the stages by
    simplified Newton, the error estimate filtered by the same LU (Shampine's filter, so
    stiff components do not inflate it), outputs and events on the cubic Hermite
    interpolant. A Newton failure halves the step."""
    a, b, c, e, gamma = tab.a, tab.b, tab.c, tab.e, tab.gamma  # read once (see _core)
    atol, rtol, max_step = control.atol, control.rtol, control.max_step
    t_eval = save.t_eval
    ev_comp, ev_level, ev_period = events.component, events.level, events.period
    n = y0.shape[0]
    n_stages = c.shape[0]
    exponent = 1.0 / (tab.error_order + 1)
    K = np.zeros((n_stages, n))
    J = np.empty((n, n))
    M = np.empty((n, n))
    piv = np.empty(n, dtype=np.int64)
    F = np.zeros((3, n))
    y_new = np.empty(n)
    base = np.empty(n)
    work = np.empty(n)
    fw = np.empty(n)
    f_new = np.empty(n)
    t = t0
    ys, i_eval, ts_steps, ys_steps = outputs_init(t0, y0, save)
    n_out = 1 if save.steps else 0
    ev_t, ev_y, ev_kind, ev_dir, n_ev = event_buffers(n)
    has_events = ev_comp.shape[0] > 0
    ev_seen = np.zeros(ev_comp.shape[0], dtype=np.int64)
    y, f, h, status, nfev = _start(t0, y0, t1, h0, args, atol, rtol, max_step, tab.error_order)
    njev = 0
    nlu = 0
    nsteps = 0
    nrejected = 0
    n_failed = 0
    while status == 0 and t < t1:
        if t >= t_pause:
            status = STATUS_PAUSED
            break
        if nsteps >= control.max_steps:
            status = STATUS_MAX_STEPS
            break
        _jacobian(t, y, f, args, J, work, fw)
        nfev += n
        njev += 1
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        h = min(h, max_step)
        if h < min_step:
            h = min_step
        rejected = False
        while True:
            if h < min_step:
                status = STATUS_STEP_UNDERFLOW
                break
            t_new = t + h
            if t_new > t1:
                t_new = t1
            hh = t_new - t
            ok, evals = _sdirk_stages(a, c, gamma, t, y, f, hh, J, M, piv, K, args, atol,
                                      rtol, base, work, fw)
            nfev += evals
            nlu += 1
            if not ok:
                n_failed += 1
                nrejected += 1
                if n_failed >= 20:
                    status = STATUS_NEWTON
                    break
                h = 0.5 * hh
                rejected = True
                continue
            _combine(K, b, n_stages, hh, work)
            for i in range(n):
                y_new[i] = y[i] + work[i]
            _combine(K, e, n_stages, hh, fw)
            lu_solve(M, piv, fw)
            err = scaled_rms(fw, y, y_new, atol, rtol)
            if math.isnan(err) or not all_finite(y_new):
                n_failed += 1
                nrejected += 1
                if n_failed >= 20:
                    status = STATUS_NONFINITE
                    break
                h = hh * MIN_FACTOR
                rejected = True
                continue
            n_failed = 0
            accepted, h, err_old = _next_step(err, hh, rejected, err_old, exponent, exponent,
                                              0.0)
            if accepted:
                break
            rejected = True
            nrejected += 1
        if status != 0:
            break
        nsteps += 1
        rhs(t_new, y_new, args, f_new)
        nfev += 1
        if not all_finite(f_new):
            status = STATUS_NONFINITE
            break
        if needs_dense(t_new, y, y_new, t_eval, i_eval, ev_comp, ev_level, ev_period):
            hermite_F(y, y_new, f, f_new, hh, F)
            i_eval = write_t_eval(t, t_new, hh, y, y_new, F, 3, t_eval, i_eval, ys)
            if has_events:
                ev_t, ev_y, ev_kind, ev_dir, n_ev, i_eval, t_new, stopped = step_events(
                    t, t_new, hh, y, y_new, F, 3, t_eval, i_eval, events, ev_seen, ev_t, ev_y,
                    ev_kind, ev_dir, n_ev)
                status = STATUS_EVENT if stopped else status
        advance(y, y_new, f, f_new)
        if save.steps:
            ts_steps, ys_steps = append_step(ts_steps, ys_steps, n_out, t_new, y)
            n_out += 1
        t = t_new
    return finish(save, ts_steps, ys_steps, n_out, i_eval, ys, status, nfev, nsteps,
                  nrejected, njev, nlu, t, y, h, err_old, ev_t, ev_y, ev_kind, ev_dir, n_ev)
