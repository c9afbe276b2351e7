"""Hard cases (issue 6, point 3): each against an independent reference, with asserted
tolerances. The measured numbers quoted in the docstrings are from the development machine
(numba 0.68.1, SciPy 1.17.1, NumPy 2.4.6, x86-64 float64); the asserted tolerances leave a
margin over them. Runtime of this file: ~7 s warm (Numba cache loaded).

References: the elliptic-integral periods of the pendulum (scipy.special.ellipk /
ellipkm1), the closed-form overdamped linear solution (two real exponents), mpmath at 50
digits for the energies and curvature identities, SciPy's Mathieu characteristic values
(scipy.special.mathieu_a / mathieu_b), Liouville's formula det M = exp(-2 eps_mu T), and
scipy's solve_ivp DOP853 at rtol 1e-13 on the same compiled right-hand side.
"""

from __future__ import annotations

import functools
import math

import mpmath
import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.optimize import brentq
from scipy.special import ellipk, ellipkm1, mathieu_a, mathieu_b

from enneper_sym import engine, equation, floquet, geometry, integrators, scene
from enneper_sym.generated import geometry_n1, geometry_n2
from enneper_sym.generated.energy import elastic_energy

# A unit pendulum: omega0 = 2 pi (f0 = 1 Hz, period 1 s).
I_UNIT, K_UNIT = 1.0, 4.0 * math.pi**2
OMEGA0 = math.sqrt(K_UNIT / I_UNIT)
CONSERVATIVE = equation.make_effects((I_UNIT, K_UNIT))


def total_energy(y, elastic=(I_UNIT, K_UNIT)):
    return equation.energy(y, np.array(elastic)).sum(axis=0)


# --------------------------------------------------------------------------------------
# the separatrix
# --------------------------------------------------------------------------------------

@pytest.mark.parametrize("side", [-1, +1], ids=["below-libration", "above-rotation"])
def test_separatrix_classified_and_periods_match_elliptic_integrals(side):
    """E = 2k (1 + side 1e-9), started at theta = 0 with the matching omega.

    Libration (below): m = E/(2k) = sin^2(theta_max/2), T = 4 K(m)/omega0; omega_zero events
    are a half period apart and theta never reaches pi. Rotation (above):
    theta'^2 = 4 omega0^2 (m - sin^2(theta/2)) with m = E/(2k) > 1, so theta/2 covers pi in
    T = 2 K(1/m) / (omega0 sqrt(m)); over_top events are one T apart. m is that of the
    float initial state, in mpmath (the float omega shifts 1 - m by ~5e-8 relative).

    The period is ill-conditioned here: dT/T = -(dE/E) / (2 K(m) (1 - m)) ~ 4e7 dE/E.
    dop853 at rtol = 1e-13 keeps |dE|/E below ~8e-13 (asserted < 1e-11, 100 times inside
    the 1e-9 gap: the classification is never in doubt) and the measured periods are off
    by 6e-7 (first) growing to 6e-6 (fifth) below, 6e-7 / 1.4e-6 above, the energy
    error's amplification (asserted: first period 2e-6, all 1e-5). The analysis module's
    classification agrees (bounded / spinning).
    """
    from enneper_sym import analysis

    omega_start = math.sqrt(2.0 * 2.0 * K_UNIT * (1.0 + side * 1e-9) / I_UNIT)
    with mpmath.workdps(40):
        m_mp = mpmath.mpf(I_UNIT) * mpmath.mpf(omega_start) ** 2 / (4 * mpmath.mpf(K_UNIT))
        energy = float(2 * K_UNIT * m_mp)
        if side < 0:
            period = 4.0 * ellipkm1(float(1 - m_mp)) / OMEGA0  # K(m), 1 - m given exactly
        else:
            period = 2.0 * float(mpmath.ellipk(1 / m_mp)) / (OMEGA0 * float(mpmath.sqrt(m_mp)))
            assert period == pytest.approx(
                2.0 * ellipk(1.0 / float(m_mp)) / (OMEGA0 * math.sqrt(float(m_mp))), rel=1e-6)
    sol = integrators.solve("dop853", (0.0, omega_start), (0.0, 3.2 * period),
                            t_eval=np.linspace(0, 3.2 * period, 4001), args=CONSERVATIVE,
                            rtol=1e-13, atol=1e-14, events=("omega_zero", "over_top"))
    assert sol.status == 0
    e = total_energy(sol.y)
    drift = np.max(np.abs(e - energy)) / energy
    assert drift < 1e-11  # << the 1e-9 gap to the separatrix
    t_turn, t_top = sol.t_events
    if side < 0:  # libration: turning points, never over the top
        assert t_top.size == 0
        assert np.max(np.abs(sol.y[0])) < math.pi
        assert analysis.over_the_top_crossings(sol.y[0]) == 0
        assert analysis.regime(sol.t, sol.y[0]) == "bounded"
        measured = 2.0 * np.diff(t_turn)
        assert t_turn.size >= 5
    else:  # rotation: no turning point, theta increases through pi, 3 pi, 5 pi
        assert t_turn.size == 0
        assert np.all(np.diff(sol.y[0]) > 0)
        assert analysis.over_the_top_crossings(sol.y[0]) >= 3
        assert analysis.regime(sol.t, sol.y[0]) == "spinning"
        measured = np.diff(t_top)
        assert t_top.size >= 3
    assert measured[0] == pytest.approx(period, rel=2e-6)
    np.testing.assert_allclose(measured, period, rtol=1e-5)


# --------------------------------------------------------------------------------------
# the inverted pendulum
# --------------------------------------------------------------------------------------

def test_inverted_pendulum_within_1e_12_of_pi():
    """theta0 = pi - 1e-12, omega0 = 0. Leaving the top the motion is the hyperbolic escape
    phi = pi - theta = phi0 cosh(omega0 t); it is the libration with E = 2k cos^2(phi0/2),
    1 - m = sin^2(phi0/2) ~ 2.5e-25, reaching the bottom after a quarter period
    K(m)/omega0 = ellipkm1(1 - m)/omega0 (exact in the nonlinear pendulum).

    phi0 is the distance to pi of the float theta0, sin(theta0) (the float nearest
    pi - 1e-12 is off by up to 2e-16, 2e-4 of phi0). The representation of theta near pi
    (ulp(pi) = 4.4e-16, i.e. 4e-4 of phi0) bounds what any float64 solver can do: the
    times are sensitive to phi0 through ln(phi0), so to ~4e-4/(omega0 t) ~ 1.5e-5.
    Measured (dop853, rtol 1e-13, atol 1e-16): quarter period 9.6e-7, escape time to
    phi = 1e-3 (arccosh(phi/phi0)/omega0, O(phi^2) exact) 1.3e-6 relative; energy to
    6e-13 relative. Asserted 5e-6, 5e-6, 1e-11.

    The return to the opposite top is ill-conditioned and is not asserted in time: an
    energy error dE/E puts the turning point at phi ~ 2 sqrt(dE/E) instead of phi0, so
    reproducing the half period would need dE/E ~ 1e-24, below float64's 1e-16. Asserted
    only: the pendulum never goes over the top and turns within 1e-5 of -pi
    (measured 3e-7).
    """
    theta0 = math.pi - 1e-12
    phi0 = math.sin(theta0)  # exact distance to pi to ~1e-16 relative
    quarter = ellipkm1(math.sin(0.5 * phi0) ** 2) / OMEGA0
    t1 = 4.4 * quarter
    t = np.linspace(0.0, t1, 40001)
    sol = integrators.solve("dop853", (theta0, 0.0), (0.0, t1), t_eval=t,
                            args=CONSERVATIVE, rtol=1e-13, atol=1e-16,
                            events=("omega_zero", "over_top"))
    assert sol.status == 0 and np.all(np.isfinite(sol.y))
    theta = sol.y[0]

    def first_below(level):
        k = int(np.argmax(theta < level))
        return float(np.interp(-level, -theta[k - 1:k + 1], sol.t[k - 1:k + 1]))

    assert first_below(0.0) == pytest.approx(quarter, rel=5e-6)
    assert first_below(math.pi - 1e-3) == pytest.approx(math.acosh(1e-3 / phi0) / OMEGA0,
                                                       rel=5e-6)
    t_turn, t_top = sol.t_events
    assert t_top.size == 0  # never over the top
    assert np.min(theta) > -math.pi and np.min(theta) + math.pi < 1e-5
    e0 = 2.0 * K_UNIT * math.cos(0.5 * phi0) ** 2
    assert np.max(np.abs(total_energy(sol.y) - e0)) / e0 < 1e-11


# --------------------------------------------------------------------------------------
# the overdamped, stiff limit and very light sheets: engine "auto"
# --------------------------------------------------------------------------------------

def _overdamped_reference(sheet, theta0, t):
    """theta(t) of I th'' + 2 beta th' + k th = 0, th(0) = theta0, th'(0) = 0 (two real
    exponents, the slow one written cancellation-free: s1 = -k/(beta + sqrt(beta^2 - kI)))."""
    inertia, beta, k = sheet.inertia, sheet.damping, sheet.stiffness
    disc = math.sqrt(beta * beta - k * inertia)
    s1, s2 = -k / (beta + disc), -(beta + disc) / inertia
    return theta0 * (s2 * np.exp(s1 * t) - s1 * np.exp(s2 * t)) / (s2 - s1)


STIFF_CASES = [
    # (overrides, expected method); theta0 = 1e-6 so that sin(theta) = theta to 2e-13
    pytest.param(["sheet.aging=1e-6"], "dop853", id="fresh-delta1e-6"),
    pytest.param(["sheet.aging=1e-12"], "dop853", id="fresh-delta1e-12"),
    pytest.param(["sheet.density=1e-2"], "sdirk4", id="light-rho1e-2"),
    pytest.param(["sheet.density=1e-5", "sheet.aging=1e-6"], "sdirk4",
                 id="light-rho1e-5-fresh"),
    pytest.param(["sheet.density=1e-2", "sheet.r_edge=0.11", "sheet.R=0.3"], "sdirk4",
                 id="light-long"),
]


@pytest.mark.parametrize("overrides, expected", STIFF_CASES)
def test_stiff_limits_auto_stays_accurate_and_says_when_it_switches(overrides, expected):
    """The shipped paper-free-fresh scene pushed to delta -> 0 (f0 -> 0 at finite t_relax)
    and to very light (and long: larger r_edge, R) sheets, released at theta = 1e-6.

    delta -> 0: the stiffness ratio (2 beta)^2/(k I) reaches 4e7..4e13 but the run spans
    only ~18 relaxation times t_relax = I/beta (0.167 s), so dop853 leaves the fast mode
    in a few steps (measured 21 and 8 steps, 317 and 134 evaluations): auto keeps dop853
    and says so.
    Light sheets: t_relax ~ 1.5e-6 s (rho = 1e-2) to 1.5e-9 s (1e-5), ~2e6..2e9 relaxation
    times in 3 s: dop853 is held by stability to steps ~ t_relax (measured: 6.2e5 steps at
    rho = 1e-2, and max_steps = 1e7 exhausted, status -1, at rho = 1e-4); auto switches to
    the compiled L-stable SDIRK4 (engine.STIFF_METHOD) and the run's notes say so (measured
    11604, 2290 and 11595 evaluations in 892, 175, 891 steps; SciPy's Radau took 6058, 1310,
    6051). Asserted: the trajectory matches the closed form to 1e-8 of theta0 at the scene's
    rtol 1e-10 and atol 1e-18 (= 1e-12 theta0). Measured max error / theta0: 6e-14, 1.6e-12
    (dop853), 1.5e-11, 1e-15, 1.5e-11 (sdirk4; Radau 1.0e-11, 4e-16, 1.1e-11). With the
    scene's own atol 1e-12 (1e-6 of this theta0) the error is atol-bound, ~1e-6 of theta0.
    """
    s = scene.load("paper-free-fresh", overrides + [
        "state.theta=1e-6", "observables.orientation=false", "observables.energies=false",
        "time.output_step='10 ms'", "solver.atol=1e-18"])
    assert engine.stiffness_ratio(s) > engine.STIFF_RATIO or expected == "dop853"
    run = engine.simulate(s)
    assert run.method == expected
    assert run.solution.status == 0, run.solution.message
    assert np.all(np.isfinite(run.theta))
    auto_note = [n for n in run.notes if n.startswith("solver: auto")]
    assert len(auto_note) == 1
    if expected == "sdirk4":
        assert "switched to sdirk4" in auto_note[0] and "stiff" in auto_note[0]
        assert run.solution.nfev < 20_000
    else:
        assert "chose dop853" in auto_note[0]
        assert run.solution.nsteps < 1000
    ref = _overdamped_reference(s.sheet, 1e-6, run.t)
    assert np.max(np.abs(run.theta - ref)) / 1e-6 < 1e-8


def test_no_shipped_scene_switches():
    """The existing behaviour: every shipped scene still runs dop853 under auto."""
    for name in scene.shipped_scenes():
        assert not engine.is_stiff(scene.load(name)), name


# --------------------------------------------------------------------------------------
# long runs
# --------------------------------------------------------------------------------------

N_PERIODS = 100_000


def test_long_run_adaptive_energy_drift_measured():
    """The same 1e5 periods with dop853 at rtol = 1e-9, atol = 1e-12: not symplectic, its
    energy error drifts secularly, linearly in time. Measured: 1.95e6 steps (~20 per
    period), max |dE|/E = 7.5e-7 over the first tenth and 7.5e-6 at the end. Asserted:
    < 2e-5 over the run, and the drift (last tenth over first tenth > 5).
    """
    theta0 = 1.0
    e0 = K_UNIT * (1.0 - math.cos(theta0))
    t1 = float(N_PERIODS)
    t = np.linspace(0.0, t1, 20_001)
    sol = integrators.solve("dop853", (theta0, 0.0), (0.0, t1), t_eval=t,
                            args=CONSERVATIVE, rtol=1e-9, atol=1e-12)
    assert sol.status == 0
    rel = np.abs(total_energy(sol.y) - e0) / e0
    tenth = rel.size // 10
    assert rel.max() < 2e-5
    assert rel[-tenth:].max() > 5 * rel[:tenth].max()


# --------------------------------------------------------------------------------------
# tiny angles
# --------------------------------------------------------------------------------------

@pytest.mark.parametrize("theta", [1e-8, 1e-150, -3e-100])
def test_tiny_angle_energy_no_cancellation(theta):
    """k (1 - cos theta) at tiny theta, against mpmath at 50 digits: the generated kernel
    (emitted as 2 k sin(theta/2)^2) and equation.energy are within 4 ulp; the naive
    1 - cos would give 0 (100% error) for |theta| < 1e-8. Reference: mpmath's 1 - cos at 700
    digits. Measured: relative error 7e-17, 2e-17, 2e-17 (< 1 ulp). (At theta = 1e-300
    the energy itself, ~1e-605 J, underflows float64.)"""
    k = 3.7e-5
    with mpmath.workdps(700):  # 1 - cos(1e-300) needs 600 digits
        exact = float(mpmath.mpf(k) * (1 - mpmath.cos(mpmath.mpf(theta))))
    assert exact > 0
    assert elastic_energy(theta, k) == pytest.approx(exact, rel=1e-15)
    kinetic, elastic = equation.energy(np.array([[theta], [theta]]), np.array([2.0, k]))
    assert elastic[0] == pytest.approx(exact, rel=1e-15)
    assert kinetic[0] == pytest.approx(theta * theta, rel=1e-15)
    if abs(theta) <= 1e-8:
        assert k * (1.0 - math.cos(theta)) == 0.0  # what the kernel avoids


# --------------------------------------------------------------------------------------
# geometry at r = 0, r >> R and extreme magnitudes
# --------------------------------------------------------------------------------------

R_VALUES = [1e-3, 0.12, 1e3]
C_VALUES = [1e-100, 1e-6, 0.7, 1e6, 1e100]


def test_geometry_at_the_centre_closed_forms():
    """r = 0: X = 0, N = (0, 0, -1), g = diag(c^2, 0), K = -4/(c R)^2 (order 1), K = 0
    (order 2), H = 0, exactly or to 1 ulp, for R = 1e-3..1e3 and c = 1e-100..1e100."""
    for R in R_VALUES:
        for c in C_VALUES:
            x = geometry.surface(0.0, 0.3, 1.1, c, R)
            n = geometry.unit_normal(0.0, 0.3, 1.1, c, R)
            g = geometry.metric(0.0, 0.3, 1.1, c, R)
            curv = geometry.curvatures(0.0, 0.3, 1.1, c, R)
            np.testing.assert_array_equal(x, 0.0)
            np.testing.assert_allclose(n, [0.0, 0.0, -1.0], atol=0, rtol=1e-15)
            assert g[0, 0] == pytest.approx(c * c, rel=1e-15) and g[1, 1] == 0.0
            assert curv[0] == 0.0
            assert curv[1] == pytest.approx(-4.0 / (c * R) ** 2, rel=1e-14)
            assert curv[2] == pytest.approx(2.0 / (c * R), rel=1e-14)
            curv2 = geometry.curvatures(0.0, 0.3, 1.1, c, R, order=2)
            assert curv2[1] == 0.0 and np.all(np.isfinite(curv2))


def _mp_checks(module, r, phi, theta, c, R):
    """Finite outputs and the identities |N| = 1, N . X_r = N . X_phi = 0, H = 0,
    K = det b / det g = c_+ c_-, evaluated in mpmath from the kernel outputs."""
    outs = {name: np.array(getattr(module, name)(r, phi, theta, c, R), dtype=float)
            for name in ("surface_rigid", "unit_normal_rigid", "tangents_rigid", "metric",
                         "second_fundamental_form", "curvatures", "bonnet_velocity_rigid")}
    for name, v in outs.items():
        assert np.all(np.isfinite(v)), (name, r, c, R, v)
    mp = mpmath.mpf
    with mpmath.workdps(40):
        n = [mp(v) for v in outs["unit_normal_rigid"]]
        assert abs(mpmath.sqrt(sum(v * v for v in n)) - 1) < 1e-14
        xr, xp = outs["tangents_rigid"][:3], outs["tangents_rigid"][3:]
        for tang in (xr, xp):
            scale = mpmath.sqrt(sum(mp(v) ** 2 for v in tang))
            assert abs(sum(mp(a) * b for a, b in zip(tang, n))) <= 1e-12 * scale
        g, b = [mp(v) for v in outs["metric"]], [mp(v) for v in outs["second_fundamental_form"]]
        H, K, cp, cm = (mp(v) for v in outs["curvatures"])
        assert H == 0
        gauss = (b[0] * b[2] - b[1] ** 2) / (g[0] * g[2] - g[1] ** 2)
        assert abs(K - gauss) <= 1e-12 * abs(gauss)
        assert abs(cp * cm - K) <= 1e-13 * abs(K)


@pytest.mark.parametrize("order", [1, 2])
def test_geometry_far_out_and_extreme_magnitudes(order):
    """r = R (edge of the plate's scale), r = 1e3 R and r = 1e6 R for R = 1e-3..1e3 m and
    c = 1e-100..1e100: every kernel is finite and satisfies Gauss's equation and the
    normal's identities (asserted 1e-12..1e-14; measured worst Gauss residual 6e-16, |N| - 1
    1e-16). Far out the closed forms decay,
    K ~ -4 (R/r)^8/(c R)^2 at r = 1e6 R (order 1): the kernels give the decay, not 0/0."""
    module = geometry_n1 if order == 1 else geometry_n2
    for R in R_VALUES:
        for c in C_VALUES:
            for ratio in (1.0, 1e3, 1e6):
                _mp_checks(module, ratio * R, 0.4, 0.9, c, R)
    # the far-field closed form (order 1): K = -4 / (c^2 R^2 (1 + r^2/R^2)^4)
    R, c, r = 0.12, 0.7, 0.12e6
    K = geometry.gaussian_curvature(r, 0.0, 0.0, c, R)
    with mpmath.workdps(40):
        ref = -4 / (mpmath.mpf(c) ** 2 * R**2 * (1 + (mpmath.mpf(r) / R) ** 2) ** 4)
    if order == 1:
        assert K == pytest.approx(float(ref), rel=1e-13)


@pytest.mark.parametrize("order", [1, 2])
def test_gaussian_curvature_tiny_c_far_out_finite(order):
    """c = 1e-170, R = 1e-3 m, r = 1e6 R: the closed form is finite, K ~ -4e298 (order 1:
    -4/(R^2 c^2 (1 + r^2/R^2)^4)) and ~ -1.6e263 (order 2). The kernel forms K = -c_+ c_+
    with c_+ whole (c*c alone would underflow to 0 and give -inf)."""
    module = geometry_n1 if order == 1 else geometry_n2
    _, K, c_plus, _ = module.curvatures(1e3, 0.0, 0.0, 1e-170, 1e-3)
    assert math.isfinite(c_plus) and c_plus**2 < 1e300  # K = -c_plus^2 is finite
    if order == 1:
        with mpmath.workdps(30):
            c, R, r = mpmath.mpf("1e-170"), mpmath.mpf("1e-3"), mpmath.mpf(1e3)
            ref = -4 / (R**2 * c**2 * (1 + (r / R) ** 2) ** 4)
        assert K == pytest.approx(float(ref), rel=1e-12)
    assert math.isfinite(K) and K == -c_plus**2


# --------------------------------------------------------------------------------------
# Floquet: tongue edges up to eps = 0.5, near an edge, and Liouville
# --------------------------------------------------------------------------------------

def _mathieu_edges(eps_gamma):
    """The 2:1 tongue of x'' + (1 + e cos(w t)) x = 0 from SciPy's characteristic values.

    z = w t / 2 turns it into x_zz + (a - 2 q cos 2z) x = 0 with a = 4/w^2, q = -2 e/w^2;
    the tongue lies between b_1(|q|) and a_1(|q|) (a_1(-q) = b_1(q)): w_minus solves
    4/w^2 = a_1(2e/w^2), w_plus solves 4/w^2 = b_1(2e/w^2).
    """
    def edge(char):
        return brentq(lambda w: 4.0 / w**2 - char(1, 2.0 * eps_gamma / w**2), 1.0, 3.0,
                      xtol=1e-15)

    return edge(mathieu_a), edge(mathieu_b)


@pytest.mark.parametrize("eps_gamma", [0.02, 0.1, 0.3, 0.5])
def test_floquet_tongue_edges_against_mathieu_characteristic_values(eps_gamma):
    """Undamped principal tongue edges from the Floquet indicator (RK4, 2048 steps per
    period, Brent to 1e-13) against SciPy's Mathieu a_1, b_1, for eps gamma up to 0.5
    (where the first-order width eps gamma is still within 0.6%). Measured agreement
    4e-14..6e-14 relative; asserted 1e-11."""
    w_m, w_p = floquet.tongue_edges(0.0, eps_gamma)
    ref_m, ref_p = _mathieu_edges(eps_gamma)
    assert w_m == pytest.approx(ref_m, rel=1e-11, abs=0)
    assert w_p == pytest.approx(ref_p, rel=1e-11, abs=0)


@pytest.mark.parametrize("eps_gamma", [0.1, 0.5])
def test_floquet_near_a_tongue_edge(eps_gamma):
    """A relative 1e-7 inside and outside each (Mathieu) edge: inside, real multipliers
    (near -1: the 2:1 tongue) with |lambda_max| > 1 and product 1 (measured
    |lambda| - 1 = 2.2e-4..5.3e-4); outside, a complex pair on the unit circle to 1e-10
    (measured 2e-15); the undamped det M = 1 to 1e-11 (measured 5e-15)."""
    for edge, inward in zip(_mathieu_edges(eps_gamma), (+1, -1)):
        for side, unstable in ((inward, True), (-inward, False)):
            w = edge * (1 + side * 1e-7)
            lam = floquet.multipliers(0.0, eps_gamma, w)
            assert np.linalg.det(floquet.monodromy(0.0, eps_gamma, w)) == \
                pytest.approx(1.0, abs=1e-11)
            if unstable:
                assert np.all(np.abs(lam.imag) < 1e-12) and abs(lam[0]) > 1.0
                assert floquet.indicator(0.0, eps_gamma, w) > 0
            else:
                np.testing.assert_allclose(np.abs(lam), 1.0, atol=1e-10)
                assert floquet.indicator(0.0, eps_gamma, w) < 0


@pytest.mark.parametrize("eps_mu, eps_gamma, w", [(0.01, 0.1, 2.0), (0.05, 0.5, 1.7),
                                                  (0.2, 0.5, 2.3), (0.5, 0.5, 2.0)])
def test_floquet_liouville(eps_mu, eps_gamma, w):
    """det M = exp(-2 eps_mu T), T = 2 pi / w (Liouville: the trace of the system matrix is
    -2 eps_mu), to 1e-11 relative, damped and for eps up to 0.5 (measured 1e-14..2.3e-13)."""
    det = np.linalg.det(floquet.monodromy(eps_mu, eps_gamma, w))
    assert det == pytest.approx(math.exp(-2.0 * eps_mu * 2.0 * math.pi / w), rel=1e-11)


# --------------------------------------------------------------------------------------
# the drive near resonance, large amplitude
# --------------------------------------------------------------------------------------

@functools.cache
def _resonant_reference(d):
    base = scene.load("paper-bounded")
    f0 = base.sheet.natural_frequency
    s = scene.load("paper-bounded", [f"effects.magnet.f={2 * f0!r}", f"effects.magnet.d={d}",
                                     "state.theta=0.05"])
    effects = engine.effects_of(s)
    t = np.linspace(0.0, 5.0, 2001)
    ref = solve_ivp(lambda tt, y: equation.evaluate(tt, y, effects), (0.0, 5.0), (0.05, 0.0),
                    method="DOP853", t_eval=t, rtol=1e-13, atol=1e-15)
    assert ref.status == 0
    return effects, t, ref.y[0]


@pytest.mark.parametrize("d", [0.07, 0.05], ids=["d7cm-bounded", "d5cm-spinning"])
@pytest.mark.parametrize("rtol", [1e-6, 1e-8, 1e-10])
def test_resonant_large_drive_error_control(d, rtol):
    """paper-bounded (aged default sheet, f0 = 6.0 Hz, omega0 t_relax = 6.3) with the rotor
    at f = 2 f0 for 5 s (60 drive periods), released at theta = 0.05: at d = 7 cm the
    parametric resonance grows to a bounded 0.79 rad libration; at d = 5 cm the sheet
    spins (60 over-the-top crossings, |theta| up to 365 rad). dop853 at rtol (atol =
    1e-3 rtol) against scipy's solve_ivp DOP853 at rtol 1e-13 on the same compiled
    right-hand side (itself reproducible to 1e-10 at 1e-12). Measured max error over 2001
    output times / max|theta|: 9.1, 2.3, 7.6 x rtol (d = 7 cm) and 0.05, 5.5, 0.26 x rtol
    (d = 5 cm). Asserted: < 30 rtol, i.e. error control holds (a global error a small
    multiple of the local tolerance). d = 3 cm is chaotic (two references at 1e-12 and
    1e-13 differ by O(1) after 5 s): no tolerance can be checked there, so it is not a
    case here.
    """
    effects, t, ref = _resonant_reference(d)
    scale = np.max(np.abs(ref))
    assert scale > 0.5  # large amplitude
    sol = integrators.solve("dop853", (0.05, 0.0), (0.0, 5.0), t_eval=t, args=effects,
                            rtol=rtol, atol=rtol * 1e-3)
    assert sol.status == 0
    err = np.max(np.abs(sol.y[0] - ref)) / scale
    assert err < 30 * rtol
