"""Bending-energy kernels: closed forms typed here, and a quadrature of the ESK density.

The quadrature builds the bending density from the geometry runtime's polar b_ij and g_ij
(no use of the derivation's simplifications: the full ESK tensor, trace term included) and
integrates it with Gauss–Legendre in r and the periodic trapezoid rule in phi.
"""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from enneper_sym import geometry
from enneper_sym.generated import energy as E

NR, NPHI = 80, 64


def disk_grid(r_edge, nr=NR, nphi=NPHI):
    x, wx = np.polynomial.legendre.leggauss(nr)
    r = 0.5 * r_edge * (x + 1.0)
    wr = 0.5 * r_edge * wx
    phi = 2 * np.pi * np.arange(nphi) / nphi
    rr, pp = np.meshgrid(r, phi, indexing="ij")
    w = np.outer(wr, np.full(nphi, 2 * np.pi / nphi))
    return rr, pp, w


def bending_energy_quadrature(theta, theta_bar, delta, c, R, r_edge, h, Y, nu, order):
    rr, pp, w = disk_grid(r_edge)
    g = geometry.metric(rr, pp, theta + theta_bar, c, R, order=order)
    b = geometry.second_fundamental_form(rr, pp, theta + theta_bar, c, R, order=order)
    b_bar = delta * geometry.second_fundamental_form(rr, pp, theta_bar, c, R, order=order)
    L = b - b_bar
    ginv = np.linalg.inv(g)
    M = ginv @ L
    tr = np.trace(M, axis1=-2, axis2=-1)
    tr2 = np.trace(M @ M, axis1=-2, axis2=-1)
    density = h**3 / 24 * Y / (1 + nu) * (nu / (1 - nu) * tr**2 + tr2)
    dA = np.sqrt(np.linalg.det(g))
    return float(np.sum(density * dA * w))


def total_curvature_quadrature(c, R, r_edge, order):
    rr, pp, w = disk_grid(r_edge)
    K = geometry.gaussian_curvature(rr, pp, 0.0, c, R, order=order)
    g = geometry.metric(rr, pp, 0.0, c, R, order=order)
    return float(np.sum(-K * np.sqrt(np.linalg.det(g)) * w))


@settings(max_examples=200, deadline=None)
@given(st.floats(1e-3, 10.0), st.floats(0.01, 3.0), st.sampled_from([1, 2, 3]))
def test_total_curvature_kernel(R, x, n):
    s = x ** (2 * n)
    expected = 4 * math.pi * n * s / (1 + s)
    assert E.total_curvature(x * R, R, float(n)) == pytest.approx(expected, rel=1e-13)


@settings(max_examples=200, deadline=None)
@given(st.floats(1e-3, 1.0), st.floats(0.05, 2.0), st.floats(1e-4, 1e-2),
       st.floats(1e3, 1e9), st.floats(-0.99, 0.5), st.floats(0.0, 1.0), st.sampled_from([1, 2]))
def test_stiffness_kernel(R, x, h, Y, nu, delta, n):
    s = x ** (2 * n)
    kbar = Y / (12 * (1 + nu))
    expected = 2 * delta * h**3 * kbar * 4 * math.pi * n * s / (1 + s)
    assert E.stiffness(x * R, R, h, Y, nu, delta, float(n)) == pytest.approx(
        expected, rel=1e-13, abs=1e-300)


@settings(max_examples=300, deadline=None)
@given(st.floats(-20.0, 20.0), st.floats(1e-6, 1e3))
def test_elastic_energy_kernel(theta, k):
    assert E.elastic_energy(theta, k) == pytest.approx(k * (1 - math.cos(theta)), rel=1e-12,
                                                       abs=1e-15 * k)


def test_elastic_energy_is_cancellation_free():
    # 1 - cos(1e-9) is 0 in floating point; k theta^2/2 is the truth.
    assert E.elastic_energy(1e-9, 2.0) == pytest.approx(1e-18, rel=1e-12)


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("x", [0.3, 0.5, 1.0])
def test_total_curvature_against_quadrature(order, x):
    c, R = 0.7, 0.12
    quad = total_curvature_quadrature(c, R, x * R, order)
    assert E.total_curvature(x * R, R, float(order)) == pytest.approx(quad, rel=1e-11)


@pytest.mark.parametrize("order", [1, 2])
@settings(max_examples=12, deadline=None)
@given(theta=st.floats(-math.pi, math.pi), theta_bar=st.floats(-3.0, 3.0),
       delta=st.floats(0.0, 1.0), x=st.floats(0.2, 1.2), nu=st.floats(-0.5, 0.45))
def test_bending_energy_against_quadrature(order, theta, theta_bar, delta, x, nu):
    c, R, h, Y = 0.7, 0.12, 3e-3, 1e6
    r_edge = x * R
    quad = bending_energy_quadrature(theta, theta_bar, delta, c, R, r_edge, h, Y, nu, order)
    k = E.stiffness(r_edge, R, h, Y, nu, delta, float(order))
    total_K = E.total_curvature(r_edge, R, float(order))
    constant = h**3 * Y / (12 * (1 + nu)) * (1 - delta) ** 2 * total_K
    model = constant + E.elastic_energy(theta, k)
    assert model == pytest.approx(quad, rel=1e-10, abs=1e-12 * h**3 * Y)
    # and the theta-dependent part alone
    quad0 = bending_energy_quadrature(0.0, theta_bar, delta, c, R, r_edge, h, Y, nu, order)
    assert quad - quad0 == pytest.approx(k * (1 - math.cos(theta)), rel=1e-8,
                                         abs=1e-11 * h**3 * Y)


def test_paper_prefactor_is_off_by_six_delta():
    """The numbers behind the ledger row energy.bending_prefactor."""
    c, R, r_edge, h, Y, nu, delta, theta = 0.7, 0.12, 0.06, 3e-3, 1e6, 0.5, 1.0, 1.0
    quad = (bending_energy_quadrature(theta, 0.3, delta, c, R, r_edge, h, Y, nu, 1)
            - bending_energy_quadrature(0.0, 0.3, delta, c, R, r_edge, h, Y, nu, 1))
    kbar = Y / (12 * (1 + nu))
    paper = h**3 * kbar / 3 * E.total_curvature(r_edge, R, 1.0) * (1 - math.cos(theta))
    assert quad / paper == pytest.approx(6 * delta, rel=1e-9)


def test_fresh_plate_has_no_preferred_angle():
    """delta = 0: the bending energy is the same at every Bonnet angle (continuous stability)."""
    args = (0.0, 0.7, 0.12, 0.06, 3e-3, 1e6, 0.5, 1)
    values = [bending_energy_quadrature(t, 0.4, *args) for t in (0.0, 0.9, 2.5)]
    assert max(values) - min(values) <= 1e-12 * max(values)
    assert E.stiffness(0.06, 0.12, 3e-3, 1e6, 0.5, 0.0, 1.0) == 0.0
