"""Compiled pieces every integrator loop shares: records, output at t_eval, events, norms.

Every method describes its solution on an accepted step [t_old, t_old + h] by one
interpolant in Hairer's form, with x = (t - t_old)/h in [0, 1]:

    y(x) = y_old + x (F0 + (1-x) (F1 + x (F2 + (1-x) (F3 + ...))))

F0 = y_new - y_old, F1 = h f_old - F0, F2 = 2 F0 - h (f_old + f_new) give the cubic Hermite
interpolant (every method can use it; the fixed-step and implicit methods always do);
DOPRI5 adds F3 (order 4, Hairer's CONTD5), DOP853 F3..F6 (order 7). One routine evaluates
them all, so the output at t_eval and the event location are the same code for every
method. The state has any size N (the system's); nothing here knows what it means.

Events (:data:`Events`, one entry per event): component ``c`` of the state crosses
``level + j period`` for any integer j (``period = 0``: the level alone). Direction +1 when
the component increases. A crossing is detected from a sign change between the ends of an
accepted step (a value exactly at the level at the end of a step counts, at its start does
not, so a release from rest reports no event at t0, and a crossing is never reported
twice), then located on the interpolant by Brent's method to |dx| <= 4 eps. An event is
terminal when its ``terminal`` count N is > 0 (SciPy's terminal events, generalized): the
run stops at its N-th occurrence at a time >= its ``t_after`` (status 2), at the event's
time and state; nothing after it is kept (no later event, no output beyond it).

Records passed to and returned by the loops (numba named tuples; built by the Python front
in :mod:`enneper_sym.integrators`):

* :data:`Control`: step-size control of the adaptive methods and the step budget;
* :data:`Save`: output times (or every step), and which interpolant serves them;
* :data:`Events`: the event specifications above;
* :data:`Result`: what a loop returns, including what it needs to be resumed exactly
  where it paused (``h_next``, ``err_old``).

This module is inlined into every emitted integrator module (``enneper-sym regenerate``):
it imports only math, collections, numba and numpy.

Speed: Numba counts references to arrays, and each count is an atomic operation (~20 ns
here). A loop that reads a record's array field, or a helper that receives arrays, pays two
per array per step, several times the whole step of a two-component system (measured: the
output check alone cost 220 ns a step). So the loops read each record's fields once, before
stepping, and the helpers every step calls take those arrays and are compiled without
reference counting (``_nrt=False``: they allocate nothing and keep no reference). Helpers
that allocate, or call one that does, count as usual.
"""

from collections import namedtuple

import math

import numba
import numpy as np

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
