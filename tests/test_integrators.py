"""Compiled integrators against independent references.

References: the undamped pendulum's exact solution (Jacobi elliptic functions), the damped
linear oscillator's closed form, SciPy's solve_ivp DOP853 at rtol 1e-13 (driven case),
SciPy's published tableaux. Two effect combinations are compiled for most tests (elastic
only; elastic + damping), a third (with the drive) for the drive tests.
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.integrate._ivp import dop853_coefficients as scipy_dop853
from scipy.integrate._ivp.rk import RK45
from scipy.special import ellipj, ellipk

from enneper_sym import equation as E
from enneper_sym.integrators import METHODS, SaveAt, StepControl, solve
from enneper_sym.integrators import _tableaus as T

FREE = E.make_effects([1.0, 1.0])  # I = k = 1: omega0 = 1
FIXED = ("rk4", "verlet", "yoshida4")


def pendulum_exact(theta0):
    """Released from rest at theta0: theta = 2 asin(s sn(K - t | m)), omega = -2 s cn."""
    s = np.sin(theta0 / 2)
    m = s * s
    K = ellipk(m)

    def exact(t):
        sn, cn, _, _ = ellipj(K - np.asarray(t), m)
        return np.array([2 * np.arcsin(s * sn), -2 * s * cn])

    return exact, 4 * K


def fixed_step(method, h):
    """Keyword arguments for a run with every step equal to h (adaptive: control disabled)."""
    if method in FIXED:
        return dict(dt=h)
    return dict(rtol=1e10, atol=1e10, first_step=h, max_step=h)


# ---------------------------------------------------------------- coefficients

def test_dop853_tableau_is_hairers_as_in_scipy():
    for name in ("A", "B", "C", "E3", "E5", "D"):
        assert np.array_equal(getattr(T, f"DOP853_{name}"), getattr(scipy_dop853, name)), name


def test_dopri5_tableau_and_dense_output():
    assert np.array_equal(T.DOPRI5_A[:6, :5], RK45.A)
    assert np.array_equal(T.DOPRI5_B[:6], RK45.B)
    np.testing.assert_array_equal(np.abs(T.DOPRI5_E), np.abs(RK45.E))
    assert np.array_equal(T.DOPRI5_D, RK45.P[:, 3])


def test_dopri5_dense_output_satisfies_order_4_conditions():
    A = np.zeros((7, 7))
    A[:, :6] = T.DOPRI5_A
    c, b, d = T.DOPRI5_C, A[6], T.DOPRI5_D
    assert np.array_equal(b, T.DOPRI5_B)
    e1, e7 = np.eye(7)[0], np.eye(7)[6]
    for x in (0.13, 0.5, 0.87):
        # y(x) = y0 + h sum b_i(x) k_i from the Hairer form F0..F3
        bx = x * (b + (1 - x) * ((e1 - b) + x * ((2 * b - e1 - e7) + (1 - x) * d)))
        Ac = A @ c
        conds = [(bx.sum(), x), (bx @ c, x**2 / 2), (bx @ c**2, x**3 / 3),
                 (bx @ Ac, x**3 / 6), (bx @ c**3, x**4 / 4), (bx @ (c * Ac), x**4 / 8),
                 (bx @ (A @ c**2), x**4 / 12), (bx @ (A @ Ac), x**4 / 24)]
        for got, want in conds:
            assert got == pytest.approx(want, abs=1e-14)


def test_dop853_order_8_conditions_tall_tree():
    A, c, b = T.DOP853_A[:12, :12], T.DOP853_C[:12], T.DOP853_B
    for k in range(1, 9):
        assert b @ c ** (k - 1) == pytest.approx(1 / k, abs=1e-14)
    v = c.copy()
    for k in range(2, 9):  # b A^(k-2) c = 1/k!
        assert b @ v == pytest.approx(1 / np.prod(np.arange(1, k + 1)), abs=1e-14)
        v = A @ v


# ---------------------------------------------------------------- exact references

@pytest.mark.parametrize("method, opts, tol", [
    ("dopri5", dict(rtol=1e-11, atol=1e-13), 2e-8),
    ("dop853", dict(rtol=1e-13, atol=1e-15), 1e-10),
])
def test_large_amplitude_pendulum_exact(method, opts, tol):
    # theta0 = 2.8 rad, near the separatrix: five periods amplify the local error ~1e3 times
    exact, period = pendulum_exact(2.8)
    t_eval = np.linspace(0, 5 * period, 257)
    sol = solve(method, [2.8, 0.0], (0, 5 * period), t_eval=t_eval, args=FREE, **opts)
    assert sol.status == 0 and sol.success and sol.njev == 0
    assert np.array_equal(sol.t, t_eval) and sol.y.shape == (2, 257)
    err = np.max(np.abs(sol.y - exact(t_eval)))
    assert err < tol
    # the same algorithm as SciPy's RK45 / DOP853: same error, same work (to a few %)
    ref = solve_ivp(lambda t, y: [y[1], -np.sin(y[0])], (0, 5 * period), [2.8, 0.0],
                    method={"dopri5": "RK45", "dop853": "DOP853"}[method], t_eval=t_eval,
                    **opts)
    assert err == pytest.approx(np.max(np.abs(ref.y - exact(t_eval))), rel=0.05)
    assert sol.nfev == pytest.approx(ref.nfev, rel=0.05)


def test_turning_points_at_the_exact_half_periods():
    theta0 = 2.0
    exact, period = pendulum_exact(theta0)
    sol = solve("dop853", [theta0, 0.0], (0, 10.2 * period), args=FREE, rtol=1e-13,
                atol=1e-15, events=("omega_zero",))
    (t_ev,), (y_ev,), (d_ev,) = sol.t_events, sol.y_events, sol.direction_events
    n = np.arange(1, 21)
    assert t_ev.shape == (20,)  # no event at the release from rest, none twice
    np.testing.assert_allclose(t_ev, n * period / 2, rtol=0, atol=1e-11)
    np.testing.assert_allclose(y_ev[:, 0], theta0 * (-1.0) ** n, atol=1e-11)
    assert np.max(np.abs(y_ev[:, 1])) < 1e-11
    # at t = T/2 theta is at its trough: omega goes from negative to positive
    assert np.array_equal(d_ev, np.where(n % 2 == 1, 1, -1))


@pytest.mark.parametrize("method", ["dopri5", "dop853", "rk4"])
def test_over_the_top_crossings_of_the_spinning_pendulum(method):
    # theta0 = 0, omega0 = w > 2: theta = 2 am(w t / 2 | 4 / w^2); theta = (2j+1) pi at
    # t_j = (2j + 1) 2 K(m) / w
    w = 2.5
    m = 4 / w**2
    t_j = (2 * np.arange(8) + 1) * 2 * ellipk(m) / w
    opts = dict(dt=2e-3) if method == "rk4" else dict(rtol=1e-12, atol=1e-14)
    sol = solve(method, [0.0, w], (0, t_j[-1] + 0.5), args=FREE,
                events=("over_top", "omega_zero"), **opts)
    t_top, t_peak = sol.t_events
    assert t_peak.size == 0
    np.testing.assert_allclose(t_top, t_j, atol=1e-9)
    np.testing.assert_allclose(sol.y_events[0][:, 0], (2 * np.arange(8) + 1) * np.pi, atol=1e-9)
    assert np.all(sol.direction_events[0] == 1)


def test_over_the_top_backwards():
    sol = solve("dop853", [0.0, -3.0], (0, 10.0), args=FREE, events=("over_top",),
                rtol=1e-10, atol=1e-12)
    levels = sol.y_events[0][:, 0]
    assert levels.size >= 3 and np.all(sol.direction_events[0] == -1)
    np.testing.assert_allclose(levels, -(2 * np.arange(levels.size) + 1) * np.pi, atol=1e-8)


def test_damped_linear_oscillator_small_amplitude():
    # I theta'' + 2 beta theta' + k theta = 0: theta = e^(-g t)(a cos wd t + b sin wd t)
    inertia, k, beta = 1.0, 4.0, 0.15
    g = beta / inertia
    wd = np.sqrt(k / inertia - g**2)
    a0, v0 = 1e-5, 0.0
    t = np.linspace(0, 30, 301)
    theta = np.exp(-g * t) * (a0 * np.cos(wd * t) + (v0 + g * a0) / wd * np.sin(wd * t))
    eff = E.make_effects([inertia, k], damping=[beta])
    for method, opts in [("dopri5", dict(rtol=1e-11, atol=1e-17)),
                         ("dop853", dict(rtol=1e-12, atol=1e-18))]:
        sol = solve(method, [a0, v0], (0, 30), t_eval=t, args=eff, **opts)
        # sin(theta) = theta (1 - theta^2/6): the model is linear to ~2e-11 relative
        assert np.max(np.abs(sol.y[0] - theta)) < 2e-15, method


# ---------------------------------------------------------------- orders

ORDERS = [("rk4", 4, 0.05 / 2 ** np.arange(4)),
          ("dopri5", 5, 0.2 / 2 ** np.arange(4)),
          ("dop853", 8, np.array([0.5, 0.35, 0.25, 0.18])),
          ("verlet", 2, 0.1 / 2 ** np.arange(4)),
          ("yoshida4", 4, 0.1 / 2 ** np.arange(4))]


@pytest.mark.parametrize("method, order, steps", ORDERS)
def test_observed_order_and_dense_output(method, order, steps):
    exact, _ = pendulum_exact(1.0)
    t1 = 10.0
    node_err, dense_err = [], []
    for h in steps:
        n = int(round(t1 / h))
        h = t1 / n
        nodes = np.arange(1, n + 1) * h
        mids = (np.arange(n) + 0.5) * h
        a = solve(method, [1.0, 0.0], (0, t1), t_eval=nodes, args=FREE, **fixed_step(method, h))
        b = solve(method, [1.0, 0.0], (0, t1), t_eval=mids, args=FREE, **fixed_step(method, h))
        # adaptive with control disabled: t accumulates h, a last sliver step may remain
        assert n <= a.nsteps <= n + 1 and n <= b.nsteps <= n + 1
        node_err.append(np.max(np.abs(a.y - exact(nodes))))
        dense_err.append(np.max(np.abs(b.y - exact(mids))))
    hs = t1 / np.round(t1 / steps)
    slope = np.polyfit(np.log(hs), np.log(node_err), 1)[0]
    dense_slope = np.polyfit(np.log(hs), np.log(dense_err), 1)[0]
    assert abs(slope - order) < 0.25, (slope, node_err)
    assert abs(dense_slope - order) < 0.3, (dense_slope, dense_err)
    # between steps the interpolant is as good as the steps themselves
    assert np.all(np.array(dense_err) < 3 * np.array(node_err))


def test_work_precision_tolerance_slopes():
    """Error against tolerance: proportional for both adaptive methods, DOP853 cheaper."""
    exact, period = pendulum_exact(2.5)
    t_eval = np.linspace(0, 3 * period, 50)
    rows = {}
    for method in ("dopri5", "dop853"):
        errs, work = [], []
        for rtol in (1e-6, 1e-8, 1e-10):
            sol = solve(method, [2.5, 0.0], (0, 3 * period), t_eval=t_eval, args=FREE,
                        rtol=rtol, atol=rtol * 1e-2)
            errs.append(np.max(np.abs(sol.y - exact(t_eval))))
            work.append(sol.nfev)
        rows[method] = (errs, work)
        slope = np.polyfit(np.log([1e-6, 1e-8, 1e-10]), np.log(errs), 1)[0]
        assert 0.7 < slope < 1.3, (method, slope, errs)
        # nfev grows like tol^(-1/(q+1)): q = 4 gives ~2.5x per two decades, q = 7 ~1.8x
    assert rows["dop853"][1][-1] < rows["dopri5"][1][-1]


# ---------------------------------------------------------------- symplectic

@pytest.mark.parametrize("method, bound", [("verlet", 5e-2), ("yoshida4", 2e-3)])
def test_symplectic_energy_bounded_over_1e5_periods(method, bound):
    theta0 = 1.0
    _, period = pendulum_exact(theta0)
    n_periods = 100_000
    h = period / 20
    n = 20 * n_periods
    t1 = n * h
    stride = 997  # sample at step points (no interpolation), spread over all phases
    t_eval = np.arange(0, n + 1, stride) * h
    sol = solve(method, [theta0, 0.0], (0, t1), t_eval=t_eval, args=FREE, dt=h)
    assert sol.status == 0 and sol.nsteps == n
    e0 = 1 - np.cos(theta0)
    energy = E.energy(sol.y, FREE[0]).sum(axis=0)
    rel = np.abs(energy - e0) / e0
    tenth = rel.size // 10
    first, last = rel[:tenth].max(), rel[-tenth:].max()
    assert rel.max() < bound
    assert last < 1.5 * first  # no secular drift over 1e5 periods
    # a non-symplectic method of higher order drifts: RK4, same step, over 1e3 periods
    if method == "verlet":
        short = np.arange(0, 20_000 + 1, 97) * h
        rk = solve("rk4", [theta0, 0.0], (0, short[-1]), t_eval=short, args=FREE, dt=h)
        drift = (E.energy(rk.y, FREE[0]).sum(axis=0) - e0) / e0
        assert drift[-1] < 0 and abs(drift[-1]) > 5 * abs(drift[len(drift) // 10])


def test_symplectic_refuses_damping():
    eff = E.make_effects([1.0, 1.0], damping=[0.1])
    with pytest.raises(ValueError, match="symplectic"):
        solve("verlet", [1.0, 0.0], (0, 1), args=eff, dt=0.1)


# ---------------------------------------------------------------- effects in or out

@pytest.mark.parametrize("method", ["dopri5", "dop853"])
def test_damping_left_out_equals_zero_damping(method):
    t_eval = np.linspace(0, 50, 101)
    kw = dict(t_eval=t_eval, rtol=1e-9, atol=1e-12, events=("omega_zero",))
    absent = solve(method, [2.0, 0.3], (0, 50), args=FREE, **kw)
    zero = solve(method, [2.0, 0.3], (0, 50), args=E.make_effects([1.0, 1.0], damping=[0.0]),
                 **kw)
    assert np.array_equal(absent.y, zero.y)
    assert np.array_equal(absent.t_events[0], zero.t_events[0])
    assert (absent.nfev, absent.nsteps) == (zero.nfev, zero.nsteps)


# ---------------------------------------------------------------- drive

def _drive(m1=1.0):
    """A drive with Q of order 0.3 I omega0^2 (the normalization of m2 is read off Q)."""
    base = dict(f=0.2, r_m=0.04, phi_m=0.0, theta_bar=0.0, c=0.7, R=0.05, d=0.05,
                m1=m1, m2=1.0, mu0=4e-7 * np.pi, a_h=1.0, a_t=0.0, a_z=0.0,
                b_h=0.0, b_t=0.0, b_z=1.0)
    if m1 == 0.0:
        base["m2"] = _drive.m2
        return E.drive_parameters(**base)
    q = max(abs(E.drive_torque(th, t, E.drive_parameters(**base)))
            for th in np.linspace(-1, 1, 9) for t in np.linspace(0, 5, 11))
    base["m2"] = _drive.m2 = 0.3 / q
    return E.drive_parameters(**base)




def test_driven_against_scipy_dop853():
    eff = E.make_effects([1.0, 1.0], damping=[0.05], drive=_drive())
    t_eval = np.linspace(0, 40, 201)
    ref = solve_ivp(lambda t, y: E.evaluate(t, y, eff), (0, 40), [0.5, 0.0], method="DOP853",
                    rtol=1e-13, atol=1e-15, t_eval=t_eval)
    for method, opts, tol in [("dop853", dict(rtol=1e-12, atol=1e-14), 1e-9),
                              ("dopri5", dict(rtol=1e-10, atol=1e-12), 1e-7),
                              ("rk4", dict(dt=2e-3), 1e-8)]:
        sol = solve(method, [0.5, 0.0], (0, 40), t_eval=t_eval, args=eff, **opts)
        assert sol.status == 0
        assert np.max(np.abs(sol.y - ref.y)) < tol, method


def test_drive_left_out_equals_zero_moment():
    damp = E.make_effects([1.0, 1.0], damping=[0.05])
    _drive()
    zero = E.make_effects([1.0, 1.0], damping=[0.05], drive=_drive(m1=0.0))
    t_eval = np.linspace(0, 20, 81)
    a = solve("dop853", [0.5, 0.0], (0, 20), t_eval=t_eval, args=damp, rtol=1e-10, atol=1e-12)
    b = solve("dop853", [0.5, 0.0], (0, 20), t_eval=t_eval, args=zero, rtol=1e-10, atol=1e-12)
    assert np.array_equal(a.y, b.y)


# ---------------------------------------------------------------- outputs and failures

def test_every_step_is_returned_without_t_eval():
    sol = solve("dopri5", [1.0, 0.0], (0, 10), args=FREE, rtol=1e-8, atol=1e-10)
    assert sol.t[0] == 0 and sol.t[-1] == 10 and sol.t.size == sol.nsteps + 1
    assert np.all(np.diff(sol.t) > 0) and sol.nfev == 1 + 1 + 6 * (sol.nsteps + sol.nrejected)


def test_max_steps_is_a_status():
    sol = solve("dop853", [1.0, 0.0], (0, 1000), t_eval=[0.0, 500.0, 1000.0], args=FREE,
                max_steps=10)
    assert sol.status == -1 and not sol.success and "max_steps" in sol.message
    assert sol.nsteps == 10 and sol.t.tolist() == [0.0] and sol.t_final < 1000
    fixed = solve("rk4", [1.0, 0.0], (0, 1000), args=FREE, dt=0.1, max_steps=5)
    assert fixed.status == -1 and fixed.nsteps == 5 and fixed.t.size == 6


def test_step_size_underflow_is_a_status():
    # at t = 1 the spacing of floats is 2.2e-16: no step can meet a tolerance of 1e-300
    sol = solve("dopri5", [1.0, 0.0], (1.0, 11.0), args=FREE, rtol=1e-300, atol=1e-300)
    assert sol.status == -2 and "step size" in sol.message and not sol.success


@pytest.mark.parametrize("method", METHODS)
def test_non_finite_state_is_a_status(method):
    opts = dict(dt=0.1) if method in FIXED else {}
    sol = solve(method, [np.nan, 0.0], (0, 1), args=FREE, **opts)
    assert sol.status == -3 and "non-finite" in sol.message and sol.nsteps == 0
    # overflow within a run: omega0 = 1e308, theta passes the largest float in the first step
    if method in FIXED:
        sol = solve(method, [0.0, 1e308], (0, 10), args=FREE, dt=2.0)
        assert sol.status == -3 and sol.nsteps == 1


@pytest.mark.parametrize("kwargs, message", [
    (dict(method="euler"), "unknown method"),
    (dict(method="rk4"), "fixed-step"),
    (dict(t_span=(1.0, 0.0)), "t1 > t0"),
    (dict(t_eval=[0.5, 0.2]), "sorted"),
    (dict(events=("zero",)), "unknown events"),
    (dict(y0=[1.0, 0.0, 0.0]), "theta.*omega"),
    (dict(args=(np.array([1, 1]), None, None, None)), "float64"),
    (dict(args=(np.array([1.0, 1.0]), None, None, None, None)), "4 entries"),
    (dict(system="nonesuch"), "unknown system"),
    (dict(rtol=-1.0), "rtol must be > 0"),
    (dict(max_step=0.0), "max_step must be > 0"),
    (dict(t_eval=[0.5, np.nan]), "finite"),
    (dict(save=SaveAt(), t_eval=[0.5]), "not both"),
    (dict(control=StepControl(), rtol=1e-3), "not both"),
])
def test_bad_arguments_are_refused(kwargs, message):
    args = dict(method="dopri5", y0=[1.0, 0.0], t_span=(0.0, 1.0), args=FREE)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        solve(**args)


def test_cache_guard_drops_stale_callers(tmp_path):
    """Numba keys a cache on the caller's own file: a changed callee must drop it."""
    from types import SimpleNamespace

    from enneper_sym import _cache_guard

    src = tmp_path / "callee.py"
    src.write_text("x = 1\n")
    cache = tmp_path / "cache"
    cache.mkdir()

    def caller():
        pass

    caller.__code__ = caller.__code__.replace(co_filename=str(tmp_path / "rk.py"))
    disp = SimpleNamespace(_cache=SimpleNamespace(_cache_path=str(cache)), py_func=caller)
    stale = [cache / "rk.dopri5-10.py311.nbi", cache / "rk.dopri5-10.py311.1.nbc"]
    other = cache / "geometry.surface-3.py311.nbi"
    for f in (*stale, other):
        f.write_text("")
    _cache_guard.guard("t", [disp], [src])  # first sight: no stamp, drop
    assert not any(f.exists() for f in stale) and other.exists()
    for f in stale:
        f.write_text("")
    _cache_guard.guard("t", [disp], [src])  # unchanged sources: keep
    assert all(f.exists() for f in stale)
    src.write_text("x = 2\n")
    _cache_guard.guard("t", [disp], [src])  # a callee changed: drop
    assert not any(f.exists() for f in stale) and other.exists()
