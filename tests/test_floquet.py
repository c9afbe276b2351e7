"""Floquet numerics: Liouville, the undamped limit against SciPy's Mathieu characteristic
values, and the multiple-scales tongue converging to the Floquet one as eps -> 0."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq
from scipy.special import mathieu_a, mathieu_b

from enneper_sym import drive, floquet


@settings(max_examples=40, deadline=None)
@given(eps_mu=st.floats(0.0, 0.3), eps_gamma=st.floats(0.0, 0.8), w=st.floats(0.8, 4.0),
       phase=st.floats(-math.pi, math.pi))
def test_liouville(eps_mu, eps_gamma, w, phase):
    """det M = exp(-int_0^T tr A) = exp(-2 eps_mu T), T = 2 pi / w."""
    m = floquet.monodromy(eps_mu, eps_gamma, w, phase)
    assert np.linalg.det(m) == pytest.approx(math.exp(-4 * math.pi * eps_mu / w), abs=1e-10)


@pytest.mark.parametrize("eps_gamma", [0.05, 0.2, 0.5])
def test_undamped_edges_are_mathieu_characteristic_values(eps_gamma):
    """z = w tbar / 2: y'' + (a - 2 q cos 2z) y = 0 with a = 4/w^2, q = -2 eps_gamma/w^2.

    The principal tongue lies between b_1(q) and a_1(q). For q < 0, SciPy's a_1(q) = b_1(-q):
    the upper edge in w (smaller a) is a = a_1(q) = b_1(|q|), the lower a = b_1(q) = a_1(|q|).
    """
    w_minus, w_plus = floquet.tongue_edges(0.0, eps_gamma)
    for w, upper in ((w_minus, False), (w_plus, True)):
        a, q = 4 / w**2, -2 * eps_gamma / w**2
        char = mathieu_a(1, q) if upper else mathieu_b(1, q)
        assert char == pytest.approx(a, abs=1e-9)
        # The same edge through the half-period shift z -> z + pi/2 (q -> -q, a <-> b):
        char_pos = mathieu_b(1, -q) if upper else mathieu_a(1, -q)
        assert char_pos == pytest.approx(a, abs=1e-9)
        # The other characteristic value is far from this edge (the tongue has width).
        other = mathieu_b(1, q) if upper else mathieu_a(1, q)
        assert abs(other - a) > 0.1 * abs(q)


def test_multiple_scales_edges_converge_at_second_order(capsys):
    """w_pm(Floquet) - (2 + eps sigma_pm) = O(eps^2): the error ratio at halved eps -> 4."""
    mu, gamma = 1.0, 8.0
    rows, errors = [], []
    for eps in (0.08, 0.04, 0.02, 0.01, 0.005):
        coef = drive.dimensionless(eps, mu, gamma)
        ms = drive.tongue_multiple_scales(coef)
        fq = drive.tongue_floquet(coef)
        err = max(abs(fq.w_minus - ms.w_minus), abs(fq.w_plus - ms.w_plus))
        errors.append(err)
        rows.append((eps, fq.w_minus, fq.w_plus, err, err / eps**2))
    with capsys.disabled():
        print("\n  eps     w-(Floquet)        w+(Floquet)        error      error/eps^2  ratio")
        for i, (eps, wm, wp, err, scaled) in enumerate(rows):
            ratio = errors[i - 1] / err if i else float("nan")
            print(f"  {eps:<7} {wm:.15f} {wp:.15f} {err:.3e}  {scaled:.5f}     {ratio:.3f}")
    ratios = [errors[i - 1] / errors[i] for i in range(1, len(errors))]
    assert all(3.5 < r < 4.5 for r in ratios[1:]), ratios
    # Relative to the tongue's width the first-order result is accurate to O(eps).
    assert errors[-1] / (rows[-1][2] - rows[-1][1]) < 0.01


def test_growth_rate_inside_tongue_converges():
    """Floquet exponent at the tongue's centre w = 2 vs eps (gamma/4 - mu): error O(eps^2)."""
    mu, gamma = 0.5, 4.0
    errs = []
    for eps in (0.04, 0.02, 0.01):
        coef = drive.dimensionless(eps, mu, gamma)
        ms = drive.growth_rate_multiple_scales(coef, 2.0)
        assert ms == pytest.approx(eps * (gamma / 4 - mu), rel=1e-14)
        errs.append(abs(floquet.exponent(eps * mu, eps * gamma, 2.0) - ms))
    assert errs[0] / errs[1] > 3.0 and errs[1] / errs[2] > 3.0
    assert errs[-1] < 0.01 * 0.01 * (gamma / 4 - mu)


def test_threshold_and_map():
    """Below eps gamma = 4 eps mu (plus O(eps^2)) no instability; above, a tongue at w ~ 2."""
    eps_mu = 0.02
    w = np.linspace(1.8, 2.2, 41)
    g = np.array([0.5 * 4 * eps_mu, 2 * 4 * eps_mu, 4 * 4 * eps_mu])
    m = floquet.instability_map(w, g, eps_mu, steps=512)
    assert m.shape == (3, 41)
    assert np.all(m[0] < 0)
    assert np.any(m[1] > 0) and m[2].max() > m[1].max()
    assert m[2, 20] == pytest.approx(floquet.indicator(eps_mu, g[2], w[20], steps=512), rel=1e-12)
    # Multiple-scales prediction for the widest row agrees with the map's unstable band.
    band = w[m[2] > 0]
    ms = drive.tongue_multiple_scales(drive.dimensionless(1.0, eps_mu, g[2]))
    assert band.min() == pytest.approx(ms.w_minus, abs=0.02)
    assert band.max() == pytest.approx(ms.w_plus, abs=0.02)


def test_physical_map_and_hz():
    placement = drive.Placement(c=0.7, R=0.12, r_m=0.06, phi_m=0.3, theta_bar=1.37,
                                d=0.05, m1=0.05, m2=2.0)
    I = 2.0e-6
    k = I * (2 * np.pi * 6) ** 2
    beta = I * 0.3
    coef = drive.coefficients(placement, I=I, beta=beta, k=k, f=12.0)
    fq = drive.tongue_floquet(coef)
    ms = drive.tongue_multiple_scales(coef)
    assert fq.exists and ms.exists
    assert fq.f_minus == pytest.approx(fq.w_minus * 6.0) and fq.f_plus > 12.0 > fq.f_minus
    f = np.array([fq.f_minus - 0.05, 12.0, fq.f_plus + 0.05])
    m = drive.instability_map_fd(f, [0.05], placement, I=I, beta=beta, k=k)
    assert m[0, 0] < 0 < m[0, 1] and m[0, 2] < 0
    far = drive.instability_map_fd([12.0], [0.5], placement, I=I, beta=beta, k=k)
    assert far[0, 0] < 0  # the drive decays as d^-3: no tongue far away


def test_floquet_refuses_bad_input():
    with pytest.raises(ValueError, match="w = omega/omega0 must be > 0"):
        floquet.monodromy(0.1, 0.1, 0.0)
    with pytest.raises(ValueError, match="eps_mu must be >= 0"):
        floquet.monodromy(-0.1, 0.1, 2.0)
    with pytest.raises(ValueError, match="steps"):
        floquet.monodromy(0.1, 0.1, 2.0, steps=3)
    assert math.isnan(floquet.tongue_edges(0.1, 0.1)[0])  # below threshold


def _plain_rk4_monodromy(eps_mu, eps_gamma, w, steps=floquet.DEFAULT_STEPS):
    """The monodromy as floquet computed it before the integrator library (its own RK4 on
    the scalar Mathieu right-hand side, two solutions), in plain Python: the reference for
    'unchanged by the move to the emitted variational system'."""
    n = int(math.ceil(steps * max(1.0, 2.0 / w)))
    h = 2.0 * math.pi / w / n

    def f(t, x, v):
        return v, -2.0 * eps_mu * v - (1.0 + eps_gamma * math.cos(w * t)) * x

    m = np.empty((2, 2))
    for col, (x, v) in enumerate(((1.0, 0.0), (0.0, 1.0))):
        for i in range(n):
            t = i * h
            k1 = f(t, x, v)
            k2 = f(t + 0.5 * h, x + 0.5 * h * k1[0], v + 0.5 * h * k1[1])
            k3 = f(t + 0.5 * h, x + 0.5 * h * k2[0], v + 0.5 * h * k2[1])
            k4 = f(t + h, x + h * k3[0], v + h * k3[1])
            x += h / 6.0 * (k1[0] + 2.0 * k2[0] + 2.0 * k3[0] + k4[0])
            v += h / 6.0 * (k1[1] + 2.0 * k2[1] + 2.0 * k3[1] + k4[1])
        m[:, col] = x, v
    return m


@pytest.mark.parametrize("eps_mu, eps_gamma, w", [(0.0, 0.3, 2.0), (0.05, 0.5, 1.7),
                                                  (0.02, 1.2, 0.9)])
def test_monodromy_unchanged_by_the_integrator_library(eps_mu, eps_gamma, w):
    ref = _plain_rk4_monodromy(eps_mu, eps_gamma, w)
    scale = np.max(np.abs(ref))
    for got in (floquet.monodromy(eps_mu, eps_gamma, w),
                floquet._monodromy(eps_mu, eps_gamma, w, 0.0, floquet.DEFAULT_STEPS)):
        assert np.max(np.abs(got - ref)) <= 1e-12 * scale


def _scipy_tongue(order, eps_gamma):
    """The n-th undamped tongue in w from SciPy's characteristic values (z = w t / 2,
    a = 4/w^2, q = 2 eps_gamma/w^2): lower edge a = a_n(q), upper a = b_n(q)."""
    def edge(char):
        return brentq(lambda w: 4.0 / w**2 - char(order, 2.0 * eps_gamma / w**2),
                      0.6 * 2 / order, 1.6 * 2 / order, xtol=1e-15)

    return edge(mathieu_a), edge(mathieu_b)


@pytest.mark.parametrize("eps_gamma", [0.3, 1.5])
@pytest.mark.parametrize("order", [1, 2, 3])
def test_hill_brackets_and_regions_are_the_mathieu_tongues(order, eps_gamma):
    """Undamped, the eigenvalue-count bracket of order n and the Floquet region refined in
    it are the n-th tongue of SciPy's characteristic values (measured agreement ~1e-14;
    asserted 1e-9), labelled 2:n."""
    ref = _scipy_tongue(order, eps_gamma)
    assert floquet.undamped_tongue(order, 0.0, eps_gamma) == pytest.approx(ref, rel=1e-9)
    (region,) = floquet.instability_regions(0.0, eps_gamma, (order,), steps=4096)
    assert (region.w_minus, region.w_plus) == pytest.approx(ref, rel=1e-9)
    assert region.label == {1: "2:1", 2: "1:1", 3: "2:3"}[order]


def test_damped_regions_have_their_order_s_multipliers_and_edges():
    """paper-bounded's eps mu, eps gamma: the principal tongue contains w = 2 (the scan of
    the old selection reported a low-w region instead); each region's multipliers at its
    middle are real with the sign (-1)^n of its order (period-2T motion in odd tongues,
    period T in even ones) and leave the unit circle; just outside its edges it is stable;
    it lies inside its Hill tongue (x = exp(-eps_mu t) y)."""
    eps_mu, eps_gamma = 0.15888, 1.51663
    regions = floquet.instability_regions(eps_mu, eps_gamma, (1, 2, 3, 4, 10))
    assert [r.order for r in regions] == [1, 2, 3, 4, 10]
    principal = regions[0]
    assert principal.w_minus < 2.0 < principal.w_plus
    assert (principal.w_minus, principal.w_plus) == floquet.tongue_edges(eps_mu, eps_gamma)
    for r in regions:
        lam = floquet.multipliers(eps_mu, eps_gamma, 0.5 * (r.w_minus + r.w_plus))
        assert np.all(np.abs(lam.imag) < 1e-9 * abs(lam[0]))
        assert abs(lam[0]) > 1 and np.sign(lam[0].real) == (-1) ** r.order
        for w, inward in ((r.w_minus, 1), (r.w_plus, -1)):
            assert floquet.indicator(eps_mu, eps_gamma, w * (1 - inward * 1e-6)) < 0
            assert floquet.indicator(eps_mu, eps_gamma, w * (1 + inward * 1e-6)) > 0
        lo, hi = floquet.undamped_tongue(r.order, eps_mu, eps_gamma)
        assert lo < r.w_minus < r.w_plus < hi
        assert floquet.tongue_order(eps_mu, eps_gamma, 0.5 * (r.w_minus + r.w_plus)) == r.order


def test_principal_tongue_found_just_above_threshold():
    """eps gamma 0.1 % above the multiple-scales threshold 4 eps mu: a tongue narrower than
    the scan, found by maximising the indicator; its width against multiple scales."""
    eps_mu = 0.02
    coef = drive.dimensionless(1.0, eps_mu, 4 * eps_mu * 1.001)
    w_m, w_p = floquet.tongue_edges(coef.eps_mu, coef.eps_gamma)
    assert w_m < w_p and abs(0.5 * (w_m + w_p) - 2.0) < 1e-3
    assert floquet.indicator(eps_mu, coef.eps_gamma, 0.5 * (w_m + w_p)) > 0
