"""Adaptive embedded Runge-Kutta: Dormand-Prince 5(4) and Hairer's DOP853, fully compiled.

The whole trajectory loop is one ``@numba.njit(cache=True)`` function per method (with
``error_model="numpy"``: a division by zero gives inf, never an exception): stages, error
norm, step-size control, dense output at t_eval, event location. The right-hand side is the
module-level :func:`enneper_sym.equation.rhs`, called by global name with the
``effects`` tuple (so each effect combination compiles once and is cached on disk).

Step-size control as in Hairer and SciPy: error norm ``||err / (atol + rtol max(|y|,
|y_new|))||_rms``; accept when <= 1; new step ``h * min(max_factor, safety * err^(-1/(q+1))
* err_old^pi_beta)`` (``q`` = 4 for DOPRI5, 7 for DOP853; ``pi_beta`` = 0 is SciPy's
elementary controller, Hairer's DOPRI5 default is 0.04), never growing right after a
rejection; on rejection ``h * max(min_factor, safety * err^(-1/(q+1)))``. Initial step as
Hairer's HINIT / SciPy's ``select_initial_step``. The step is never below
``10 * spacing(t)``: that is reported as a step-size underflow.

Failures are statuses, never exceptions: -1 too many steps, -2 step-size underflow, -3
non-finite state: a step whose new state or derivative is non-finite, or whose error estimate
is NaN, is rejected and shrunk fivefold; twenty such in a row, or a non-finite state or
derivative at the start, end the run with -3 (an error estimate of +inf is an ordinary
rejection).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from enneper_sym.equation import rhs

from . import _core
from ._tableaus import (DOP853_A, DOP853_B, DOP853_C, DOP853_D, DOP853_E3, DOP853_E5,
                        DOPRI5_A, DOPRI5_C, DOPRI5_D, DOPRI5_E)

SAFETY = 0.9
MIN_FACTOR = 0.2
MAX_FACTOR = 10.0


@numba.njit(cache=True, error_model="numpy")
def initial_step(t0, y0, f0, t1, effects, rtol, atol, order, max_step):
    """Hairer's HINIT (SciPy's select_initial_step); one extra evaluation of the rhs."""
    length = t1 - t0
    s0 = atol + abs(y0[0]) * rtol
    s1 = atol + abs(y0[1]) * rtol
    d0 = _core.rms_norm(y0[0] / s0, y0[1] / s1)
    d1 = _core.rms_norm(f0[0] / s0, f0[1] / s1)
    if d0 < 1e-5 or d1 < 1e-5 or not (math.isfinite(d0) and math.isfinite(d1)):
        h0 = 1e-6
    else:
        h0 = 0.01 * d0 / d1
    h0 = min(h0, length)
    y1 = np.empty(2)
    y1[0] = y0[0] + h0 * f0[0]
    y1[1] = y0[1] + h0 * f0[1]
    f1 = np.empty(2)
    rhs(t0 + h0, y1, effects, f1)
    d2 = _core.rms_norm((f1[0] - f0[0]) / s0, (f1[1] - f0[1]) / s1) / h0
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


@numba.njit(cache=True, error_model="numpy")
def _stage_state(y, K, A, s, h, out):
    for c in range(2):
        acc = 0.0
        for j in range(s):
            acc += A[s, j] * K[j, c]
        out[c] = y[c] + h * acc


@numba.njit(cache=True, error_model="numpy")
def _integrate(method, y0, t0, t1, t_eval, save_steps, effects, rtol, atol, first_step,
               max_step, max_steps, ev_omega, ev_top, pi_beta):
    """method 0: DOPRI5, 1: DOP853. See solve() for the meaning of the arguments."""
    if method == 0:
        n_stages = 6
        order_err = 4
        m_dense = 4
    else:
        n_stages = 12
        order_err = 7
        m_dense = 7
    exponent = 1.0 / (order_err + 1)
    alpha = exponent - 0.75 * pi_beta  # Hairer's Lund stabilization; pi_beta = 0: plain I

    K = np.zeros((16, 2))
    F = np.zeros((7, 2))
    y = y0.copy()
    y_new = np.empty(2)
    ys_stage = np.empty(2)
    t = t0

    ys, i_eval, ts_steps, ys_steps = _core.outputs_init(t0, y0, t_eval, save_steps)
    n_steps_out = 1 if save_steps else 0
    ev_t, ev_y, ev_kind, ev_dir, n_ev = _core.event_buffers()

    status = _core.STATUS_SUCCESS
    nfev = 0
    nsteps = 0
    nrejected = 0

    f = np.empty(2)
    rhs(t, y, effects, f)
    nfev += 1
    if not _core.all_finite(f) or not _core.all_finite(y):
        status = _core.STATUS_NONFINITE
    h = first_step
    if status == 0 and h <= 0.0 and t1 > t0:
        h = initial_step(t0, y, f, t1, effects, rtol, atol, order_err, max_step)
        nfev += 1
    err_old = 1e-4
    n_nonfinite = 0

    while status == 0 and t < t1:
        if nsteps >= max_steps:
            status = _core.STATUS_MAX_STEPS
            break
        min_step = 10.0 * abs(np.nextafter(t, np.inf) - t)
        h = min(h, max_step)
        if h < min_step:
            h = min_step
        rejected = False
        while True:
            if h < min_step:
                status = _core.STATUS_STEP_UNDERFLOW
                break
            t_new = t + h
            if t_new > t1:
                t_new = t1
            hh = t_new - t
            # stages
            K[0, 0] = f[0]
            K[0, 1] = f[1]
            if method == 0:
                for s in range(1, 7):
                    _stage_state(y, K, DOPRI5_A, s, hh, ys_stage)
                    rhs(t + DOPRI5_C[s] * hh, ys_stage, effects, K[s])
                # stage 6 is at y_new (FSAL): y_new = y + h sum b_i k_i = row 6 of A
                _stage_state(y, K, DOPRI5_A, 6, hh, y_new)
                nfev += 6
                e0 = 0.0
                e1 = 0.0
                for j in range(7):
                    e0 += DOPRI5_E[j] * K[j, 0]
                    e1 += DOPRI5_E[j] * K[j, 1]
                s0 = atol + max(abs(y[0]), abs(y_new[0])) * rtol
                s1 = atol + max(abs(y[1]), abs(y_new[1])) * rtol
                err = _core.rms_norm(hh * e0 / s0, hh * e1 / s1)
            else:
                for s in range(1, n_stages):
                    _stage_state(y, K, DOP853_A, s, hh, ys_stage)
                    rhs(t + DOP853_C[s] * hh, ys_stage, effects, K[s])
                for c in range(2):
                    acc = 0.0
                    for j in range(n_stages):
                        acc += DOP853_B[j] * K[j, c]
                    y_new[c] = y[c] + hh * acc
                rhs(t + hh, y_new, effects, K[n_stages])
                nfev += n_stages
                e5n = 0.0
                e3n = 0.0
                for c in range(2):
                    sc = atol + max(abs(y[c]), abs(y_new[c])) * rtol
                    a5 = 0.0
                    a3 = 0.0
                    for j in range(n_stages + 1):
                        a5 += DOP853_E5[j] * K[j, c]
                        a3 += DOP853_E3[j] * K[j, c]
                    e5n += (a5 / sc) ** 2
                    e3n += (a3 / sc) ** 2
                if e5n == 0.0 and e3n == 0.0:
                    err = 0.0
                else:
                    err = abs(hh) * e5n / math.sqrt((e5n + 0.01 * e3n) * 2.0)
            # +inf err (an overflowing estimate of a finite state) is an ordinary rejection
            finite = not math.isnan(err) and _core.all_finite(y_new) and \
                math.isfinite(K[n_stages, 0]) and math.isfinite(K[n_stages, 1])
            if not finite:
                n_nonfinite += 1
                nrejected += 1
                if n_nonfinite >= 20:
                    status = _core.STATUS_NONFINITE
                    break
                h = hh * MIN_FACTOR
                rejected = True
                continue
            n_nonfinite = 0
            if err <= 1.0:
                if err == 0.0:
                    factor = MAX_FACTOR
                else:
                    factor = min(MAX_FACTOR, SAFETY * err ** (-alpha) * err_old ** pi_beta)
                if rejected:
                    factor = min(1.0, factor)
                err_old = max(err, 1e-4)
                h = hh * factor
                break
            h = hh * max(MIN_FACTOR, SAFETY * err ** (-exponent))
            rejected = True
            nrejected += 1
        if status != 0:
            break
        nsteps += 1
        f_new = K[n_stages]
        if _core.needs_dense(t_new, y, y_new, t_eval, i_eval, ev_omega, ev_top):
            _core.hermite_F(y, y_new, f, f_new, hh, F)
            if method == 0:
                for c in range(2):
                    acc = 0.0
                    for j in range(7):
                        acc += DOPRI5_D[j] * K[j, c]
                    F[3, c] = hh * acc
            else:
                for s in range(n_stages + 1, 16):
                    _stage_state(y, K, DOP853_A, s, hh, ys_stage)
                    rhs(t + DOP853_C[s] * hh, ys_stage, effects, K[s])
                nfev += 3
                for r in range(4):
                    for c in range(2):
                        acc = 0.0
                        for j in range(16):
                            acc += DOP853_D[r, j] * K[j, c]
                        F[3 + r, c] = hh * acc
            i_eval, ev_t, ev_y, ev_kind, ev_dir, n_ev = _core.dense_step(
                t, t_new, hh, y, y_new, F, m_dense, t_eval, i_eval, ys, ev_omega, ev_top,
                ev_t, ev_y, ev_kind, ev_dir, n_ev)
        ts_steps, ys_steps, n_steps_out = _core.accept(y, y_new, f, f_new, t_new, save_steps,
                                                       ts_steps, ys_steps, n_steps_out)
        t = t_new

    return _core.finish(save_steps, ts_steps, ys_steps, n_steps_out, t_eval, i_eval, ys,
                        status, nfev, nsteps, nrejected, t, y, ev_t, ev_y, ev_kind, ev_dir,
                        n_ev)


@numba.njit(cache=True, error_model="numpy")
def dopri5(y0, t0, t1, t_eval, save_steps, effects, rtol, atol, first_step, max_step,
           max_steps, ev_omega, ev_top, pi_beta):
    """Dormand-Prince 5(4) with Hairer's 4th-order dense output."""
    return _integrate(0, y0, t0, t1, t_eval, save_steps, effects, rtol, atol, first_step,
                      max_step, max_steps, ev_omega, ev_top, pi_beta)


@numba.njit(cache=True, error_model="numpy")
def dop853(y0, t0, t1, t_eval, save_steps, effects, rtol, atol, first_step, max_step,
           max_steps, ev_omega, ev_top, pi_beta):
    """Hairer's DOP853, 8(5,3), with its 7th-order dense output."""
    return _integrate(1, y0, t0, t1, t_eval, save_steps, effects, rtol, atol, first_step,
                      max_step, max_steps, ev_omega, ev_top, pi_beta)
