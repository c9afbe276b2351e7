"""Compiled pieces shared by every integrator: output at t_eval, event location, norms.

Every method describes its solution on an accepted step [t_old, t_old + h] by one
interpolant in Hairer's form, with x = (t - t_old)/h in [0, 1]:

    y(x) = y_old + x (F0 + (1-x) (F1 + x (F2 + (1-x) (F3 + ...))))

F0 = y_new - y_old, F1 = h f_old - F0, F2 = 2 F0 - h (f_old + f_new) give the cubic Hermite
interpolant (fixed-step RK4 and the symplectic splittings); DOPRI5 adds F3 (order 4, Hairer's
CONTD5), DOP853 F3..F6 (order 7). One routine evaluates them all, so the output at t_eval
and the event location are the same code for every method.

Built-in events (flags passed to the loops):

* ``omega_zero`` (kind 0): omega = 0, a turning point (peak or trough) of theta;
  direction +1 when omega goes from negative to positive (a trough of theta), -1 at a peak.
* ``over_top`` (kind 1): theta crosses (2j+1) pi, the plate going over the top; direction
  +1 for increasing theta. Summing the directions counts net rotations.

Crossings are detected from a sign change between the ends of an accepted step (a value
exactly zero at the end of a step counts, at its start does not, so a release from rest
reports no event at t0, and a crossing is never reported twice); each is then located on the
interpolant by Brent's method to |dx| <= 4 eps.
"""

from __future__ import annotations

import math

import numba
import numpy as np

KIND_OMEGA_ZERO = 0
KIND_OVER_TOP = 1

STATUS_SUCCESS = 0
STATUS_MAX_STEPS = -1
STATUS_STEP_UNDERFLOW = -2
STATUS_NONFINITE = -3

EPS = np.finfo(np.float64).eps


@numba.njit(cache=True, error_model="numpy")
def interp_component(x, y_old, F, m, comp):
    """One component of the Hairer-form interpolant at x (m coefficient rows in F)."""
    acc = 0.0
    for i in range(m - 1, -1, -1):
        acc += F[i, comp]
        if i % 2 == 0:
            acc *= x
        else:
            acc *= 1.0 - x
    return y_old[comp] + acc


@numba.njit(cache=True, error_model="numpy")
def hermite_F(y_old, y_new, f_old, f_new, h, F):
    """Rows F0..F2 of the interpolant: the cubic Hermite part every method shares."""
    for c in range(2):
        dy = y_new[c] - y_old[c]
        F[0, c] = dy
        F[1, c] = h * f_old[c] - dy
        F[2, c] = 2.0 * dy - h * (f_old[c] + f_new[c])


@numba.njit(cache=True, error_model="numpy")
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
def needs_dense(t_new, y_old, y_new, t_eval, i_eval, ev_omega, ev_top):
    """Whether the step ending at t_new needs its interpolant (output or an event inside)."""
    if i_eval < t_eval.shape[0] and t_eval[i_eval] <= t_new:
        return True
    if ev_omega:
        a = y_old[1]
        b = y_new[1]
        if (a < 0.0 and b >= 0.0) or (a > 0.0 and b <= 0.0):
            return True
    if ev_top:
        ua = (y_old[0] - math.pi) / (2.0 * math.pi)
        ub = (y_new[0] - math.pi) / (2.0 * math.pi)
        if math.floor(ua) != math.floor(ub) or math.ceil(ua) != math.ceil(ub):
            return True
    return False


@numba.njit(cache=True, error_model="numpy")
def _grow_events(ev_t, ev_y, ev_kind, ev_dir, n_ev, extra):
    if n_ev + extra <= ev_t.shape[0]:
        return ev_t, ev_y, ev_kind, ev_dir
    cap = max(2 * ev_t.shape[0], n_ev + extra + 16)
    t2 = np.empty(cap)
    y2 = np.empty((cap, 2))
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
    ev_y[n_ev, 0] = interp_component(x, y_old, F, m, 0)
    ev_y[n_ev, 1] = interp_component(x, y_old, F, m, 1)
    ev_kind[n_ev] = kind
    ev_dir[n_ev] = direction
    return ev_t, ev_y, ev_kind, ev_dir, n_ev + 1


@numba.njit(cache=True, error_model="numpy")
def locate_events(t_old, h, y_old, y_new, F, m, ev_omega, ev_top,
                  ev_t, ev_y, ev_kind, ev_dir, n_ev):
    """Find the built-in events inside the step on its interpolant; append them."""
    if ev_omega:
        a = y_old[1]
        b = y_new[1]
        if (a < 0.0 and b >= 0.0) or (a > 0.0 and b <= 0.0):
            direction = 1 if b > a else -1
            if b == 0.0:
                x = 1.0
            else:
                x = _brent(y_old, F, m, 1, 0.0, a, b)
            ev_t, ev_y, ev_kind, ev_dir, n_ev = _record(
                ev_t, ev_y, ev_kind, ev_dir, n_ev, t_old, h, x, y_old, F, m,
                KIND_OMEGA_ZERO, direction)
    if ev_top:
        two_pi = 2.0 * math.pi
        ua = (y_old[0] - math.pi) / two_pi
        ub = (y_new[0] - math.pi) / two_pi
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
            j = j_first + i * step
            level = math.pi + two_pi * j
            ga = y_old[0] - level
            gb = y_new[0] - level
            if gb == 0.0:
                x = 1.0
            else:
                x = _brent(y_old, F, m, 0, level, ga, gb)
            ev_t, ev_y, ev_kind, ev_dir, n_ev = _record(
                ev_t, ev_y, ev_kind, ev_dir, n_ev, t_old, h, x, y_old, F, m,
                KIND_OVER_TOP, direction)
    return ev_t, ev_y, ev_kind, ev_dir, n_ev


@numba.njit(cache=True, error_model="numpy")
def write_t_eval(t_old, t_new, h, y_old, y_new, F, m, t_eval, i_eval, ys):
    """Write the requested outputs in (t_old, t_new]; returns the next index into t_eval."""
    while i_eval < t_eval.shape[0] and t_eval[i_eval] <= t_new:
        te = t_eval[i_eval]
        if te == t_new:
            ys[i_eval, 0] = y_new[0]
            ys[i_eval, 1] = y_new[1]
        else:
            x = (te - t_old) / h
            ys[i_eval, 0] = interp_component(x, y_old, F, m, 0)
            ys[i_eval, 1] = interp_component(x, y_old, F, m, 1)
        i_eval += 1
    return i_eval


@numba.njit(cache=True, error_model="numpy")
def write_t0(t0, y0, t_eval, ys):
    """Outputs requested at t0 itself (before any step)."""
    i = 0
    while i < t_eval.shape[0] and t_eval[i] <= t0:
        ys[i, 0] = y0[0]
        ys[i, 1] = y0[1]
        i += 1
    return i


@numba.njit(cache=True, error_model="numpy")
def append_step(ts, ys, n, t, y):
    """Append (t, y) to the growing per-step output; returns the (maybe new) arrays."""
    if n >= ts.shape[0]:
        cap = 2 * ts.shape[0] + 16
        t2 = np.empty(cap)
        y2 = np.empty((cap, 2))
        t2[:n] = ts[:n]
        y2[:n] = ys[:n]
        ts = t2
        ys = y2
    ts[n] = t
    ys[n, 0] = y[0]
    ys[n, 1] = y[1]
    return ts, ys


@numba.njit(cache=True, error_model="numpy")
def finish(save_steps, ts_steps, ys_steps, n_steps, t_eval, i_eval, ys, status, nfev, nsteps,
           nrejected, t, y, ev_t, ev_y, ev_kind, ev_dir, n_ev):
    """The tuple every loop returns: outputs (every step, or at t_eval), counters, events."""
    if save_steps:
        t_out = ts_steps[:n_steps].copy()
        y_out = ys_steps[:n_steps].copy()
    else:
        t_out = t_eval[:i_eval].copy()
        y_out = ys[:i_eval].copy()
    return (t_out, y_out, status, nfev, nsteps, nrejected, t, y,
            ev_t[:n_ev].copy(), ev_y[:n_ev].copy(), ev_kind[:n_ev].copy(), ev_dir[:n_ev].copy())


@numba.njit(cache=True, error_model="numpy")
def rms_norm(v0, v1):
    return math.sqrt(0.5 * (v0 * v0 + v1 * v1))


@numba.njit(cache=True, error_model="numpy")
def all_finite(v):
    for i in range(v.shape[0]):
        if not math.isfinite(v[i]):
            return False
    return True


@numba.njit(cache=True, error_model="numpy")
def outputs_init(t0, y0, t_eval, save_steps):
    """Output arrays of a run: (ys at t_eval, next t_eval index, step times, step states)."""
    ys = np.empty((t_eval.shape[0], 2))
    i_eval = write_t0(t0, y0, t_eval, ys)
    ts_steps = np.empty(0)
    ys_steps = np.empty((0, 2))
    if save_steps:
        ts_steps, ys_steps = append_step(ts_steps, ys_steps, 0, t0, y0)
    return ys, i_eval, ts_steps, ys_steps


@numba.njit(cache=True, error_model="numpy")
def event_buffers():
    """Empty event records (times, states, kinds, directions) and their count."""
    return (np.empty(8), np.empty((8, 2)), np.empty(8, dtype=np.int64),
            np.empty(8, dtype=np.int64), 0)


@numba.njit(cache=True, error_model="numpy")
def dense_step(t, t_new, h, y, y_new, F, m, t_eval, i_eval, ys, ev_omega, ev_top,
               ev_t, ev_y, ev_kind, ev_dir, n_ev):
    """Dense output of one accepted step: the t_eval points it covers and its events."""
    i_eval = write_t_eval(t, t_new, h, y, y_new, F, m, t_eval, i_eval, ys)
    ev_t, ev_y, ev_kind, ev_dir, n_ev = locate_events(
        t, h, y, y_new, F, m, ev_omega, ev_top, ev_t, ev_y, ev_kind, ev_dir, n_ev)
    return i_eval, ev_t, ev_y, ev_kind, ev_dir, n_ev


@numba.njit(cache=True, error_model="numpy")
def accept(y, y_new, f, f_new, t_new, save_steps, ts_steps, ys_steps, n_out):
    """Move to the accepted step's state (and slope); record it if steps are saved."""
    y[0], y[1] = y_new[0], y_new[1]
    f[0], f[1] = f_new[0], f_new[1]
    if save_steps:
        ts_steps, ys_steps = append_step(ts_steps, ys_steps, n_out, t_new, y)
        n_out += 1
    return ts_steps, ys_steps, n_out
