"""Small-angle reduction of the magnetically driven pendulum to the forced Mathieu equation,
and its 2:1 parametric tongue by the method of multiple scales.

Paper: Eq. (Mathieu eq),
``x'' + 2 eps mu x' + [1 + eps gamma cos((omega/omega0) tbar)] x = eps F cos((omega/omega0) tbar)``
with ``tbar = omega0 t``; ``eps = r_m / R ~ 0.16``; the unstable region
``f = 2 f0 + eps sigma_pm / (2 pi)``, ``sigma_pm = +-sqrt(gamma^2/16 - mu^2)``.

Conventions (stated once):

* The driven pendulum is ``I theta'' + 2 beta theta' + k sin(theta) = Q(theta, t)`` with
  ``Q = -dU/dtheta`` of :mod:`magnet`, ``U = A(theta) cos(omega t) + B(theta) sin(omega t)``,
  ``omega = 2 pi f``, ``omega0 = sqrt(k / I)``, ``f0 = omega0 / (2 pi)``.
* Linearized about the preferred configuration theta = 0 (the drive has zero mean, so
  theta = 0 stays the mean equilibrium), with ``A1 = A'(0)``, ``A2 = A''(0)`` and likewise
  ``B1, B2``, the equation is
  ``x'' + 2 eps mu x' + [1 + eps gamma cos(w tbar + phase_g)] x = eps F cos(w tbar + phase_F)``
  with ``w = omega / omega0 = f / f0``, ``gamma, F >= 0`` and the signs in the phases.
* ``eps`` is a bookkeeping parameter: only ``eps mu``, ``eps gamma``, ``eps F`` are
  physical. We adopt the paper's definition ``eps = r_m / R``; nothing observable (the
  tongue edges in w or in Hz, growth rates) depends on it.
* Multiple scales: ``T0 = tbar``, ``T1 = eps tbar``, ``w = 2 + eps sigma`` (the drive's
  detuning from twice the natural frequency, in units of omega0).
"""

from __future__ import annotations

import sympy as sp

from . import magnet
from .magnet import DIMENSIONS as _MAGNET_DIMENSIONS
from .magnet import check_dimensions
from .record import Derivation, Kernel, Pack, identity, paper_claim

SECTION = "mathieu"

theta = magnet.theta
I, beta, k = sp.symbols("I beta k", positive=True)
t, f = magnet.t, magnet.f
tbar, omega0 = sp.symbols("tbar omega0", positive=True)
eps, mu, gamma, F, sigma = sp.symbols("epsilon mu gamma F sigma", real=True)
eps_mu, eps_gamma, eps_F, w = sp.symbols("eps_mu eps_gamma eps_F w", real=True)
phase_g, phase_F = sp.symbols("phase_g phase_F", real=True)
A1, A2, B1, B2 = sp.symbols("A1 A2 B1 B2", real=True)
x_, v_ = sp.symbols("x v", real=True)

DIMENSIONS = {
    **_MAGNET_DIMENSIONS,
    I: (1, 2, 0, 0), beta: (1, 2, -1, 0), k: (1, 2, -2, 0),
}
DIMENSIONLESS = (0, 0, 0, 0)

# The paper's stated parameters (main text and Methods).
PAPER = dict(c=sp.Rational(7, 10), R=sp.Rational(12, 100), f0=6, t_relax=sp.Rational(1, 6),
             eps=sp.Rational(16, 100), theta_bar=sp.Rational(137, 100))


def linearize():
    """The linear equation in tbar from the full pendulum, for generic A(theta), B(theta).

    Returns (lhs - rhs of the dimensionless linear equation divided by k, x(tbar)).
    """
    y = sp.Function("y")
    x = sp.Function("x")
    big_a, big_b = sp.Function("A"), sp.Function("B")
    delta, s = sp.symbols("delta s")
    om = sp.Symbol("omega", positive=True)
    torque = -(sp.diff(big_a(s), s) * sp.cos(om * t) + sp.diff(big_b(s), s) * sp.sin(om * t))
    full = (I * y(t).diff(t, 2) + 2 * beta * y(t).diff(t) + k * sp.sin(s)
            - torque)
    # theta = delta y: keep O(delta^0) (the forcing) and O(delta) (the linear part).
    expanded = full.subs(s, delta * y(t)).doit()
    series = expanded.subs(delta, 0) + delta * sp.diff(expanded, delta).subs(delta, 0)
    linear = sp.expand(series.subs(delta, 1).doit())
    derivs = {
        sp.Subs(sp.Derivative(big_a(s), s), s, 0): A1,
        sp.Subs(sp.Derivative(big_b(s), s), s, 0): B1,
        sp.Subs(sp.Derivative(big_a(s), (s, 2)), s, 0): A2,
        sp.Subs(sp.Derivative(big_b(s), (s, 2)), s, 0): B2,
    }
    linear = linear.subs(derivs)
    # Dimensionless time tbar = omega0 t, omega0 = sqrt(k / I), omega = w omega0.
    scaled = linear.subs(y(t), x(omega0 * t)).doit().subs(t, tbar / omega0).doit()
    scaled = sp.expand(scaled.subs({om: w * omega0}).subs(omega0, sp.sqrt(k / I)) / k)
    return scaled, x(tbar)


def closed_forms():
    """Closed forms of eps mu, eps gamma, eps F and the phases from A1, A2, B1, B2."""
    return dict(
        eps_mu=beta / sp.sqrt(k * I),
        eps_gamma=sp.sqrt(A2**2 + B2**2) / k,
        phase_g=sp.atan2(-B2, A2),
        eps_F=sp.sqrt(A1**2 + B1**2) / k,
        phase_F=sp.atan2(B1, -A1),
    )


def multiple_scales():
    """The 2:1 resonance of x'' + 2 eps mu x' + (1 + eps gamma cos(w tbar)) x = 0.

    Functions of T0 are Laurent polynomials in E = exp(i T0), on which D0 = i E d/dE.
    Returns a dict: the secular condition, the slow-flow matrix, its eigenvalues, the
    transition curves sigma_pm, the threshold gamma_c.
    """
    E, T1 = sp.symbols("E T1")
    a_fn, ab_fn = sp.Function("a"), sp.Function("abar")  # A(T1) and its conjugate
    x0 = a_fn(T1) * E + ab_fn(T1) / E

    def d0(u):
        return sp.expand(sp.I * E * sp.diff(u, E))

    def d1(u):
        return sp.diff(u, T1)

    # cos(w T0) with w T0 = 2 T0 + sigma T1.
    cos_drive = (E**2 * sp.exp(sp.I * sigma * T1) + E**-2 * sp.exp(-sp.I * sigma * T1)) / 2
    x1 = sp.Function("x1")
    # d/dtbar = D0 + eps D1; collect the O(eps) equation D0^2 x1 + x1 = rhs1.
    e = sp.Symbol("e")
    x_total = x0 + e * x1(E, T1)

    def dt(u):
        return d0(u) + e * d1(u)

    equation = sp.expand(dt(dt(x_total)) + 2 * e * mu * dt(x_total)
                         + (1 + e * gamma * cos_drive) * x_total)
    order0 = equation.coeff(e, 0)
    order1 = equation.coeff(e, 1)
    rhs1 = sp.expand(-(order1 - (d0(d0(x1(E, T1))) + x1(E, T1))))
    secular = sp.expand(rhs1.coeff(E, 1))  # resonant with the homogeneous solution exp(i T0)
    # Slow flow in the rotating frame: A = (u + i v) exp(i sigma T1 / 2).
    u, v = sp.Function("u")(T1), sp.Function("v")(T1)
    rot = sp.exp(sp.I * sigma * T1 / 2)
    flow = sp.expand(secular.subs({a_fn(T1): (u + sp.I * v) * rot,
                                   ab_fn(T1): (u - sp.I * v) / rot}).doit() / rot)
    du, dv, uu, vv = sp.symbols("du dv uu vv", real=True)
    flow_s = flow.subs({u.diff(T1): du, v.diff(T1): dv}).subs({u: uu, v: vv})
    re_part, im_part = sp.expand(sp.re(flow_s)), sp.expand(sp.im(flow_s))
    slow = sp.solve([re_part, im_part], [du, dv], dict=True)[0]
    matrix = sp.Matrix([[sp.expand(slow[du]).coeff(uu), sp.expand(slow[du]).coeff(vv)],
                        [sp.expand(slow[dv]).coeff(uu), sp.expand(slow[dv]).coeff(vv)]])
    lam = sp.Symbol("lambda")
    eigen = sp.solve(sp.factor(matrix.charpoly(lam).as_expr()), lam)
    edges = sp.solve(sp.Eq(matrix.det(), 0), sigma)
    # The threshold: the smallest gamma > 0 with an edge, i.e. the edges meet at sigma = 0.
    threshold = [g for g in sp.solve(sp.Eq(matrix.det().subs(sigma, 0), 0), gamma)
                 if g.subs(mu, 1) > 0]
    return dict(order0=order0, x0=x0, secular=secular, matrix=matrix, eigenvalues=eigen,
                edges=edges, threshold=threshold, E=E, T1=T1, a=a_fn, abar=ab_fn, x1=x1)


def _small_angle_equation(claims):
    """SI Sec. 4.3: the linearized driven pendulum as a forced Mathieu equation."""
    # 1. Linearization and dimensionless time, for generic A(theta), B(theta).
    linear, x = linearize()
    cf = closed_forms()
    template = (x.diff(tbar, 2) + 2 * eps_mu * x.diff(tbar)
                + (1 + eps_gamma * sp.cos(w * tbar + phase_g)) * x
                - eps_F * sp.cos(w * tbar + phase_F))
    named = {eps_mu: cf["eps_mu"], eps_gamma: cf["eps_gamma"], phase_g: cf["phase_g"],
             eps_F: cf["eps_F"], phase_F: cf["phase_F"]}
    template = sp.expand(sp.expand_trig(template.subs(named)))
    claims.append(identity(
        "mathieu.linearization", SECTION,
        "I theta'' + 2 beta theta' + k sin(theta) = -dU/dtheta, U = A(theta) cos(omega t) + "
        "B(theta) sin(omega t), linearized about theta = 0 and written in tbar = omega0 t, is "
        "x'' + 2 eps mu x' + [1 + eps gamma cos(w tbar + phase_g)] x = eps F cos(w tbar + "
        "phase_F) with eps mu = beta/sqrt(k I), eps gamma = sqrt(A2^2 + B2^2)/k, phase_g = "
        "atan2(-B2, A2), eps F = sqrt(A1^2 + B1^2)/k, phase_F = atan2(B1, -A1), w = omega/omega0 "
        "(A1 = A'(0), A2 = A''(0), likewise B)",
        sp.expand(sp.expand_trig(linear)), template))

    return linear, cf


def _phases(claims):
    """The parametric and the direct drive's phases, and the dipole drive's A', B', A'', B''."""
    # 2. The phases: one removable by a time shift, the other not in general.
    shift = sp.expand_trig(sp.cos(w * (tbar - phase_g / w) + phase_g) - sp.cos(w * tbar))
    claims.append(identity(
        "mathieu.phase_shift", SECTION,
        "the time shift tbar -> tbar - phase_g/w removes phase_g and leaves the relative phase "
        "phase_F - phase_g on the forcing; the homogeneous equation (the tongue) does not "
        "depend on either phase", sp.simplify(shift), 0))
    m = magnet.model("normal")
    derivs = {
        A1: sp.diff(m["A"], theta).subs(theta, 0), B1: sp.diff(m["B"], theta).subs(theta, 0),
        A2: sp.diff(m["A"], theta, 2).subs(theta, 0), B2: sp.diff(m["B"], theta, 2).subs(theta, 0),
    }
    # A configuration in the paper's range: c = 0.7, R = 12 cm, theta_bar = 1.37, the
    # magnet at r_m = 0.16 R (the paper's eps), d = 5 cm, the vertical-plane rotor.
    config = {magnet.c: PAPER["c"], magnet.R: PAPER["R"], magnet.theta_bar: PAPER["theta_bar"],
              magnet.r_m: PAPER["eps"] * PAPER["R"], magnet.phi_m: sp.Rational(3, 10),
              magnet.d: sp.Rational(5, 100), magnet.m1: 1, magnet.m2: 1, magnet.mu0: 1,
              magnet.a_h: 1, magnet.a_t: 0, magnet.a_z: 0, magnet.b_h: 0, magnet.b_t: 0,
              magnet.b_z: 1}
    values = {s: sp.Float(e.subs(config).evalf(30), 30) for s, e in derivs.items()}
    cross = (A1 * B2 - A2 * B1).subs(values)
    rel = sp.Float(cross / (sp.sqrt(values[A1]**2 + values[B1]**2)
                            * sp.sqrt(values[A2]**2 + values[B2]**2)), 6)
    claims.append(paper_claim(
        "mathieu.phases", SECTION,
        "Eq. (Mathieu eq) has no phases: the parametric and the direct drive are in phase "
        "(phase_F = phase_g mod pi, i.e. A1 B2 - A2 B1 = 0); sin(phase_F - phase_g) for the "
        "dipole drive at c = 0.7, R = 12 cm, theta_bar = 1.37, r_m = 0.16 R, phi_m = 0.3, "
        "d = 5 cm, vertical rotor plane",
        0, rel, expect="differs",
        because="for the dipole drive the direct forcing ~ (A'(0), B'(0)) and the parametric "
        "drive ~ (A''(0), B''(0)) are generally not parallel; a time shift removes one phase "
        "only. The paper's form assumes both in phase (or drops the relative phase); it does "
        "not matter for the tongue (homogeneous equation), only for the forced response",
        paper_text="no phases (relative phase 0)"))

    return derivs


def _eps(claims, cf):
    """The small parameter eps: its definition and the paper's value."""
    # 3. eps: definition and the paper's value.
    claims.append(paper_claim(
        "mathieu.eps.value", SECTION,
        "eps = r_m / R ~ 0.16 from the stated parameters (R = 12 cm; the magnet on the edge)",
        sp.Rational(16, 100), magnet.r_m / magnet.R, expect="differs",
        because="not reproducible: the paper states neither r_m nor the sheet's radius. "
        "eps = 0.16 with R = 12 cm implies r_m = 1.92 cm on the reference disk (a horizontal "
        "radius ~ c r_m = 1.34 cm on the plate), about the 1.5 cm diameter of the magnet said "
        "to be glued on the edge. We adopt eps = r_m / R as a bookkeeping parameter; the "
        "tongue in w or Hz depends only on eps mu, eps gamma",
        paper_text="eps = r_m/R ~ 0.16"))
    f0_, tr = PAPER["f0"], PAPER["t_relax"]
    damping = 1 / (2 * sp.pi * f0_ * tr)  # eps mu = beta / sqrt(k I) = 1 / (omega0 t_relax)
    claims.append(paper_claim(
        "mathieu.eps.damping", SECTION,
        "the paper's 0.16 is reproduced, to its two printed digits, by the damping number "
        "eps mu = beta / sqrt(k I) = 1 / (omega0 t_relax) = 1/(2 pi f0 t_relax) with f0 = 6 Hz, "
        "t_relax = 1/6 s (t_relax = I / beta, the decay time of exp(-t/t_relax))",
        sp.Rational(16, 100), sp.Rational(round(float(damping) * 100), 100),
        paper_text="eps ~ 0.16",
        because=""))
    claims.append(identity(
        "mathieu.eps_mu.t_relax", SECTION,
        "eps mu = beta / sqrt(k I) = 1 / (omega0 t_relax) with t_relax = I / beta",
        cf["eps_mu"] - 1 / (sp.sqrt(k / I) * (I / beta)), 0))



def _dimensions(claims, cf, derivs):
    """The coefficients in physical parameters, and that they are dimensionless."""
    # 4. Dimensions of the coefficients, in physical parameters.
    physical = {name: expr.subs(derivs) for name, expr in cf.items()}
    for name in ("eps_mu", "eps_gamma", "eps_F"):
        claims.append(check_dimensions(
            f"mathieu.{name}.dimensions", f"{name} is dimensionless", physical[name],
            DIMENSIONS, DIMENSIONLESS))

    return physical


def _tongue(claims):
    """The 2:1 tongue by multiple scales, and the paper's printed edges."""
    # 5. The tongue by multiple scales.
    ms = multiple_scales()
    claims.append(identity(
        "mathieu.ms.order0", SECTION,
        "at O(1) x0 = A(T1) exp(i T0) + cc solves D0^2 x0 + x0 = 0", ms["order0"], 0))
    a, ab, T1 = ms["a"], ms["abar"], ms["T1"]
    claims.append(identity(
        "mathieu.ms.secular", SECTION,
        "removing the secular term exp(i T0) at O(eps) gives -2 i (A' + mu A) - (gamma/2) "
        "conj(A) exp(i sigma T1) = 0 (derived by collecting the coefficient, shown here)",
        ms["secular"],
        sp.expand(-2 * sp.I * (a(T1).diff(T1) + mu * a(T1))
                  - gamma / 2 * ab(T1) * sp.exp(sp.I * sigma * T1))))
    lam_plus = -mu + sp.sqrt(gamma**2 / 16 - sigma**2 / 4)
    claims.append(identity(
        "mathieu.ms.growth", SECTION,
        "slow-flow eigenvalues (growth rate per unit T1 = eps tbar) lambda = -mu +- "
        "sqrt(gamma^2/16 - sigma^2/4)",
        sp.Matrix(sorted(ms["eigenvalues"], key=str)),
        sp.Matrix(sorted([lam_plus, -mu - sp.sqrt(gamma**2 / 16 - sigma**2 / 4)], key=str)),
    ))
    edge = 2 * sp.sqrt(gamma**2 / 16 - mu**2)
    derived_edges = sorted(ms["edges"], key=lambda e: sp.sign(e.subs({gamma: 10, mu: 1})))
    claims.append(identity(
        "mathieu.ms.edges", SECTION,
        "tongue edges (zero growth) w = 2 + eps sigma_pm, sigma_pm = +-2 sqrt(gamma^2/16 - mu^2) "
        "= +-sqrt(gamma^2/4 - 4 mu^2)", sp.Matrix(derived_edges), sp.Matrix([-edge, edge])))
    claims.append(paper_claim(
        "mathieu.sigma.paper_detuning", SECTION,
        "sigma_pm = +-sqrt(gamma^2/16 - mu^2) with the detuning w = omega/omega0 = 2 + eps sigma",
        sp.sqrt(gamma**2 / 16 - mu**2), derived_edges[1], expect="differs",
        because="factor 2: with w = 2 + eps sigma the edges are sigma = +-2 sqrt(gamma^2/16 - "
        "mu^2); the paper's sigma is the detuning of the response frequency w/2 = 1 + eps sigma",
        paper_text="sigma_pm = +-sqrt(gamma^2/16 - mu^2)"))
    claims.append(paper_claim(
        "mathieu.sigma.half_detuning", SECTION,
        "sigma_pm = +-sqrt(gamma^2/16 - mu^2) with the detuning w/2 = 1 + eps sigma",
        sp.sqrt(gamma**2 / 16 - mu**2), derived_edges[1] / 2,
        paper_text="sigma_pm = +-sqrt(gamma^2/16 - mu^2)"))
    claims.append(paper_claim(
        "mathieu.threshold", SECTION,
        "the tongue exists for gamma > gamma_c = 4 mu (sigma_pm real), i.e. eps gamma > 4 eps mu",
        4 * mu, ms["threshold"][0],
        paper_text="gamma^2/16 - mu^2 >= 0"))
    # In Hz: f = f0 w = 2 f0 + eps sigma f0. The paper prints eps sigma / (2 pi).
    f0 = sp.Symbol("f0", positive=True)
    sig_ms = sp.Symbol("sigma_ms", real=True)  # sigma with w = 2 + eps sigma
    claims.append(paper_claim(
        "mathieu.tongue_hz.units", SECTION,
        "tongue in Hz: f = 2 f0 + eps sigma / (2 pi) (sigma in the detuning w = 2 + eps sigma)",
        2 * f0 + eps * sig_ms / (2 * sp.pi), sp.expand(f0 * (2 + eps * sig_ms)), expect="differs",
        because="units: eps sigma is dimensionless, so eps sigma/(2 pi) is a frequency only in "
        "units of omega0 (f/omega0 = w/(2 pi), f0/omega0 = 1/(2 pi)); in Hz the shift is "
        "eps sigma f0 = eps sigma omega0/(2 pi)",
        paper_text="f = 2 f0 + eps sigma_pm/(2 pi)"))
    claims.append(paper_claim(
        "mathieu.tongue_hz.dimensionless", SECTION,
        "the paper's f = 2 f0 + eps sigma/(2 pi) read in units of omega0 (f -> f/omega0, "
        "f0 -> 1/(2 pi)) is w = 2 + eps sigma",
        (2 / (2 * sp.pi) + eps * sig_ms / (2 * sp.pi)) * 2 * sp.pi, 2 + eps * sig_ms,
        paper_text="f = 2 f0 + eps sigma_pm/(2 pi)"))
    claims.append(paper_claim(
        "mathieu.tongue_hz.combined", SECTION,
        "the paper's edges f = 2 f0 + eps sigma_pm/(2 pi), sigma_pm = sqrt(gamma^2/16 - mu^2), vs "
        "the derived f_pm = f0 (2 + eps sigma_pm) = 2 f0 +- 2 eps f0 sqrt(gamma^2/16 - mu^2)",
        2 * f0 + eps * sp.sqrt(gamma**2 / 16 - mu**2) / (2 * sp.pi),
        f0 * (2 + eps * derived_edges[1]), expect="differs",
        because="both the units (f0 vs 1/(2 pi)) and the detuning convention (factor 2): "
        "the shift of the edges from 2 f0 is eps sigma_paper omega0/pi = 4 pi f0 times the "
        "printed one",
        paper_text="f = 2 f0 + eps sigma_pm/(2 pi)"))

    return ms, lam_plus, derived_edges


def _kernels(rec, claims, linear, cf, derivs, physical, ms, lam_plus, derived_edges):
    """The system, its variational system, the coefficients and the tongue as kernels."""
    rec.expressions.update(
        linear_equation=linear, magnetic_derivatives=derivs, closed_forms=cf,
        coefficients_physical=physical, secular=ms["secular"], slow_flow=ms["matrix"],
        tongue_edges=sp.Matrix(derived_edges), growth_rate=lam_plus,
        threshold=4 * mu,
    )

    # Kernels: the system and its variational system, in the integrators' rhs(t, y, p, out) form.
    drive = (w * tbar)
    rhs = (v_, -2 * eps_mu * v_ - (1 + eps_gamma * sp.cos(drive + phase_g)) * x_
           + eps_F * sp.cos(drive + phase_F))
    rec.kernels.append(Kernel(
        "mathieu_system",
        (tbar, Pack("y", (x_, v_)), Pack("p", (eps_mu, eps_gamma, w, phase_g, eps_F, phase_F))),
        rhs, "Right-hand side (x', v') of the forced Mathieu equation in tbar = omega0 t.",
        ("dx", "dv"), into="out"))
    jac = sp.Matrix(rhs).jacobian([x_, v_])
    claims.append(identity(
        "mathieu.variational.linear", SECTION,
        "the Mathieu equation is linear: its Jacobian does not depend on the state nor on the "
        "forcing, so one fundamental matrix serves every trajectory (Floquet theory)",
        sp.Matrix([jac.diff(x_), jac.diff(v_), jac.diff(eps_F)]), sp.zeros(6, 2)))
    phi = sp.Matrix(2, 2, sp.symbols("phi_11 phi_21 phi_12 phi_22", real=True)).T
    variation = jac * phi
    rec.kernels.append(Kernel(
        "mathieu_variational",
        (tbar, Pack("y", tuple(phi.T)), Pack("p", (eps_mu, eps_gamma, w, phase_g))),
        tuple(variation.T),
        "Variational system Phi' = J(tbar) Phi of the Mathieu equation, Phi stored by columns "
        "(each column a solution (x, v)).",
        ("dphi_11", "dphi_21", "dphi_12", "dphi_22"), into="out"))
    placement = (magnet.r_m, magnet.phi_m, magnet.theta_bar, magnet.c, magnet.R, magnet.d,
                 magnet.m1, magnet.m2, magnet.mu0) + magnet.PLANE
    rec.kernels.append(Kernel(
        "magnetic_derivatives", placement,
        (derivs[A1], derivs[B1], derivs[A2], derivs[B2]),
        "A'(0), B'(0), A''(0), B''(0) (J) of U = A(theta) cos(omega t) + B(theta) sin(omega t).",
        ("A1", "B1", "A2", "B2")))
    w_phys = 2 * sp.pi * f / sp.sqrt(k / I)
    eps_def = magnet.r_m / magnet.R
    coeff = (eps_def, physical["eps_mu"] / eps_def, physical["eps_gamma"] / eps_def,
             physical["eps_F"] / eps_def, physical["phase_g"], physical["phase_F"], w_phys,
             sp.sqrt(k / I), physical["eps_mu"], physical["eps_gamma"], physical["eps_F"])
    rec.kernels.append(Kernel(
        "mathieu_coefficients", (f,) + placement + (I, beta, k), coeff,
        "Forced-Mathieu coefficients of the dipole-driven pendulum (eps = r_m / R).",
        ("eps", "mu", "gamma", "F", "phase_g", "phase_F", "w", "omega0",
         "eps_mu", "eps_gamma", "eps_F")))
    rec.kernels.append(Kernel(
        "tongue_multiple_scales", (eps, mu, gamma),
        (derived_edges[0], derived_edges[1], 2 + eps * derived_edges[0],
         2 + eps * derived_edges[1], 4 * mu),
        "2:1 tongue by multiple scales: sigma_minus, sigma_plus, w_minus, w_plus, gamma_c "
        "(NaN edges below threshold).",
        ("sigma_minus", "sigma_plus", "w_minus", "w_plus", "gamma_c")))
    rec.kernels.append(Kernel(
        "growth_rate_multiple_scales", (eps, mu, gamma, sigma), (eps * lam_plus,),
        "Growth rate per unit tbar, eps (-mu + sqrt(gamma^2/16 - sigma^2/4)), w = 2 + eps sigma "
        "(NaN where the square root is imaginary).", ("rate",)))


def derive() -> Derivation:
    rec = Derivation(name="mathieu",
                     title="Small-angle forced Mathieu equation of the driven Bonnet pendulum "
                     "and its 2:1 tongue")
    claims = rec.claims
    linear, cf = _small_angle_equation(claims)
    derivs = _phases(claims)
    _eps(claims, cf)
    physical = _dimensions(claims, cf, derivs)
    ms, lam_plus, derived_edges = _tongue(claims)
    _kernels(rec, claims, linear, cf, derivs, physical, ms, lam_plus, derived_edges)
    return rec
