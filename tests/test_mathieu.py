"""Mathieu reduction: coefficients against a numerical Taylor fit of the full torque; the
multiple-scales kernels; the ledger verdicts; runtime input checks."""

import math
from pathlib import Path

import numpy as np
import pytest

from enneper_sym import drive
from enneper_sym.generated import mathieu as gen

LEDGER = Path(__file__).resolve().parents[1] / "generated" / "CLAIMS.md"

PLACEMENT = drive.Placement(c=0.7, R=0.12, r_m=0.06, phi_m=0.3, theta_bar=1.37, d=0.05,
                            m1=0.05, m2=20.0)
I, BETA, K = 2.0e-6, 2.0e-6 * 1.0, 2.0e-6 * (2 * np.pi * 6) ** 2  # f0 = 6 Hz


@pytest.mark.parametrize("plane", ["vertical", "axial", "horizontal"])
def test_coefficients_match_taylor_fit_of_full_torque(plane):
    p = drive.Placement(**{**PLACEMENT.__dict__, "plane": plane})
    f = 11.0
    omega = 2 * np.pi * f
    t = np.linspace(0, 1 / f, 32, endpoint=False)
    thetas = np.linspace(-2e-3, 2e-3, 9)
    th, tt = np.meshgrid(thetas, t, indexing="ij")
    q = drive.torque_array(th, tt, f, p)  # (theta, t)
    # Q(theta, t) = q0(t) + q1(t) theta + q2(t) theta^2 + ...: polyfit in theta per t.
    fit = np.polyfit(thetas, q, 4)  # rows: theta^4 .. theta^0
    q0, q1 = fit[-1], fit[-2]
    # Harmonic content: Q = -(A'(theta) cos + B'(theta) sin).
    basis = np.column_stack([np.cos(omega * t), np.sin(omega * t)])
    (a1, b1), *_ = np.linalg.lstsq(basis, -q0, rcond=None)
    (a2, b2), *_ = np.linalg.lstsq(basis, -q1, rcond=None)
    got = drive.magnetic_derivatives(p)
    scale = max(map(abs, got))
    assert got == pytest.approx((a1, b1, a2, b2), rel=1e-6, abs=1e-7 * scale)
    coef = drive.coefficients(p, I=I, beta=BETA, k=K, f=f)
    # The linear equation from the fit, divided by k, in the stated closed forms.
    assert coef.eps == pytest.approx(p.r_m / p.R, rel=1e-15)
    assert coef.eps_gamma == pytest.approx(math.hypot(a2, b2) / K, rel=1e-6)
    assert coef.eps_F == pytest.approx(math.hypot(a1, b1) / K, rel=1e-6)
    assert coef.eps_mu == pytest.approx(BETA / math.sqrt(K * I), rel=1e-14)
    assert coef.f0 == pytest.approx(6.0, rel=1e-14)
    assert coef.w == pytest.approx(f / 6.0, rel=1e-14)
    # The phases reproduce the fitted time dependence: K (eps gamma cos(w t + phase_g)) = -q1 ... as
    # a function: k eps_gamma cos(omega t + phase_g) = A2 cos + B2 sin = -q1(t).
    lin = K * coef.eps_gamma * np.cos(omega * t + coef.phase_g)
    assert lin == pytest.approx(-q1, rel=1e-5, abs=1e-6 * np.abs(q1).max())
    force = K * coef.eps_F * np.cos(omega * t + coef.phase_F)
    assert force == pytest.approx(q0, rel=1e-5, abs=1e-6 * np.abs(q0).max())


def test_phases_differ_for_the_dipole_drive():
    """The relative phase is not 0 or pi in general: Eq. (Mathieu eq) has none."""
    coef = drive.coefficients(PLACEMENT, I=I, beta=BETA, k=K, f=12.0)
    rel = (coef.phase_F - coef.phase_g) % math.pi
    assert min(rel, math.pi - rel) > 0.05


def test_multiple_scales_kernels():
    s_m, s_p, w_m, w_p, g_c = gen.tongue_multiple_scales(0.1, 1.0, 8.0)
    # sigma = +-sqrt(gamma^2/4 - 4 mu^2) = +-sqrt(12); w = 2 + eps sigma.
    assert (s_m, s_p) == pytest.approx((-math.sqrt(12.0), math.sqrt(12.0)), rel=1e-15)
    assert (w_m, w_p) == pytest.approx((2 - 0.1 * math.sqrt(12.0), 2 + 0.1 * math.sqrt(12.0)))
    assert g_c == 4.0
    # Growth rate zero on the edges, eps (gamma/4 - mu) at the centre.
    assert gen.growth_rate_multiple_scales(0.1, 1.0, 8.0, s_p) == pytest.approx(0, abs=1e-15)
    assert gen.growth_rate_multiple_scales(0.1, 1.0, 8.0, 0.0) == pytest.approx(0.1)
    coef = drive.dimensionless(0.1, 1.0, 3.0, f0=6.0)
    assert not drive.tongue_multiple_scales(coef).exists  # gamma < 4 mu


def test_rhs_kernel_is_the_forced_mathieu_equation():
    a = dict(tbar=0.7, x=0.3, v=-0.2, eps_mu=0.05, eps_gamma=0.4, w=2.1, phase_g=0.3,
             eps_F=0.2, phase_F=-1.0)
    out = np.empty(gen.MATHIEU_SYSTEM_SIZE)
    p = np.array([a[k] for k in ("eps_mu", "eps_gamma", "w", "phase_g", "eps_F", "phase_F")])
    gen.mathieu_system(a["tbar"], np.array([a["x"], a["v"]]), p, out)
    assert out[0] == a["v"]
    expected = (-2 * a["eps_mu"] * a["v"]
                - (1 + a["eps_gamma"] * math.cos(a["w"] * a["tbar"] + a["phase_g"])) * a["x"]
                + a["eps_F"] * math.cos(a["w"] * a["tbar"] + a["phase_F"]))
    assert out[1] == pytest.approx(expected, rel=1e-15)


def test_variational_kernel_is_the_jacobian_of_the_system():
    """Each column of Phi' is the system's directional derivative along that column of Phi
    (central differences; the system is linear, so they are exact up to roundoff)."""
    p = np.array([0.05, 0.4, 2.1, 0.3])
    phi = np.array([0.7, -0.2, 0.4, 1.3])  # columns (0.7, -0.2), (0.4, 1.3)
    out = np.empty(gen.MATHIEU_VARIATIONAL_SIZE)
    gen.mathieu_variational(0.9, phi, p, out)
    forced = np.concatenate([p, [0.2, -1.0]])
    base = np.array([0.1, -0.3])
    for col in range(2):
        direction = phi[2 * col:2 * col + 2]
        up, down = np.empty(2), np.empty(2)
        gen.mathieu_system(0.9, base + 1e-3 * direction, forced, up)
        gen.mathieu_system(0.9, base - 1e-3 * direction, forced, down)
        np.testing.assert_allclose(out[2 * col:2 * col + 2], (up - down) / 2e-3, rtol=1e-12,
                                   atol=1e-13)


def _row(claim_id):
    for line in LEDGER.read_text().splitlines():
        if line.startswith(f"| {claim_id} |"):
            return line
    raise AssertionError(f"{claim_id} not in the ledger")


@pytest.mark.parametrize("claim_id, verdict", [
    ("mathieu.phases", "differs"), ("mathieu.eps.value", "differs"),
    ("mathieu.eps.damping", "matches"), ("mathieu.sigma.paper_detuning", "differs"),
    ("mathieu.sigma.half_detuning", "matches"), ("mathieu.threshold", "matches"),
    ("mathieu.tongue_hz.units", "differs"), ("mathieu.tongue_hz.dimensionless", "matches"),
    ("mathieu.tongue_hz.combined", "differs"),
])
def test_ledger_verdicts(claim_id, verdict):
    assert f"**{verdict}**" in _row(claim_id)


def test_runtime_refuses_bad_input():
    with pytest.raises(ValueError, match="I must be > 0"):
        drive.coefficients(PLACEMENT, I=0.0, beta=BETA, k=K)
    with pytest.raises(ValueError, match="beta must be >= 0"):
        drive.coefficients(PLACEMENT, I=I, beta=-1.0, k=K)
    with pytest.raises(ValueError, match="f must be > 0"):
        drive.coefficients(PLACEMENT, I=I, beta=BETA, k=K, f=-3.0)
    with pytest.raises(ValueError, match="eps must be > 0"):
        drive.dimensionless(0.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="gamma must be >= 0"):
        drive.dimensionless(0.1, 1.0, -1.0)
    with pytest.raises(ValueError, match="mu must be >= 0"):
        drive.dimensionless(0.1, -1.0, 1.0)
