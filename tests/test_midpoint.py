"""The energy-consistent implicit midpoint (integrators.midpoint) on a small sparse system.

A damped, driven chain of masses with quartic springs and one massless dof held by its
springs (an algebraic row, like the shell's director angles): against SciPy's DOP853 on
the same index-1 system (the massless dof solved by brentq at every evaluation).
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sps
from scipy.integrate import solve_ivp
from scipy.optimize import brentq

from enneper_sym.integrators import MESSAGES, STATUS_MAX_STEPS, STATUS_SUCCESS
from enneper_sym.integrators.midpoint import SecondOrderSystem, solve_midpoint

N = 5  # masses; dof N is massless, tied to mass 1
K, ALPHA, KAPPA, GAMMA, C0, F, OMEGA = 4.0, 3.0, 2.0, 5.0, 0.05, 0.3, 1.7
MASS = np.r_[np.linspace(1.0, 2.0, N), 0.0]


def _chain(q, t):
    x, y = q[:N], q[N]
    stretch = np.diff(np.r_[0.0, x, 0.0])
    v = (K / 2 * stretch**2 + ALPHA / 4 * stretch**4).sum()
    v += KAPPA / 2 * (y - x[1]) ** 2 + GAMMA / 4 * y**4 - F * np.cos(OMEGA * t) * x[3]
    tension = K * stretch + ALPHA * stretch**3
    grad = np.zeros(N + 1)
    grad[:N] = tension[:-1] - tension[1:]
    grad[1] -= KAPPA * (y - x[1])
    grad[3] -= F * np.cos(OMEGA * t)
    grad[N] = KAPPA * (y - x[1]) + GAMMA * y**3
    stiff = K + 3 * ALPHA * stretch**2
    main = np.r_[stiff[:-1] + stiff[1:], KAPPA + 3 * GAMMA * y**2]
    main[1] += KAPPA
    off = -stiff[1:-1]
    hessian = sps.diags([main, np.r_[off, 0.0], np.r_[off, 0.0]], [0, 1, -1]).tolil()
    hessian[1, N] = hessian[N, 1] = -KAPPA
    return v, grad, hessian.tocsr()


def _damping(q, u):
    c = np.r_[np.full(N, C0), 0.0]
    return 0.5 * c @ u**2, c * u, sps.diags(c).tocsr()


SYSTEM = SecondOrderSystem(MASS, lambda q, u, t: (_chain(q, t)[1], _damping(q, u)[1]),
                           lambda q, t: (_chain(q, t)[2], _damping(q, 0 * q)[2]),
                           lambda q, t: _chain(q, t)[0])
Q0 = np.r_[0.3, -0.2, 0.5, 0.1, -0.4, 0.0]
V0 = np.r_[0.0, 0.4, 0.0, -0.3, 0.2, 0.0]


def _held(x):
    return brentq(lambda y: KAPPA * (y - x[1]) + GAMMA * y**3, -10, 10, xtol=1e-15)


def _reference(t_end):
    def rhs(t, s):
        q = np.r_[s[:N], _held(s[:N])]
        _, grad, _ = _chain(q, t)
        return np.r_[s[N:], -(grad[:N] + C0 * s[N:]) / MASS[:N]]

    return solve_ivp(rhs, (0, t_end), np.r_[Q0[:N], V0[:N]], method="DOP853", rtol=1e-12,
                     atol=1e-13).y[:N, -1]


def _start():
    q = Q0.copy()
    q[N] = _held(q[:N])
    return q


def test_energy_balance_is_exact_up_to_newton():
    sol = solve_midpoint(SYSTEM, _start(), V0, (0.0, 6.0), dt=0.05, t_eval=np.linspace(0, 6, 13))
    assert sol.status == STATUS_SUCCESS and sol.message == MESSAGES[STATUS_SUCCESS]
    b = sol.balance
    start = b["kinetic"][0] + SYSTEM.energy(_start(), 0.0)
    residual = b["kinetic"] + b["potential_path"] + b["dissipated"] - b["kinetic"][0]
    assert b["dissipated"][-1] > 0.1 * start  # the damping is not negligible
    assert np.abs(residual).max() < 1e-10 * start  # observed 1e-14


def test_second_order_against_dop853():
    exact = _reference(3.0)
    errors = [np.abs(solve_midpoint(SYSTEM, _start(), V0, (0.0, 3.0), dt=dt).y_final[:N]
                     - exact).max() for dt in (0.04, 0.02, 0.01)]
    orders = np.log2(np.array(errors[:-1]) / errors[1:])
    assert ((orders > 1.9) & (orders < 2.1)).all(), (errors, orders)


def test_adaptive_steps_follow_the_tolerance():
    exact = _reference(3.0)
    runs = [solve_midpoint(SYSTEM, _start(), V0, (0.0, 3.0), dt=1e-3, rtol=rtol, atol=rtol)
            for rtol in (1e-4, 1e-6)]
    errors = [np.abs(r.y_final[:N] - exact).max() for r in runs]
    assert all(r.status == STATUS_SUCCESS for r in runs)
    assert runs[1].nsteps > 3 * runs[0].nsteps and errors[1] < errors[0] / 10, errors


def test_max_steps_status():
    sol = solve_midpoint(SYSTEM, _start(), V0, (0.0, 3.0), dt=0.01, max_steps=3)
    assert sol.status == STATUS_MAX_STEPS and not sol.success and sol.nsteps == 3


def test_bad_save_times_are_refused():
    with pytest.raises(ValueError, match="t_eval"):
        solve_midpoint(SYSTEM, _start(), V0, (0.0, 1.0), dt=0.1, t_eval=[2.0])


def test_a_save_time_is_landed_on_without_a_sliver_step():
    """Steps of 0.01 to 3: their float sum (t += h) falls 2e-14 short of 3 after 300 steps,
    which the 300th takes up, stretched by < 1e-6; a sliver step of 2e-14 of its own puts
    2/h^2 = 5e27 times the mass in Newton's matrix (the shell's small-angle release failed
    on one)."""
    sol = solve_midpoint(SYSTEM, _start(), V0, (0.0, 3.0), dt=0.01)
    assert sol.success and sol.nsteps == 300 and sol.t_final == 3.0
