"""The integrator template: every compiled loop, once, bound to one system.

The loops integrate ``y' = rhs(t, y, args)`` for the system named in the marked binding
below. Here that is the toy system of :mod:`.toy` (a damped, driven linear oscillator with
a closed-form solution), so this module is importable and tested as it is. ``enneper-sym
regenerate`` emits one module per system of the package into
``generated/integrators/``: this file with the binding replaced by the system's and
:mod:`._core` inlined, so that each emitted module is one file whose compiled loops call
nothing in another file but the system's right-hand side. The methods are data
(:mod:`._tableaus`), passed to the loops as records. (Numba keys a
cached function on its own file only; a function taking another jitted function as an
argument never hits the cache in a new process.)

A system binding provides ``N_STATE`` (the size of y) and ``rhs(t, y, args, out)``, a
module-level ``@numba.njit(cache=True)`` function writing dy/dt into ``out``; ``args`` is
whatever the system takes (an array, or a tuple of arrays and None: a None entry compiles
its branch out). The splitting methods read the state as positions then velocities, each
half of it, with ``rhs`` giving (velocities, accelerations).

Loops (each returns a ``Result`` record, see :mod:`._core`):

* :func:`adaptive_erk` -- embedded explicit Runge-Kutta pairs with error control and their
  continuous extension (:data:`DOPRI5`, :data:`DOP853`, any :data:`ExplicitRK`);
* :func:`fixed_erk` -- the same stages with n equal steps (classical RK4 is a tableau,
  :data:`RK4`);
* :func:`splitting` -- symplectic kick-drift-kick compositions with n equal steps;
* :func:`sdirk` -- a singly diagonally implicit pair (:data:`SDIRK4`, L-stable) with Newton
  on a finite-difference Jacobian and error control, for stiff systems.

Step-size control (adaptive methods) as in Hairer and SciPy: error norm ``||err / (atol +
rtol max(|y|, |y_new|))||_rms``; accept when <= 1; new step ``h * min(MAX_FACTOR, SAFETY *
err^(-1/(q+1)) * err_old^pi_beta)`` (``q`` the tableau's error order; ``pi_beta`` = 0 is
SciPy's elementary controller, Hairer's DOPRI5 default is 0.04), never growing right after a
rejection; on rejection ``h * max(MIN_FACTOR, SAFETY * err^(-1/(q+1)))``. Initial step as
Hairer's HINIT. The step is never below ``10 * spacing(t)``: that is a step-size underflow.

A terminal event (see :mod:`._core`) ends a run at the event: status 2, the event's time
and state as ``t_final``, ``y_final``, nothing after it in the outputs.

Failures are statuses, never exceptions: -1 too many steps, -2 step-size underflow, -3
non-finite state (a step whose new state, derivative or error estimate is non-finite is
rejected and shrunk fivefold; twenty in a row, or a non-finite start, end the run), -4 the
implicit stages' Newton iteration failed twenty times in a row. A loop given ``t_pause <
t1`` stops after the first accepted step that reaches it (status 1, paused) and can be
resumed from its Result exactly as if it had not stopped.
"""

import math

import numba
import numpy as np

# >>> library: `enneper-sym regenerate` inlines this module into each emitted module (its
# records, Control ... Save, are what the Python front builds a loop's arguments from)
from ._core import (STATUS_EVENT, STATUS_MAX_STEPS, STATUS_NEWTON,  # noqa: F401
                    STATUS_NONFINITE, STATUS_PAUSED, STATUS_STEP_UNDERFLOW, STATUS_SUCCESS,
                    Control, Events, Result, Save, advance, all_finite, append_step,
                    event_buffers, finish, hermite_F, lu_factor, lu_solve, needs_dense,
                    outputs_init, scaled_rms, step_events, write_t_eval)
# <<< library

# >>> system: `enneper-sym regenerate` replaces this block with each system's binding
from .toy import N_STATE, rhs  # noqa: F401  (N_STATE: the binding's contract)
# <<< system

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
