"""Fixed-step integrators, fully compiled: classical RK4 and symplectic splittings.

The interval [t0, t1] is cut into ``n`` equal steps, ``h = (t1 - t0)/n``, ``t_i = t0 + i h``
(computed, not accumulated). Output at t_eval and events use the cubic Hermite interpolant
through the step's end values and derivatives (:mod:`._core`).

Symplectic splittings (kick-drift-kick compositions, for scenes without damping and drive,
where theta'' = a(theta) is a separable Hamiltonian system): per step,

    kick b_0, drift a_0, kick b_1, ..., drift a_{s-1}, kick b_s

with ``omega += b_i h a(theta)`` and ``theta += a_i h omega``; the last kick's acceleration
is the next step's first (one evaluation per drift). ``VERLET`` is velocity Verlet (order
2), ``YOSHIDA4`` the Forest-Ruth / Yoshida triple-jump composition of three Verlet steps
(order 4). Both are symplectic and time-reversible; their energy error stays bounded.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from enneper_sym.equation import rhs

from . import _core

_CBRT2 = 2.0 ** (1.0 / 3.0)
_W1 = 1.0 / (2.0 - _CBRT2)
_W0 = -_CBRT2 / (2.0 - _CBRT2)

#: (drift coefficients a, kick coefficients b), len(b) = len(a) + 1.
VERLET = (np.array([1.0]), np.array([0.5, 0.5]))
YOSHIDA4 = (np.array([_W1, _W0, _W1]),
            np.array([0.5 * _W1, 0.5 * (_W1 + _W0), 0.5 * (_W0 + _W1), 0.5 * _W1]))


@numba.njit(cache=True, error_model="numpy")
def rk4(y0, t0, t1, n, t_eval, save_steps, effects, max_steps, ev_omega, ev_top):
    """Classical 4th-order Runge-Kutta with n equal steps."""
    h = (t1 - t0) / n
    y = y0.copy()
    y_new = np.empty(2)
    tmp = np.empty(2)
    k1 = np.empty(2)
    k2 = np.empty(2)
    k3 = np.empty(2)
    k4 = np.empty(2)
    f_new = np.empty(2)
    F = np.zeros((3, 2))
    ys, i_eval, ts_steps, ys_steps = _core.outputs_init(t0, y0, t_eval, save_steps)
    n_out = 1
    ev_t, ev_y, ev_kind, ev_dir, n_ev = _core.event_buffers()
    status = _core.STATUS_SUCCESS
    rhs(t0, y, effects, k1)
    nfev = 1
    if not _core.all_finite(k1) or not _core.all_finite(y):
        status = _core.STATUS_NONFINITE
    t = t0
    nsteps = 0
    i = 0
    while status == 0 and i < n:
        if nsteps >= max_steps:
            status = _core.STATUS_MAX_STEPS
            break
        t_new = t1 if i + 1 == n else t0 + (i + 1) * h
        hh = t_new - t
        for c in range(2):
            tmp[c] = y[c] + 0.5 * hh * k1[c]
        rhs(t + 0.5 * hh, tmp, effects, k2)
        for c in range(2):
            tmp[c] = y[c] + 0.5 * hh * k2[c]
        rhs(t + 0.5 * hh, tmp, effects, k3)
        for c in range(2):
            tmp[c] = y[c] + hh * k3[c]
        rhs(t_new, tmp, effects, k4)
        for c in range(2):
            y_new[c] = y[c] + hh / 6.0 * (k1[c] + 2.0 * k2[c] + 2.0 * k3[c] + k4[c])
        rhs(t_new, y_new, effects, f_new)
        nfev += 4
        nsteps += 1
        i += 1
        if not (_core.all_finite(y_new) and _core.all_finite(f_new)):
            status = _core.STATUS_NONFINITE
            break
        if _core.needs_dense(t_new, y, y_new, t_eval, i_eval, ev_omega, ev_top):
            _core.hermite_F(y, y_new, k1, f_new, hh, F)
            i_eval, ev_t, ev_y, ev_kind, ev_dir, n_ev = _core.dense_step(
                t, t_new, hh, y, y_new, F, 3, t_eval, i_eval, ys, ev_omega, ev_top,
                ev_t, ev_y, ev_kind, ev_dir, n_ev)
        ts_steps, ys_steps, n_out = _core.accept(y, y_new, k1, f_new, t_new, save_steps,
                                                 ts_steps, ys_steps, n_out)
        t = t_new
    return _core.finish(save_steps, ts_steps, ys_steps, n_out, t_eval, i_eval, ys, status, nfev,
                        nsteps, 0, t, y, ev_t, ev_y, ev_kind, ev_dir, n_ev)


@numba.njit(cache=True, error_model="numpy")
def splitting(y0, t0, t1, n, drift, kick, t_eval, save_steps, effects, max_steps,
              ev_omega, ev_top):
    """Symplectic kick-drift-kick composition (see module doc) with n equal steps.

    The acceleration is rhs(...)[1]; it must not depend on omega (no damping) nor on t (no
    drive): solve() refuses those scenes for the symplectic methods.
    """
    h = (t1 - t0) / n
    s = drift.shape[0]
    y = y0.copy()
    y_new = np.empty(2)
    f_old = np.empty(2)
    f_new = np.empty(2)
    F = np.zeros((3, 2))
    ys, i_eval, ts_steps, ys_steps = _core.outputs_init(t0, y0, t_eval, save_steps)
    n_out = 1
    ev_t, ev_y, ev_kind, ev_dir, n_ev = _core.event_buffers()
    status = _core.STATUS_SUCCESS
    rhs(t0, y, effects, f_old)
    nfev = 1
    if not _core.all_finite(f_old) or not _core.all_finite(y):
        status = _core.STATUS_NONFINITE
    t = t0
    nsteps = 0
    i = 0
    while status == 0 and i < n:
        if nsteps >= max_steps:
            status = _core.STATUS_MAX_STEPS
            break
        t_new = t1 if i + 1 == n else t0 + (i + 1) * h
        hh = t_new - t
        theta = y[0]
        omega = y[1]
        accel = f_old[1]
        tau = t
        for j in range(s):
            omega += kick[j] * hh * accel
            theta += drift[j] * hh * omega
            tau += drift[j] * hh
            y_new[0] = theta
            y_new[1] = omega
            rhs(tau, y_new, effects, f_new)
            accel = f_new[1]
        omega += kick[s] * hh * accel
        y_new[0] = theta
        y_new[1] = omega
        f_new[0] = omega  # dtheta/dt at the synchronized state
        nfev += s
        nsteps += 1
        i += 1
        if not (_core.all_finite(y_new) and math.isfinite(accel)):
            status = _core.STATUS_NONFINITE
            break
        if _core.needs_dense(t_new, y, y_new, t_eval, i_eval, ev_omega, ev_top):
            _core.hermite_F(y, y_new, f_old, f_new, hh, F)
            i_eval, ev_t, ev_y, ev_kind, ev_dir, n_ev = _core.dense_step(
                t, t_new, hh, y, y_new, F, 3, t_eval, i_eval, ys, ev_omega, ev_top,
                ev_t, ev_y, ev_kind, ev_dir, n_ev)
        ts_steps, ys_steps, n_out = _core.accept(y, y_new, f_old, f_new, t_new, save_steps,
                                                 ts_steps, ys_steps, n_out)
        t = t_new
    return _core.finish(save_steps, ts_steps, ys_steps, n_out, t_eval, i_eval, ys, status, nfev,
                        nsteps, 0, t, y, ev_t, ev_y, ev_kind, ev_dir, n_ev)
