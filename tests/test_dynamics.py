"""Pendulum kernels: closed forms typed here, I by quadrature, energy balance, couplings.

The inertia reference is an independent 2D quadrature over the plate using the geometry
runtime: rho int dA [(h + K h^3/12) |X_theta|^2 + (h^3/12 + K h^5/80) |N_theta|^2], the
Kirchhoff–Love kinetic energy with rotary inertia and the (1 + K z^2) volume element
integrated through the thickness by hand, X_theta from geometry.bonnet_velocity and N_theta
by an 8th-order central difference of geometry.unit_normal in theta.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from enneper_sym import geometry
from enneper_sym.generated import dynamics as D
from enneper_sym.generated import energy as E
from enneper_sym.sheet import Sheet

from test_energy import disk_grid

FD = (4 / 5, -1 / 5, 4 / 105, -1 / 280)  # 8th-order central first derivative


def d_theta_normal(rr, pp, theta, c, R, order, step=2e-2):
    out = 0.0
    for j, a in enumerate(FD, start=1):
        out = out + a * (geometry.unit_normal(rr, pp, theta + j * step, c, R, order=order)
                         - geometry.unit_normal(rr, pp, theta - j * step, c, R, order=order))
    return out / step


def inertia_quadrature(theta, c, R, r_edge, h, rho, order):
    rr, pp, w = disk_grid(r_edge)
    xt = geometry.bonnet_velocity(rr, pp, theta, c, R, order=order)
    nt = d_theta_normal(rr, pp, theta, c, R, order)
    K = geometry.gaussian_curvature(rr, pp, theta, c, R, order=order)
    dA = np.sqrt(np.linalg.det(geometry.metric(rr, pp, theta, c, R, order=order))) * w
    xt2 = np.sum(xt**2, axis=-1)
    nt2 = np.sum(nt**2, axis=-1)
    leading = rho * h * float(np.sum(xt2 * dA))
    full = rho * float(np.sum(((h + K * h**3 / 12) * xt2 + (h**3 / 12 + K * h**5 / 80) * nt2)
                              * dA))
    return full, leading


# -- kernels against closed forms -----------------------------------------------------------

@settings(max_examples=300, deadline=None)
@given(st.floats(-10, 10), st.floats(-100, 100), st.floats(1e-8, 1.0), st.floats(0, 1.0),
       st.floats(0, 1.0))
def test_pendulum_rhs(theta, omega, I, beta, k):
    dtheta, domega = D.pendulum_rhs(theta, omega, I, beta, k)
    assert dtheta == omega
    assert domega == pytest.approx(-(2 * beta * omega + k * math.sin(theta)) / I, rel=1e-12,
                                   abs=1e-12 * (abs(beta * omega) + k) / I)


@settings(max_examples=200, deadline=None)
@given(st.floats(-100, 100), st.floats(1e-9, 10.0))
def test_energy_and_power_kernels(omega, x):
    assert D.kinetic_energy(omega, x) == pytest.approx(0.5 * x * omega**2, rel=1e-14)
    assert D.dissipation_rate(omega, x) == pytest.approx(2 * x * omega**2, rel=1e-14)


@settings(max_examples=200, deadline=None)
@given(st.floats(1e-3, 1.0), st.floats(0.05, 2.0), st.floats(1e-4, 1e-2), st.floats(0.0, 1e5),
       st.sampled_from([1, 2]))
def test_damping_kernel(R, x, h, tau, n):
    s = x ** (2 * n)
    expected = tau * h**3 / 6 * 4 * math.pi * n * s / (1 + s)
    assert D.damping(x * R, R, h, tau, float(n)) == pytest.approx(expected, rel=1e-13,
                                                                   abs=1e-300)


@settings(max_examples=300, deadline=None)
@given(st.floats(1e-9, 1.0), st.floats(1e-9, 1.0), st.floats(1e-9, 1.0))
def test_pendulum_constants(I, beta, k):
    f0, t_relax, f_d, q = D.pendulum_constants(I, beta, k)
    assert f0 == pytest.approx(math.sqrt(k / I) / (2 * math.pi), rel=1e-13)
    assert t_relax == pytest.approx(I / beta, rel=1e-13)
    assert q == pytest.approx(math.sqrt(k / I) * I / beta, rel=1e-13)
    if k * I > beta**2 * (1 + 1e-6):
        assert f_d == pytest.approx(math.sqrt(k / I - (beta / I) ** 2) / (2 * math.pi),
                                    rel=1e-6)
    elif k * I < beta**2 * (1 - 1e-6):
        assert math.isnan(f_d)
    assert D.critical_aging(I, beta, k) == pytest.approx(beta**2 / (k * I), rel=1e-13)


def inertia_closed_n1(c, R, r_edge, h, rho):
    """I for n = 1 typed from the derivation's ledger (dynamics.n1.inertia_parts)."""
    x = r_edge / R
    lead = math.pi * rho * h * c**4 * R**4 * x**6 * (2 * x**2 + 3) * (4 * x**4 + 9 * x**2 + 6) / 108
    rot = math.pi * rho * c**2 * h**3 * R**2 * x**4 / 6
    kz = -math.pi * rho * c**2 * h**3 * R**2 * (
        4 * x**6 - 3 * x**4 + 6 * (x**2 + 1) * math.log1p(x**2) - 6 * x**2) / (54 * (x**2 + 1))
    k5 = -math.pi * rho * h**5 * x**4 * (x**2 + 3) / (30 * (x**2 + 1) ** 3)
    return lead + rot + kz + k5, lead


@settings(max_examples=100, deadline=None)
@given(st.floats(0.2, 2.0), st.floats(1e-2, 1.0), st.floats(0.2, 1.5), st.floats(1e-4, 0.05),
       st.floats(500, 3000), st.floats(0, 1), st.floats(0, 1e-5))
def test_inertia_kernel_closed_form(c, R, x, hr, rho, delta, I_delta):
    h = hr * R
    full, lead = D.inertia_n1(c, R, x * R, h, rho, delta, I_delta)
    ref, ref_lead = inertia_closed_n1(c, R, x * R, h, rho)
    assert lead == pytest.approx(ref_lead, rel=1e-12)
    assert full == pytest.approx(ref + I_delta * delta**2, rel=1e-9)


# -- inertia against the quadrature ----------------------------------------------------------

@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("c, R, x, h", [(0.7, 0.12, 0.5, 3e-3), (0.7, 0.12, 1.0, 0.02),
                                        (1.3, 0.05, 0.8, 0.01), (0.4, 0.3, 0.35, 1e-3)])
def test_inertia_against_quadrature(order, c, R, x, h):
    rho = 1100.0
    kernel = getattr(D, f"inertia_n{order}")
    full, lead = kernel(c, R, x * R, h, rho, 0.3, 0.0)
    for theta in (0.0, 1.1, -2.4):  # I does not depend on theta
        q_full, q_lead = inertia_quadrature(theta, c, R, x * R, h, rho, order)
        assert lead == pytest.approx(q_lead, rel=1e-10)
        assert full == pytest.approx(q_full, rel=1e-10)
    # the O(h^3) part is a real (h/R)^2 correction, not zero
    assert abs(full - lead) > 1e-6 * full


def test_inertia_paper_scaling():
    """Leading order I = c^4 h R^4 rho F(x), F(x) = pi x^6 (2x^2+3)(4x^4+9x^2+6)/108
    (ledger row dynamics.inertia.leading: the paper's I ~ c^4 h R^4 rho omits F)."""
    c, R, h, rho = 0.7, 0.12, 1e-4, 1000.0
    for x in (1e-2, 0.1, 0.5, 1.2):
        _full, lead = D.inertia_n1(c, R, x * R, h, rho, 0.0, 0.0)
        F = math.pi * x**6 * (2 * x**2 + 3) * (4 * x**4 + 9 * x**2 + 6) / 108
        assert lead / (c**4 * h * R**4 * rho) == pytest.approx(F, rel=1e-12)



# -- dynamics ---------------------------------------------------------------------------------

def test_energy_balance_along_trajectory():
    sheet = Sheet()
    I, beta, k = sheet.inertia, sheet.damping, sheet.stiffness

    def f(t, y):
        dtheta, domega = D.pendulum_rhs(y[0], y[1], I, beta, k)
        return [dtheta, domega, D.dissipation_rate(y[1], beta)]

    sol = solve_ivp(f, (0.0, 1.0), [2.5, 0.0, 0.0], method="DOP853", rtol=1e-12, atol=1e-14,
                    dense_output=True)
    assert sol.status == 0
    t = np.linspace(0, 1.0, 400)
    theta, omega, dissipated = sol.sol(t)
    energy = np.array([D.kinetic_energy(o, I) + E.elastic_energy(a, k)
                       for a, o in zip(theta, omega)])
    e0 = energy[0]
    assert np.max(np.abs(energy + dissipated - e0)) <= 1e-9 * e0
    assert dissipated[-1] > 0.5 * e0  # the balance is not trivially satisfied
    # dE/dt = -2 beta theta'^2 pointwise (finite difference of the dense output)
    dt = 1e-5
    tm = t[5:-5]
    e_plus = [D.kinetic_energy(sol.sol(s + dt)[1], I) + E.elastic_energy(sol.sol(s + dt)[0], k)
              for s in tm]
    e_minus = [D.kinetic_energy(sol.sol(s - dt)[1], I) + E.elastic_energy(sol.sol(s - dt)[0], k)
               for s in tm]
    dEdt = (np.array(e_plus) - np.array(e_minus)) / (2 * dt)
    rate = np.array([D.dissipation_rate(sol.sol(s)[1], beta) for s in tm])
    assert np.max(np.abs(dEdt + rate)) <= 1e-5 * np.max(rate)


def test_small_oscillations_have_the_derived_t_relax_and_f_d():
    """The envelope decays with t_relax = I/beta (not the paper's beta/I)."""
    sheet = Sheet()
    T, fd = sheet.relaxation_time, sheet.damped_frequency
    wd = 2 * np.pi * fd
    eps = 1e-6
    sol = solve_ivp(sheet.rhs(), (0, 1.0), [eps, 0.0], method="DOP853", rtol=1e-12,
                    atol=1e-20, dense_output=True)
    t = np.linspace(0, 1.0, 300)
    linear = eps * np.exp(-t / T) * (np.cos(wd * t) + np.sin(wd * t) / (T * wd))
    assert np.max(np.abs(sol.sol(t)[0] - linear)) <= 1e-6 * eps
    beta_over_I = sheet.damping / sheet.inertia  # the paper's "t_relax"
    wrong = eps * np.exp(-t / beta_over_I) * np.cos(wd * t)
    assert np.max(np.abs(sol.sol(t)[0] - wrong)) > 0.1 * eps


# -- couplings --------------------------------------------------------------------------------

@pytest.mark.parametrize("order", [1, 2])
@settings(max_examples=10, deadline=None)
@given(theta=st.floats(-math.pi, math.pi), x=st.floats(0.2, 1.2))
def test_translations_and_gravity_do_not_couple(order, theta, x):
    c, R, h = 0.7, 0.12, 5e-3
    rr, pp, w = disk_grid(x * R)
    dA = np.sqrt(np.linalg.det(geometry.metric(rr, pp, theta, c, R, order=order))) * w
    xt = geometry.bonnet_velocity(rr, pp, theta, c, R, order=order)
    scale = float(np.sum(np.linalg.norm(xt, axis=-1) * dA))
    momentum = np.einsum("abi,ab->i", xt, dA)  # int X_theta dA: the mount-coupling vector
    assert np.max(np.abs(momentum)) <= 1e-13 * scale
    # centre of mass (X + z N through the thickness: the N part is odd in z) at two angles
    com = np.einsum("abi,ab->i", geometry.surface(rr, pp, theta, c, R, order=order), dA)
    com0 = np.einsum("abi,ab->i", geometry.surface(rr, pp, 0.3, c, R, order=order), dA)
    size = float(np.sum(np.linalg.norm(geometry.surface(rr, pp, 0.3, c, R, order=order),
                                       axis=-1) * dA))
    assert np.max(np.abs(com - com0)) <= 1e-13 * size
