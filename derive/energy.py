"""Elastic energy of the aged Enneper plate along the Bonnet motion.

Paper: Eq. (2) (bending energy of the aged sheet), the aging paragraph
(kbar -> delta kbar), and the saddle-splay rigidity kbar = Y / [12 (1 + nu)].

Conventions (stated once; the ledger shows their consequences):

* ``h`` is the **full** thickness; the thickness coordinate is ``z in [-h/2, h/2]`` about
  the midsurface, so ``int z^2 dz = h^3 / 12``.
* Energy in the Efrati–Sharon–Kupferman normalization (incompatible elasticity, 2009):
  ``E = int dA [ (h/8) A(g - g_bar, g - g_bar) + (h^3/24) A(b - b_bar, b - b_bar) ]`` with
  the isotropic plane-stress tensor on the reference metric
  ``A^{abcd} = Y/(1+nu) [ nu/(1-nu) g^ab g^cd + g^ac g^bd ]`` and
  ``dA = sqrt(det g_bar) dr dphi``. This is the thickness integral of the 3D
  Saint-Venant–Kirchhoff density with the Kirchhoff–Love strain ``-z (b - b_bar)``
  (see :mod:`dynamics`). For a traceless ``L`` the bending density is
  ``Y h^3 / (24 (1+nu)) tr(L^2) = (h^3 kbar / 2) tr(L^2)``.
* Reference metric ``g_bar`` = the metric of the family (it does not depend on the Bonnet
  angle, so the Bonnet motion does not stretch). Prescribed curvature of the aged sheet
  ``b_bar = delta * b(theta_bar)``; induced ``b(theta + theta_bar)``. ``theta`` is the angle
  *away from* the preferred one, as in the paper; the geometry derivation's angle is the
  total one.
* Closed forms use the order ``n`` of the Weierstrass data as a symbol; they are checked
  against the explicit computation for each order in :data:`ORDERS`.
"""

from __future__ import annotations

import functools

import sympy as sp

from . import dimensions as dim
from . import geometry as geo
from .phases import Phases
from .record import Derivation, Kernel, identity, is_zero, paper_claim

SECTION = "energy"
ORDERS = (1, 2)

r, R, c, phi, theta, theta_bar = geo.r, geo.R, geo.c, geo.phi, geo.theta, geo.theta_bar
p, q, w = geo.p, geo.q, geo.w
qb = sp.Symbol("qb")  # exp(i theta_bar)
PHASES = Phases({p: phi, q: theta, qb: theta_bar})

r_edge, h, Y = sp.symbols("r_edge h Y", positive=True)
nu, delta = sp.symbols("nu delta", real=True)
n = sp.Symbol("n", positive=True, integer=True)
x, rho_edge = sp.symbols("x rho_edge", positive=True)  # r / R and r_edge / R
kbar = Y / (12 * (1 + nu))


@functools.lru_cache(maxsize=None)
def geometry_record(order: int):
    """The lead's geometry derivation (cached: energy and dynamics both use it)."""
    return geo.derive(order)


def constant_term(expr, phase):
    """Coefficient of phase**0 of a Laurent polynomial in ``phase`` (the angle average)."""
    num, den = sp.fraction(sp.cancel(sp.sympify(expr)))
    den_poly = sp.Poly(den, phase)
    if len(den_poly.terms()) != 1:
        raise ValueError(f"denominator is not a monomial in {phase}: {den}")
    ((shift,), den_coeff), = den_poly.terms()
    coeff = sp.Poly(sp.expand(num), phase).as_dict().get((shift,), 0)
    return sp.cancel(coeff / den_coeff)


def disk_integral(density_r, order_var=r):
    """int_0^r_edge 2 pi r density dr, via x = r/R (density in r, R)."""
    integrand = sp.factor(sp.expand(density_r.subs(order_var, R * x))) * 2 * sp.pi * R**2 * x
    return sp.simplify(sp.integrate(integrand, (x, 0, rho_edge)))


def family_phase(order: int):
    """Phase-form pieces of the family at total angle with phase ``Q``: tangent, b, N."""
    integrand, primitive, g = geo.weierstrass(order)
    on_disk = {w: r * p}
    second = integrand.diff(w).subs(on_disk)
    g_disk = g.subs(on_disk)
    g_abs2 = sp.cancel(g_disk * PHASES.conj(g_disk))
    normal = sp.Matrix([2 * PHASES.re(g_disk), 2 * PHASES.im(g_disk), g_abs2 - 1]) / (1 + g_abs2)
    normal = normal.applyfunc(sp.cancel)

    def second_form(Q):
        """b in reference-Cartesian coordinates (u, v) with w = u + i v, at phase Q."""
        b_uu = sp.cancel(sp.Matrix([PHASES.re(Q * s) for s in second]).dot(normal))
        b_uv = sp.cancel(sp.Matrix([PHASES.re(sp.I * Q * s) for s in second]).dot(normal))
        return sp.Matrix([[b_uu, b_uv], [b_uv, -b_uu]])

    def tangents(Q):
        """d/du and d/dv of X at phase Q (dw/du = 1, dw/dv = i)."""
        f = integrand.subs(on_disk)
        return (sp.Matrix([PHASES.re(Q * s) for s in f]),
                sp.Matrix([PHASES.re(sp.I * Q * s) for s in f]))

    return second_form, tangents, normal


def lam2(order):
    return (c * (1 + (r / R) ** (2 * order))) ** 2


def gaussian_curvature(order):
    """K from the geometry derivation (theta-independent)."""
    return geometry_record(order).expressions["gaussian_curvature"]


def total_curvature_closed():
    """int (-K) dA over r <= r_edge for order n: the area of the Gauss-map image."""
    s = rho_edge ** (2 * n)
    return 4 * sp.pi * n * s / (1 + s)


def stiffness_closed():
    """k in E_b = const + k (1 - cos theta)."""
    return 2 * delta * h**3 * kbar * total_curvature_closed()


def plate_form(L, metric_inv, nu_=nu):
    """A^{abcd} L_ab L_cd, the isotropic plane-stress tensor on the metric (2x2 matrices)."""
    tr = (metric_inv * L).trace()
    tr2 = (metric_inv * L * metric_inv * L).trace()
    return Y / (1 + nu_) * (nu_ / (1 - nu_) * tr**2 + tr2)


def bending_density(L, metric_inv, nu_=nu):
    """(h^3/24) A(L, L): the ESK bending density."""
    return h**3 / 24 * plate_form(L, metric_inv, nu_)


def _per_order(order: int, claims: list):
    """Explicit computation for one order: stretching, bending, integral of -K."""
    tag = f"n{order}"
    second_form, tangents, _normal = family_phase(order)
    total = q * qb
    # Stretching: the metric at the induced angle equals the reference one.
    xu, xv = tangents(total)
    xu0, xv0 = tangents(qb)
    metric = sp.Matrix([[xu.dot(xu), xu.dot(xv)], [xv.dot(xu), xv.dot(xv)]]).applyfunc(sp.cancel)
    metric0 = sp.Matrix([[xu0.dot(xu0), xu0.dot(xv0)], [xv0.dot(xu0), xv0.dot(xv0)]]).applyfunc(
        sp.cancel)
    claims.append(identity(
        f"energy.{tag}.stretching_zero", SECTION,
        "the induced metric along the Bonnet motion equals the reference metric "
        "(g(theta + theta_bar) - g_bar = 0), so the stretching energy is zero",
        (metric - metric0).applyfunc(sp.cancel), sp.zeros(2, 2)))
    claims.append(identity(
        f"energy.{tag}.reference_metric", SECTION,
        "reference metric in (u, v): g_bar = lambda^2 delta_ab, lambda^2 = c^2 (1 + (r/R)^(2n))^2",
        metric0, lam2(order) * sp.eye(2)))

    # Cross-check our phase-form b against the geometry derivation's (trig form).
    b_geo = geometry_record(order).expressions["second_fundamental_form_reference"]
    b_here = second_form(q).applyfunc(geo.PHASES.to_trig)
    claims.append(identity(
        f"energy.{tag}.second_form_crosscheck", SECTION,
        "the phase-form b_ab used here equals the geometry derivation's b_ab (u, v coords)",
        b_here, b_geo))

    # Bending density with b_bar = delta b(theta_bar), induced b(theta + theta_bar).
    L = second_form(total) - delta * second_form(qb)
    ginv = sp.eye(2) / lam2(order)
    density = sp.cancel(bending_density(L, ginv))
    K = gaussian_curvature(order)
    expected_density = h**3 * kbar * (-K) * ((1 - delta) ** 2 + delta * (2 - q - 1 / q))
    claims.append(identity(
        f"energy.{tag}.bending_density", SECTION,
        "bending density = h^3 kbar (-K) [(1 - delta)^2 + 2 delta (1 - cos theta)] pointwise "
        "(b and b_bar traceless, tr(b(a) b(b)) = 2 (-K) lambda^4 cos(a - b)); it does not "
        "depend on phi or theta_bar",
        density, expected_density))
    claims.append(identity(
        f"energy.{tag}.bulk_term_drops", SECTION,
        "tr_g(b - b_bar) = 0: the nu/(1 - nu) (trace)^2 term of A does not contribute",
        sp.cancel((ginv * L).trace()), 0))

    # Integral of -K over the disk, explicit for this order, against the closed form.
    total_K = disk_integral(-K * lam2(order))
    claims.append(identity(
        f"energy.{tag}.total_curvature", SECTION,
        "int_{r <= r_edge} (-K) dA = 4 pi n s / (1 + s), s = (r_edge/R)^(2n) (area of the "
        "Gauss-map image: a polar cap covered n times)",
        total_K, total_curvature_closed().subs(n, order)))

    # Energy as a function of theta: phi-average then r-integral of the density.
    avg = constant_term(density, p)
    energy = disk_integral(avg * lam2(order))
    k_n = stiffness_closed().subs(n, order)
    const = h**3 * kbar * (1 - delta) ** 2 * total_curvature_closed().subs(n, order)
    energy_trig = PHASES.to_trig(energy)
    claims.append(identity(
        f"energy.{tag}.bending_energy", SECTION,
        "E_b(theta) = h^3 kbar (1 - delta)^2 int(-K)dA + k (1 - cos theta), "
        "k = 2 delta h^3 kbar int(-K) dA; independent of theta_bar",
        energy_trig, const + k_n * (1 - sp.cos(theta))))
    return energy_trig


def derive() -> Derivation:
    d = Derivation(name="energy", title="Bending energy of the aged plate along the Bonnet motion")
    claims = d.claims
    energies = {order: _per_order(order, claims) for order in ORDERS}

    total_K = total_curvature_closed()
    k = stiffness_closed()
    e1 = energies[1]
    e1_closed = (h**3 * kbar * (1 - delta) ** 2 * total_K + k * (1 - sp.cos(theta))).subs(n, 1)
    total_K_1 = total_K.subs(n, 1)

    # Aging.
    claims.append(identity(
        "energy.aging.linear", SECTION,
        "the stiffness is linear in the aging: k(delta) = delta k(1); zero for the "
        "non-Euclidean plate (delta = 0)",
        k, delta * k.subs(delta, 1)))
    claims.append(paper_claim(
        "energy.aging.renormalization", SECTION,
        "aging renormalizes kbar -> delta kbar (paper, aging paragraph): the stiffness relative "
        "to the shell's, k(delta) / k(1), equals delta",
        delta, sp.cancel(k / k.subs(delta, 1)),
        paper_text="kbar -> delta kbar"))

    # The paper's Eq. (2).
    paper_eb = h**3 * kbar / 3 * total_K_1 * (1 - sp.cos(theta))
    derived_eb = sp.expand(e1_closed - e1_closed.subs(theta, 0))
    claims.append(paper_claim(
        "energy.bending_prefactor", SECTION,
        "theta-dependent bending energy of the aged plate, n = 1: Eq. (2) vs derived "
        "(rho_edge = r_edge/R)",
        paper_eb, derived_eb, expect="differs",
        because="derived E_b - E_b(0) = 2 delta h^3 kbar [int(-K)dA] (1 - cos theta): 6 delta "
        "times Eq. (2) (a factor 6 for the shell, delta = 1). Convention here: h the full "
        "thickness, z in [-h/2, h/2], ESK density (h^3/24) A(b - b_bar, b - b_bar), "
        "A = Y/(1+nu)[nu/(1-nu) g g + g g]. No thickness convention removes it: with h the "
        "half-thickness (z in [-h, h]) the derived prefactor becomes 16 delta h^3 kbar; Eq. "
        "(2) would need a density (h^3/144) A(L, L), i.e. one sixth of ESK's. The constant "
        "h^3 kbar (1 - delta)^2 int(-K)dA is theta-independent and dropped",
        paper_text="E_b = (h^3 kbar / 3) [int dA (-K)] (1 - cos theta)"))
    claims.append(paper_claim(
        "energy.eom_stiffness", SECTION,
        "the stiffness in the equation of motion, Eq. (3), h^3 kbar sin(theta), vs the derived "
        "k sin(theta)",
        h**3 * kbar, k.subs(n, 1), expect="differs",
        because="Eq. (3) uses h^3 kbar, which is neither Eq. (2)'s (h^3 kbar/3) int(-K)dA nor "
        "the derived 2 delta h^3 kbar int(-K)dA (factor 2 delta int(-K)dA = 8 pi delta s/(1+s), "
        "s = (r_edge/R)^2); the paper's f0 = sqrt(h^3 kbar / I)/(2 pi) inherits it",
        paper_text="I theta'' + 2 beta theta' + h^3 kbar sin(theta) = 0"))
    claims.append(paper_claim(
        "energy.kbar", SECTION,
        "saddle-splay rigidity per h^3: the ESK density of a saddle L = diag(kappa, -kappa) "
        "(orthonormal frame) is h^3 kbar kappa^2 = h^3 kbar (-det L) with kbar = Y/(12(1+nu))",
        Y / (12 * (1 + nu)) * h**3 * x**2,
        bending_density(sp.diag(x, -x), sp.eye(2)),
        paper_text="kbar = Y / [12 (1 + nu)]"))

    # Dimensions of derived formulas and of the paper's printed relations.
    for key, name, expr, expected in (
        ("total_curvature", "int(-K) dA", total_K_1, dim.DIMENSIONLESS),
        ("stiffness", "k (stiffness)", k, dim.ENERGY),
        ("bending_energy", "E_b(theta)", e1_closed, dim.ENERGY),
        ("kbar", "kbar", kbar, dim.PRESSURE),
        ("bending_density", "bending density (per reference area)", bending_density(
            sp.diag(1 / R, -1 / R), sp.eye(2)), dim.ENERGY / dim.length**2),
    ):
        claims.append(dim.check(f"energy.dimension.{key}", SECTION, name, expr, expected))
    claims.append(dim.paper_dimension_claim(
        "energy.dimension.paper_eq2", SECTION, "Eq. (2) is an energy",
        dim.ENERGY, paper_eb, paper_text="[h^3 kbar/3 int(-K) dA (1 - cos theta)] = J"))
    claims.append(dim.paper_dimension_claim(
        "energy.dimension.paper_eq3_stiffness", SECTION,
        "the restoring term h^3 kbar sin(theta) of Eq. (3) is an energy (torque per radian)",
        dim.ENERGY, h**3 * kbar * sp.sin(theta), paper_text="[h^3 kbar] = J"))

    theta_s = theta
    d.expressions.update(
        total_curvature=total_K,
        stiffness=k,
        bending_energy_n1=e1,
        bending_energy_constant=h**3 * kbar * (1 - delta) ** 2 * total_K,
        kbar=kbar,
    )
    k_sym = sp.Symbol("k", positive=True)
    to_phys = {rho_edge: r_edge / R}
    d.kernels += [
        Kernel("total_curvature", (r_edge, R, n), (total_K.subs(to_phys),),
               "int (-K) dA over the plate r <= r_edge, Weierstrass order n (dimensionless).",
               ("total_curvature",)),
        Kernel("stiffness", (r_edge, R, h, Y, nu, delta, n), (k.subs(to_phys),),
               "k = 2 delta h^3 Y/(12(1+nu)) int(-K)dA [J]: E_b = const + k (1 - cos theta).",
               ("k",)),
        Kernel("elastic_energy", (theta_s, k_sym), (2 * k_sym * sp.sin(theta_s / 2) ** 2,),
               "theta-dependent elastic energy k (1 - cos theta) = 2 k sin(theta/2)^2 [J].",
               ("energy",)),
    ]
    return d
