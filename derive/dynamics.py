"""Kirchhoff–Love reduction of the Kelvin–Voigt sheet to the Bonnet pendulum, with aging.

Paper: Eq. (3) and the paragraphs around it (I, beta, t_relax, f0), the aging paragraph
(I -> I + I_delta delta^2, tau does not renormalize), "Estimating the natural frequency and
relaxation time" (omega_D), and "does not couple to translational modes".

Conventions: those of :mod:`energy` (full thickness ``h``, ``z in [-h/2, h/2]``, ESK
normalization), plus:

* Kirchhoff–Love kinematics: the material point at height ``z`` is ``X + z N`` of the
  constrained Bonnet motion ``R_z(theta) X(theta)`` (geometry derivation); the volume
  element is ``(1 - 2 H z + K z^2) dz dA = (1 + K z^2) dz dA`` (H = 0). The kinetic energy
  uses both exactly, so ``I`` is exact in ``h/R`` and ``r_edge/R`` within these kinematics
  (rotary inertia ``|N_theta|^2`` included).
* Strains: the KL bending strain ``eps_ab = -z (b - b_bar)_ab``, no transverse shear, and
  ``eps_zz`` from plane stress ``sigma_zz = 0`` of the Kelvin–Voigt solid
  ``sigma = C : eps + V : eps_dot``, ``C`` isotropic (Y, nu), ``V`` isotropic with shear
  viscosity ``tau`` and bulk viscosity ``zeta``. Energy and dissipation are kept at the
  KL order ``h^3`` (the order at which the strain -z b is exact); the Rayleigh function is
  ``D = (1/2) int eps_dot : V : eps_dot dV = beta theta_dot^2``.
* ``theta`` is the angle away from the preferred one; ``I_delta`` is a parameter (see the
  ledger row ``dynamics.aging.inertia``).
"""

from __future__ import annotations

import sympy as sp

from . import dimensions as dim
from . import energy as en
from . import geometry as geo
from .record import Derivation, Kernel, identity, paper_claim

SECTION = "dynamics"
ORDERS = en.ORDERS

r, R, c, phi, theta = geo.r, geo.R, geo.c, geo.phi, geo.theta
p, q, w = geo.p, geo.q, geo.w
PH = geo.PHASES
r_edge, h, Y, nu, delta, n = en.r_edge, en.h, en.Y, en.nu, en.delta, en.n
x, rho_edge = en.x, en.rho_edge
rho, tau, zeta, I_delta = sp.symbols("rho tau zeta I_delta", positive=True)
z, t = sp.symbols("z t", real=True)
I_s, beta_s, k_s, k1_s = sp.symbols("I beta k k_1", positive=True)
omega = sp.Symbol("omega", real=True)
g_acc = sp.Symbol("g", positive=True)
TO_PHYS = {rho_edge: r_edge / R}


def rigid_motion_phase(order: int):
    """X, X_theta, N, N_theta of the constrained motion R_z(theta) X(theta), phase form."""
    integrand, primitive, g = geo.weierstrass(order)
    on_disk = {w: r * p}
    family = (q * primitive.subs(on_disk)).applyfunc(PH.re)
    rot = geo.rotation_z(PH.cos(q), PH.sin(q))
    X = (rot * family).applyfunc(sp.cancel)
    g_disk = g.subs(on_disk)
    g_abs2 = sp.cancel(g_disk * PH.conj(g_disk))
    N0 = sp.Matrix([2 * PH.re(g_disk), 2 * PH.im(g_disk), g_abs2 - 1]) / (1 + g_abs2)
    N = (rot * N0).applyfunc(sp.cancel)
    d_theta = lambda m: (m.diff(q) * sp.I * q).applyfunc(sp.cancel)  # noqa: E731
    return X, d_theta(X), N, d_theta(N)


def _inertia(order: int, claims: list):
    tag = f"n{order}"
    X, Xt, N, Nt = rigid_motion_phase(order)
    geom = en.geometry_record(order).expressions
    claims.append(identity(
        f"dynamics.{tag}.bonnet_velocity_crosscheck", SECTION,
        "X_theta used here equals the geometry derivation's bonnet_velocity_rigid",
        Xt.applyfunc(PH.to_trig), geom["bonnet_velocity_rigid"]))
    claims.append(identity(
        f"dynamics.{tag}.normal_crosscheck", SECTION,
        "N used here equals the geometry derivation's unit_normal_rigid",
        N.applyfunc(PH.to_trig), geom["unit_normal_rigid"]))
    K = en.gaussian_curvature(order)
    H = geom["mean_curvature"]
    claims.append(identity(
        f"dynamics.{tag}.volume_element", SECTION,
        "KL volume element (1 - 2 H z + K z^2) reduces to (1 + K z^2) (H = 0)",
        1 - 2 * H * z + K * z**2, 1 + K * z**2))
    lam2 = en.lam2(order)
    # Kinetic energy per theta_dot^2 / 2, integrated through the thickness first.
    speed2 = sp.expand((Xt + z * Nt).dot(Xt + z * Nt))
    through = sp.integrate(sp.expand(speed2 * (1 + K * z**2)), (z, -h / 2, h / 2))
    avg = en.constant_term(sp.together(through), p)
    claims.append(identity(
        f"dynamics.{tag}.inertia_density_theta_free", SECTION,
        "the phi-averaged kinetic-energy density does not depend on theta: I is a constant",
        sp.cancel(avg.diff(q)), 0))
    xt2 = en.constant_term(sp.expand(Xt.dot(Xt)), p)
    nt2 = sp.cancel(en.constant_term(sp.expand(Nt.dot(Nt)), p))
    leading = rho * h * en.disk_integral(xt2 * lam2)
    s = (r / R) ** (2 * order)
    claims.append(identity(
        f"dynamics.{tag}.rotary", SECTION,
        "|N_theta|^2 = N_x^2 + N_y^2 = 4 s/(1 + s)^2, s = (r/R)^(2n) (N_theta = z x N)",
        nt2, 4 * s / (1 + s) ** 2))
    # Checked on the density, where it is cheap (integrating the whole density was ~20 s);
    # I follows term by term, by linearity, from the parts integrated below.
    claims.append(identity(
        f"dynamics.{tag}.inertia_parts", SECTION,
        "the phi-averaged kinetic-energy density is (h + K h^3/12) |X_theta|^2 + (h^3/12 + "
        "K h^5/80) |N_theta|^2 (K depends on r alone), so I = rho int dA [ (h + K h^3/12) "
        "|X_theta|^2 + (h^3/12 + K h^5/80) |N_theta|^2 ], integrated term by term",
        avg, (h + K * h**3 / 12) * xt2 + (h**3 / 12 + K * h**5 / 80) * nt2))
    rotary = rho * (h**3 / 12) * en.disk_integral(nt2 * lam2)
    k_h3 = rho * (h**3 / 12) * en.disk_integral(xt2 * K * lam2)
    k_h5 = rho * (h**5 / 80) * en.disk_integral(nt2 * K * lam2)
    parts = [sp.factor(sp.simplify(e)) for e in (leading, rotary, k_h3, k_h5)]
    return sp.Add(*parts), leading, X, Xt, N, Nt


def _plane_stress(claims):
    """3D isotropic elasticity + viscosity, eps_zz from sigma_zz = 0, in an orthonormal frame."""
    lam_L = Y * nu / ((1 + nu) * (1 - 2 * nu))
    mu = Y / (2 * (1 + nu))
    a, b_, e = sp.symbols("a b e", real=True)  # in-plane strain components (orthonormal)
    ezz = sp.Symbol("e_zz", real=True)
    eps = sp.Matrix([[a, b_, 0], [b_, e, 0], [0, 0, ezz]])
    stress = lam_L * eps.trace() * sp.eye(3) + 2 * mu * eps
    ezz_sol = sp.solve(stress[2, 2], ezz)[0]
    w3 = sp.Rational(1, 2) * sum(stress[i, j] * eps[i, j] for i in range(3) for j in range(3))
    w2 = sp.cancel(w3.subs(ezz, ezz_sol))
    L2 = sp.Matrix([[a, b_], [b_, e]])
    A_LL = Y / (1 + nu) * (nu / (1 - nu) * L2.trace() ** 2 + (L2 * L2).trace())
    claims.append(identity(
        "dynamics.plane_stress.elastic", SECTION,
        "plane stress (sigma_zz = 0) reduces the 3D isotropic density to (1/2) A(eps, eps), "
        "A = Y/(1+nu)[nu/(1-nu) g g + g g] (the tensor of the ESK energy)",
        w2, A_LL / 2))
    # Kelvin–Voigt: traceless in-plane strain and rate (e = -a): sigma_zz is homogeneous in
    # (e_zz, e_zz_dot), so e_zz = 0 (zero initial data) solves plane stress for all t.
    ad, bd, ezzd = sp.symbols("a_dot b_dot e_zz_dot", real=True)
    eps_dot = sp.Matrix([[ad, bd, 0], [bd, -ad, 0], [0, 0, ezzd]])
    eps_t = eps.subs(e, -a)
    visc = (zeta - 2 * tau / 3) * eps_dot.trace() * sp.eye(3) + 2 * tau * eps_dot
    kv = lam_L * eps_t.trace() * sp.eye(3) + 2 * mu * eps_t + visc
    claims.append(identity(
        "dynamics.plane_stress.kv_ezz", SECTION,
        "for traceless in-plane eps and eps_dot, sigma_zz of the KV solid vanishes at "
        "e_zz = e_zz_dot = 0, so e_zz = 0 for all time (linear ODE, zero initial data)",
        kv[2, 2].subs({ezz: 0, ezzd: 0}), 0))
    rayleigh = sp.Rational(1, 2) * sum(
        visc[i, j] * eps_dot[i, j] for i in range(3) for j in range(3)).subs(ezzd, 0)
    claims.append(identity(
        "dynamics.plane_stress.bulk_drops", SECTION,
        "the bulk viscosity zeta drops out of the Rayleigh density (the rate is traceless)",
        rayleigh.diff(zeta), 0))
    claims.append(identity(
        "dynamics.plane_stress.rayleigh_density", SECTION,
        "Rayleigh density (1/2) eps_dot : V : eps_dot = tau eps_dot : eps_dot",
        rayleigh, tau * (2 * ad**2 + 2 * bd**2)))
    return rayleigh


def _damping(order: int, claims: list):
    """beta from D = tau int dV eps_dot:eps_dot with eps_dot = -z theta_dot d_theta b."""
    second_form, _tangents, _normal = en.family_phase(order)
    b = second_form(q * en.qb)
    b_theta = (b.diff(q) * sp.I * q).applyfunc(sp.cancel)
    lam2 = en.lam2(order)
    ginv = sp.eye(2) / lam2
    # eps_dot : eps_dot with the reference metric, per z^2 theta_dot^2
    contraction = sp.cancel((ginv * b_theta * ginv * b_theta).trace())
    density = tau * sp.integrate(z**2, (z, -h / 2, h / 2)) * contraction  # per theta_dot^2
    beta = en.disk_integral(en.constant_term(density, p) * lam2)
    beta_closed = tau * h**3 / 6 * en.total_curvature_closed()
    claims.append(identity(
        f"dynamics.n{order}.damping", SECTION,
        "D = beta theta_dot^2 with beta = (tau h^3 / 6) int(-K) dA (no dependence on delta: "
        "b_bar is constant in time)",
        beta, beta_closed.subs(n, order)))
    return beta_closed


def _couplings(order: int, claims: list, X, Xt, N, Nt):
    tag = f"n{order}"
    K = en.gaussian_curvature(order)
    lam2 = en.lam2(order)
    # Momentum conjugate factor P = rho int dV (X_theta + z N_theta): mount translation u(t).
    P_density = sp.integrate(sp.expand((Xt + z * Nt) * (1 + K * z**2)), (z, -h / 2, h / 2))
    P = sp.Matrix([rho * en.disk_integral(en.constant_term(sp.together(e), p) * lam2)
                   for e in P_density])
    claims.append(identity(
        f"dynamics.{tag}.coupling.translation_momentum", SECTION,
        "P(theta) = rho int dV (X_theta + z N_theta) = 0 for every theta (each Fourier mode "
        "in phi of the Bonnet velocity is non-constant)",
        P, sp.zeros(3, 1)))
    # Generalized force on theta from a mount translation u(t): T_cross = theta_dot u_dot.P
    th = sp.Function("theta")(t)
    u = sp.Matrix([sp.Function(f"u_{a}")(t) for a in "xyz"])
    Pf = sp.Matrix([sp.Function(f"P_{a}")(th) for a in "xyz"])
    T_cross = th.diff(t) * u.diff(t).dot(Pf)
    force = -(T_cross.diff(th.diff(t)).diff(t) - T_cross.diff(th))
    claims.append(identity(
        f"dynamics.{tag}.coupling.translation_force", SECTION,
        "a mount translation u(t) (vertical or horizontal) exerts Q_theta = -u''.P(theta) "
        "on the Bonnet angle, which vanishes with P = 0",
        sp.simplify(force + u.diff(t, 2).dot(Pf)), 0))
    # Gravity along any direction e: V = rho g int dV e.(X + z N); dV/dtheta = 0.
    pos = sp.integrate(sp.expand((X + z * N) * (1 + K * z**2)), (z, -h / 2, h / 2))
    pos_avg = sp.Matrix([en.constant_term(sp.together(e), p) for e in pos])
    claims.append(identity(
        f"dynamics.{tag}.coupling.gravity", SECTION,
        "the centre of mass rho int dV (X + z N) does not depend on theta, so gravity (any "
        "direction) exerts no torque on the Bonnet angle: dV_g/dtheta = 0",
        (pos_avg.diff(q)).applyfunc(sp.cancel), sp.zeros(3, 1)))
    return P


def _equation_of_motion(claims):
    """Eq. (3) from Euler–Lagrange with Rayleigh dissipation; the acceleration the kernels use."""
    th = sp.Function("theta")(t)
    thd = th.diff(t)
    I_total = I_s + I_delta * delta**2
    T = I_total * thd**2 / 2
    E = k_s * (1 - sp.cos(th))
    D = beta_s * thd**2
    Lag = T - E
    eom = Lag.diff(thd).diff(t) - Lag.diff(th) + D.diff(thd)
    claims.append(identity(
        "dynamics.euler_lagrange", SECTION,
        "d/dt dL/dtheta_dot - dL/dtheta + dD/dtheta_dot = 0 with L = I theta_dot^2/2 - "
        "k (1 - cos theta), D = beta theta_dot^2 gives I theta'' + 2 beta theta' + k sin theta",
        eom, I_total * th.diff(t, 2) + 2 * beta_s * thd + k_s * sp.sin(th)))
    # The equation in the state (theta, omega) with theta'' = a, solved for a.
    a_sym = sp.Symbol("a")
    eom_state = (eom.subs(I_delta, 0).subs(th.diff(t, 2), a_sym).subs(thd, omega)
                 .subs(th, theta))
    (accel,) = sp.solve(eom_state, a_sym)
    power = sp.diff(I_s * omega**2 / 2 + k_s * (1 - sp.cos(theta)), omega) * accel + sp.diff(
        k_s * (1 - sp.cos(theta)), theta) * omega
    claims.append(identity(
        "dynamics.energy_balance", SECTION,
        "along solutions d/dt (T + E) = -2 beta theta_dot^2 (the dissipation rate 2D)",
        power, -2 * beta_s * omega**2))
    claims.append(paper_claim(
        "dynamics.eom_form", SECTION,
        "form of Eq. (3): I theta'' + 2 beta theta' + k sin(theta) = 0",
        sp.Symbol("I") * a_sym + 2 * beta_s * omega + k_s * sp.sin(theta),
        eom_state.subs(I_s, sp.Symbol("I")),
        paper_text="I theta'' + 2 beta theta' + [h^3 kbar] sin(theta) = 0 (stiffness: see "
        "energy.eom_stiffness)"))
    return accel


def _small_angle_motion(claims):
    """Methods: the damped harmonic motion, its envelope and frequencies."""
    s_ = sp.Symbol("s")
    roots = sp.solve(I_s * s_**2 + 2 * beta_s * s_ + k_s, s_)
    t_relax = I_s / beta_s
    omega0 = sp.sqrt(k_s / I_s)
    omega_D = sp.sqrt(k_s * I_s - beta_s**2) / I_s
    claims.append(identity(
        "dynamics.linear.envelope", SECTION,
        "(s + 1/t_relax)^2 = -omega_D^2 at both roots: envelope exp(-t/t_relax), "
        "t_relax = I/beta; omega_D^2 = omega0^2 - 1/t_relax^2, omega0^2 = k/I",
        sp.Matrix([sp.expand((rt + 1 / t_relax) ** 2) for rt in roots]),
        sp.Matrix([-omega_D**2, -omega_D**2]).applyfunc(sp.expand)))
    claims.append(identity(
        "dynamics.linear.omega_D", SECTION, "omega_D^2 = omega0^2 - 1/t_relax^2",
        omega_D**2, omega0**2 - 1 / t_relax**2))
    return t_relax, omega0, omega_D


def _aging_transition(claims):
    """delta_c: omega0 t_relax = 1 with k = delta k_1, I = I_0 (+ I_delta delta^2)."""
    crit = sp.solve(sp.Eq(delta * k1_s * I_s / beta_s**2, 1), delta)[0]
    claims.append(identity(
        "dynamics.critical_aging", SECTION,
        "overdamped/underdamped transition omega0 t_relax = 1 at delta_c = beta^2/(k_1 I) "
        "(I_delta = 0; k = delta k_1); with I_delta: k_1 delta (I + I_delta delta^2) = beta^2, "
        "a unique root (the left side increases in delta)",
        crit, beta_s**2 / (k1_s * I_s)))
    return crit


def _paper_claims(claims, inertia1, leading1, beta, k, t_relax, omega0, omega_D):
    """The paper's printed forms of I, beta, t_relax, f0, aging and couplings (n = 1)."""
    I1, lead1 = inertia1, leading1
    F = sp.factor(sp.cancel(lead1 / (rho * h * c**4 * R**4))).subs(rho_edge, x)
    F_half = float(F.subs(x, sp.Rational(1, 2)))
    claims.append(paper_claim(
        "dynamics.inertia.leading", SECTION,
        "moment of inertia at leading order in h/R, n = 1: paper I ~ c^4 h R^4 rho "
        "(rho_edge = r_edge/R)",
        c**4 * h * R**4 * rho, lead1, expect="differs",
        because=f"derived I = c^4 h R^4 rho F(r_edge/R) + O(h^3) with F(x) = {sp.sstr(F)} "
        "(= pi x^6/6 + ... for small x): the paper's prefactor omits this dimensionless "
        f"function of r_edge/R, x = r_edge/R (F = {F_half:.5f} at x = 1/2); the scaling c^4 h R^4 rho "
        "matches",
        paper_text="I ~ c^4 h R^4 rho + O[(h/R)^2]"))
    rel = sp.cancel((I1 - lead1) / lead1)
    powers = sorted({m[0] for m in sp.Poly(sp.expand(sp.numer(sp.together(rel))), h).monoms()})
    denom_h = sp.Poly(sp.denom(sp.together(rel)), h).degree()
    claims.append(paper_claim(
        "dynamics.inertia.correction_order", SECTION,
        "the exact I (rotary inertia and K z^2 volume term) differs from the leading one by a "
        "relative O((h/R)^2): lowest power of h in (I - I_lead)/I_lead",
        2, min(powers) - denom_h,
        paper_text="+ O[(h/R)^2]"))
    beta1 = beta.subs(n, 1)
    claims.append(paper_claim(
        "dynamics.damping", SECTION, "damping coefficient: paper beta = h^3 tau",
        h**3 * tau, beta1, expect="differs",
        because="derived beta = (tau h^3/6) int(-K) dA = (2 pi/3) tau h^3 s/(1+s), "
        "s = (r_edge/R)^2: the paper's h^3 tau times int(-K)dA/6 (Rayleigh D = (1/2) int "
        "eps_dot:V:eps_dot dV, V = 2 tau (deviatoric) + zeta (bulk), full thickness h)",
        paper_text="beta = h^3 tau"))
    claims.append(paper_claim(
        "dynamics.damping.no_aging", SECTION,
        "the shear viscosity does not renormalize with aging: d beta / d delta = 0",
        0, beta.diff(delta), paper_text="tau doesn't renormalize"))
    claims.append(paper_claim(
        "dynamics.relaxation_time", SECTION,
        "relaxation time of the small-angle motion: paper t_relax = beta / I",
        beta_s / I_s, t_relax, expect="differs",
        because="the envelope of I theta'' + 2 beta theta' + k theta = 0 is exp(-beta t / I), "
        "so t_relax = I/beta; the paper's beta/I is its inverse, a rate (see "
        "dynamics.dimension.paper_t_relax)",
        paper_text="t_relax = beta / I"))
    claims.append(paper_claim(
        "dynamics.omega_D", SECTION,
        "omega_D = sqrt(omega0^2 - 1/t_relax^2) (Methods), with the derived t_relax = I/beta",
        sp.sqrt(omega0**2 - 1 / t_relax**2), omega_D,
        paper_text="omega_D = sqrt(omega0^2 - 1/t_relax^2)"))
    k1 = k.subs(n, 1)
    claims.append(paper_claim(
        "dynamics.natural_frequency", SECTION,
        "natural frequency: paper f0 = (1/2 pi) sqrt(h^3 kbar / I) vs derived sqrt(k/I)/(2 pi)",
        sp.sqrt(h**3 * en.kbar / I_s) / (2 * sp.pi), sp.sqrt(k1 / I_s) / (2 * sp.pi),
        expect="differs",
        because="inherits energy.eom_stiffness: k = 2 delta h^3 kbar int(-K)dA, so "
        "f0_derived / f0_paper = sqrt(2 delta int(-K) dA) = sqrt(8 pi delta s/(1+s))",
        paper_text="f0 = (1/2 pi) sqrt(h^3 kbar / I)"))
    claims.append(paper_claim(
        "dynamics.aging.inertia", SECTION,
        "aging renormalizes I -> I + I_delta delta^2 (paper, I_delta finite); derived: the "
        "kinetic energy of the constrained Bonnet motion does not involve b_bar",
        I1 + I_delta * delta**2, I1, expect="differs",
        because="within the model (motion confined to the Bonnet family, quasistatic aging, "
        "b_bar = delta b(theta_bar) entering only the elastic energy) T depends on the motion "
        "alone, so I is independent of delta and I_delta = 0. A nonzero I_delta needs the "
        "mode shape itself to change with delta (the aged ground state and mode are no longer "
        "exact isometries), an ansatz the paper defers to its unpublished SI 3.5; I_delta is "
        "therefore a parameter (default 0)",
        paper_text="I -> I + I_delta delta^2"))
    claims.append(paper_claim(
        "dynamics.coupling.translations", SECTION,
        "the Bonnet mode does not couple to translations (vertical/horizontal shaking) or "
        "gravity: generalized force on theta, every order",
        sp.zeros(2, 1), sp.zeros(2, 1),
        paper_text="the Bonnet isometry does not couple to translational modes"))

    return beta1, k1


def _dimensions(claims, inertia1, leading1, beta1, k1, t_relax, omega0, omega_D, crit):
    """Every derived quantity's dimension, and the dimensions of the paper's forms."""
    I1, lead1 = inertia1, leading1
    derived = {
        "inertia": (I1, dim.INERTIA), "inertia_leading": (lead1, dim.INERTIA),
        "damping": (beta1, dim.DAMPING), "stiffness": (k1, dim.ENERGY),
        "kinetic_energy": (I_s * omega**2 / 2, dim.ENERGY),
        "rayleigh": (beta_s * omega**2, dim.ENERGY / dim.time),
        "eom": (I_s * sp.Symbol("theta_dot") / sp.Symbol("t") + 2 * beta_s * omega
                + k_s * sp.sin(theta), dim.ENERGY),
        "t_relax": (t_relax, dim.time), "omega0": (omega0, dim.RATE),
        "omega_D": (omega_D, dim.RATE), "delta_c": (crit, dim.DIMENSIONLESS),
        "inertia_aged": (I1 + I_delta * delta**2, dim.INERTIA),
    }
    for key, (expr, expected) in derived.items():
        claims.append(dim.check(f"dynamics.dimension.{key}", SECTION, key, expr, expected))
    kbar = en.kbar
    for key, quantity, expr, expect, because, text in (
        ("paper_inertia", dim.INERTIA, c**4 * h * R**4 * rho, "matches", "",
         "[c^4 h R^4 rho] = kg m^2"),
        ("paper_beta", dim.DAMPING, h**3 * tau, "matches", "", "[h^3 tau] = J s"),
        ("paper_t_relax", dim.time, beta_s / I_s, "differs",
         "beta/I has dimension 1/s: t_relax = beta/I is a rate, not a time", "[beta/I] = 1/s"),
        ("paper_f0", dim.RATE, sp.sqrt(h**3 * kbar / I_s) / (2 * sp.pi), "matches", "",
         "[sqrt(h^3 kbar / I)] = 1/s"),
        ("paper_omega_D", dim.RATE, sp.sqrt(omega0**2 - 1 / t_relax**2), "matches", "",
         "[sqrt(omega0^2 - 1/t_relax^2)] = 1/s (with t_relax a time)"),
    ):
        claims.append(dim.paper_dimension_claim(
            f"dynamics.dimension.{key}", SECTION, f"dimension of the paper's {text}",
            quantity, expr, expect=expect, because=because, paper_text=text))



def derive() -> Derivation:
    d = Derivation(name="dynamics",
                   title="Kirchhoff–Love Kelvin–Voigt sheet reduced to the Bonnet pendulum")
    claims = d.claims
    _plane_stress(claims)
    inertias, leadings = {}, {}
    for order in ORDERS:
        inertia, leading, X, Xt, N, Nt = _inertia(order, claims)
        inertias[order], leadings[order] = inertia, leading
        _damping(order, claims)
        _couplings(order, claims, X, Xt, N, Nt)
    beta = tau * h**3 / 6 * en.total_curvature_closed()
    k = en.stiffness_closed()
    accel = _equation_of_motion(claims)
    t_relax, omega0, omega_D = _small_angle_motion(claims)
    crit = _aging_transition(claims)
    beta1, k1 = _paper_claims(claims, inertias[1], leadings[1], beta, k, t_relax, omega0,
                             omega_D)
    _dimensions(claims, inertias[1], leadings[1], beta1, k1, t_relax, omega0, omega_D, crit)
    d.expressions.update(
        inertia_n1=inertias[1], inertia_n2=inertias[2],
        inertia_leading_n1=leadings[1], inertia_leading_n2=leadings[2],
        damping=beta, relaxation_time=t_relax, natural_frequency=omega0 / (2 * sp.pi),
        damped_frequency=omega_D / (2 * sp.pi), critical_aging=crit,
    )
    d.kernels += [
        Kernel("pendulum_rhs", (theta, omega, I_s, beta_s, k_s), (omega, accel),
               "Right-hand side of I theta'' + 2 beta theta' + k sin(theta) = 0 as a first-order "
               "system in (theta, omega).", ("dtheta", "domega")),
        Kernel("kinetic_energy", (omega, I_s), (I_s * omega**2 / 2,),
               "T = I omega^2 / 2 [J].", ("T",)),
        Kernel("dissipation_rate", (omega, beta_s), (2 * beta_s * omega**2,),
               "Rate of energy loss 2 D = 2 beta omega^2 [W].", ("power",)),
        Kernel("damping", (r_edge, R, h, tau, n), (beta.subs(TO_PHYS),),
               "beta = (tau h^3/6) int(-K) dA [J s] (order n).", ("beta",)),
    ]
    for order in ORDERS:
        d.kernels.append(Kernel(
            f"inertia_n{order}", (c, R, r_edge, h, rho, delta, I_delta),
            ((inertias[order] + I_delta * delta**2).subs(TO_PHYS),
             leadings[order].subs(TO_PHYS)),
            f"Moment of inertia of the Bonnet mode, order n = {order}, exact in h/R within KL "
            "kinematics, plus the aging term I_delta delta^2 [kg m^2]; and its leading "
            "(membrane, O(h)) part.", ("I", "I_leading")))
    d.kernels += [
        Kernel("pendulum_constants", (I_s, beta_s, k_s),
               (omega0 / (2 * sp.pi), t_relax, omega_D / (2 * sp.pi), omega0 * t_relax),
               "f0 [Hz], t_relax = I/beta [s], f_D [Hz] (NaN when overdamped, k I < beta^2), "
               "and omega0 t_relax (> 1: underdamped).",
               ("f0", "t_relax", "f_D", "omega0_t_relax")),
        Kernel("critical_aging", (I_s, beta_s, k1_s), (crit,),
               "delta_c = beta^2/(k_1 I) at omega0 t_relax = 1 for I_delta = 0 (k = delta k_1).",
               ("delta_c",)),
    ]
    _per_inertia(d, omega0, t_relax)
    return d


def _per_inertia(d: Derivation, omega0, t_relax):
    """What a fit of the free decay measures, f0 and t_relax, as the equation's coefficients
    per unit inertia: beta/I and k/I, solved from the derived omega0 = sqrt(k/I) and
    t_relax = I/beta (so that I theta'' + 2 beta theta' + k sin theta = 0 is integrated with
    I = 1 in the fit of ``enneper-sym fit``)."""
    f0_s = sp.Symbol("f0", positive=True)
    tr_s = sp.Symbol("t_relax", positive=True)
    (solution,) = sp.solve([omega0.subs(I_s, 1) - 2 * sp.pi * f0_s,
                            t_relax.subs(I_s, 1) - tr_s], [beta_s, k_s], dict=True)
    per_beta, per_k = solution[beta_s], solution[k_s]
    d.claims.append(identity(
        "dynamics.per_inertia", SECTION,
        "(beta/I, k/I) from (f0, t_relax): (1/t_relax, 4 pi^2 f0^2), and back through "
        "omega0 = sqrt(k/I), t_relax = I/beta at any I",
        sp.Matrix([per_beta, per_k, (omega0 / (2 * sp.pi)).subs(
            {k_s: per_k * I_s}), t_relax.subs(beta_s, per_beta * I_s)]),
        sp.Matrix([1 / tr_s, 4 * sp.pi**2 * f0_s**2, f0_s, tr_s])))
    for key, expr, expected in (("beta_per_inertia", per_beta, dim.RATE),
                                ("k_per_inertia", per_k, dim.RATE**2)):
        d.claims.append(dim.check(f"dynamics.dimension.{key}", SECTION, key, expr, expected))
    d.kernels.append(Kernel(
        "pendulum_per_inertia", (f0_s, tr_s), (per_beta, per_k),
        "beta/I [1/s] and k/I [1/s^2] of a free decay with natural frequency f0 [Hz] and "
        "relaxation time t_relax [s].", ("beta_per_I", "k_per_I")))
