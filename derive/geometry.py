"""Geometry of the Enneper associate family and of its constrained Bonnet motion.

Paper: "Bonnet isometry of the Enneper minimal surface" and "Removing rigid-body motions"
(Materials and Methods), Eq. (1), and the metric, normal and curvature statements.

Conventions (stated once, used everywhere):

* The flat reference disk has polar coordinates ``(r, phi)`` and complex coordinate
  ``w = r exp(i phi)``. Angles enter only through the phases ``p = exp(i phi)`` and
  ``q = exp(i theta)`` (see :mod:`phases`), so every identity is decided exactly.
* Weierstrass–Enneper data of order ``n``: ``f = 2 c``, ``g = (w / R)**n``; with
  ``Phi(w) = int_0^w (f (1 - g^2) / 2, i f (1 + g^2) / 2, f g) dw`` the associate family is
  ``X(theta) = Re(exp(i theta) Phi) = cos(theta) X_0 + sin(theta) X_C`` with
  ``X_0 = Re Phi`` and ``X_C = X(pi/2) = Re(i Phi)``, the paper's definition. ``theta``
  here is the total Bonnet angle; the paper's ``theta + theta_bar``.
* The constrained motion composes ``X(theta)`` with a rotation ``R_z(alpha(theta))`` about
  the lab z axis, ``alpha`` solved from "the radial tangent at the origin stays constant".
* ``principal_direction_angle`` is the angle of the maximum principal direction measured
  in the reference disk from its ``phi = 0`` axis (the coordinates are conformal, so this is
  also the angle on the surface from the image of that axis), in ``[-pi/2, pi/2]`` (mod pi).
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from .phases import Phases
from .record import Derivation, Kernel, identity, paper_claim

r, R, c = sp.symbols("r R c", positive=True)
phi, theta, theta_bar = sp.symbols("phi theta theta_bar", real=True)
p, q, w = sp.symbols("p q w")
PHASES = Phases({p: phi, q: theta})
ARGS = (r, phi, theta, c, R)
SECTION = "geometry"


def weierstrass(order: int):
    """The Weierstrass–Enneper integrand and its primitive, as functions of w."""
    f, g = 2 * c, (w / R) ** order
    integrand = sp.Matrix([f * (1 - g**2) / 2, sp.I * f * (1 + g**2) / 2, f * g])
    primitive = integrand.applyfunc(lambda e: sp.integrate(e, (w, 0, w)))
    return integrand, primitive, g


def rotation_z(cos_a, sin_a):
    return sp.Matrix([[cos_a, -sin_a, 0], [sin_a, cos_a, 0], [0, 0, 1]])


def axis_rotation(axis, angle):
    """Rodrigues' rotation by ``angle`` about the unit vector ``axis``."""
    cross = sp.Matrix([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return (sp.cos(angle) * sp.eye(3) + sp.sin(angle) * cross
            + (1 - sp.cos(angle)) * axis * axis.T)


def _d_phi(m):
    """d/dphi of a phase expression: d/dphi = i p d/dp."""
    return (m.diff(p) * sp.I * p).applyfunc(sp.cancel)


def _vec_re(m):
    return m.applyfunc(PHASES.re)


def _trig(m):
    return m.applyfunc(PHASES.to_trig)


def _unit(v):
    norm2 = sp.factor(v.dot(v))
    return (v / sp.sqrt(norm2)).applyfunc(sp.factor), norm2


def paper_family():
    """The paper's printed x, y, z of the Enneper associate family (Methods)."""
    return sp.Matrix(
        [
            c * (r * sp.cos(theta + phi) - r**3 / (3 * R**2) * sp.cos(theta + 3 * phi)),
            -c * (r * sp.sin(theta + phi) + r**3 / (3 * R**2) * sp.sin(theta + 3 * phi)),
            c * r**2 / R * sp.cos(theta + 2 * phi),
        ]
    )


def solve_rigid_rotation(radial_tangent_at_origin):
    """alpha(theta) from d/dtheta [R_z(alpha) dX/dr|_{r=0}] = 0 with alpha(0) = 0."""
    alpha = sp.Function("alpha")
    t0 = radial_tangent_at_origin
    rotated = rotation_z(sp.cos(alpha(theta)), sp.sin(alpha(theta))) * t0
    rate = rotated.diff(theta)
    slope = sp.Symbol("alpha_prime")
    equations = [sp.simplify(e.subs(alpha(theta).diff(theta), slope)) for e in rate[:2]]
    (solution,) = sp.solve(equations, [slope], dict=True)
    ode = sp.Eq(alpha(theta).diff(theta), solution[slope])
    return sp.dsolve(ode, alpha(theta), ics={alpha(0): 0}).rhs, rotated


def _bonnet_isometry(order, claims, integrand, primitive):
    """Methods, "Bonnet isometry": the family X(theta) = cos X_0 + sin X_C, its tangents and
    its metric (theta-independent: an isometry)."""
    on_disk = {w: r * p}
    dphi_r = p  # dw/dr
    dphi_phi = sp.I * r * p  # dw/dphi
    # The associate family and its defining decomposition.
    family = _vec_re(q * primitive.subs(on_disk))
    x0 = _vec_re(primitive.subs(on_disk))
    xc = _vec_re(sp.I * primitive.subs(on_disk))
    claims.append(
        identity(
            f"n{order}.family.decomposition",
            SECTION,
            "X(theta) = cos(theta) X_0 + sin(theta) X_C with X_C = X(pi/2)",
            family,
            (PHASES.cos(q) * x0 + PHASES.sin(q) * xc).applyfunc(sp.cancel),
        )
    )

    # Tangents and the metric.
    x_r = _vec_re(q * integrand.subs(on_disk) * dphi_r)
    x_phi = _vec_re(q * integrand.subs(on_disk) * dphi_phi)
    claims.append(
        identity(
            f"n{order}.tangents",
            SECTION,
            "tangents from the holomorphic integrand equal d/dr and d/dphi of X",
            sp.Matrix.hstack(x_r, x_phi),
            sp.Matrix.hstack(family.diff(r), _d_phi(family)),
        )
    )
    metric = sp.Matrix(2, 2, lambda i, j: sp.factor(sp.expand((x_r, x_phi)[i].dot((x_r, x_phi)[j]))))
    conformal = (c * (1 + (r / R) ** (2 * order))) ** 2
    claims.append(
        identity(
            f"n{order}.metric.isometry",
            SECTION,
            "the metric does not depend on the Bonnet angle (d g_ij / d theta = 0)",
            metric.diff(q).applyfunc(sp.cancel),
            sp.zeros(2, 2),
        )
    )
    claims.append(
        identity(
            f"n{order}.metric.conformal",
            SECTION,
            "g = c^2 (1 + (r/R)^(2n))^2 (dr^2 + r^2 dphi^2)",
            metric,
            sp.diag(conformal, conformal * r**2),
        )
    )
    areal = sp.factor(sp.sqrt(metric.det()) / r)
    claims.append(
        identity(
            f"n{order}.areal_shrinking",
            SECTION,
            "areal shrinking Omega = sqrt(det g) / r = c^2 (1 + (r/R)^(2n))^2",
            areal,
            conformal,
        )
    )

    return dict(on_disk=on_disk, dphi_r=dphi_r, dphi_phi=dphi_phi, family=family, x0=x0,
                xc=xc, x_r=x_r, x_phi=x_phi, metric=metric, conformal=conformal, areal=areal)


def _unit_normal(order, claims, g, f):
    """The unit normal: the inverse stereographic image of the Gauss map g."""
    x_r, x_phi, on_disk = f["x_r"], f["x_phi"], f["on_disk"]
    # Unit normal and the Gauss map.
    normal, cross2 = _unit(x_r.cross(x_phi).applyfunc(sp.cancel))
    g_disk = g.subs(on_disk)
    g_abs2 = sp.cancel(g_disk * PHASES.conj(g_disk))
    gauss_map = sp.Matrix(
        [2 * PHASES.re(g_disk), 2 * PHASES.im(g_disk), g_abs2 - 1]
    ) / (1 + g_abs2)
    claims.append(
        identity(
            f"n{order}.normal.gauss_map",
            SECTION,
            "N = X_r x X_phi / |X_r x X_phi| is the inverse stereographic image of g, "
            "the same for every Bonnet angle",
            normal,
            gauss_map.applyfunc(sp.cancel),
        )
    )

    return normal, g_disk


def _rigid_motion(order, claims, f, normal):
    """Methods, "Removing rigid-body motions": the rotation R_z(alpha) that keeps the radial
    tangent at the mount fixed, alpha solved from that condition."""
    x_r, family = f["x_r"], f["family"]
    # The constrained motion: alpha solved, not chosen.
    tangent0 = x_r.subs(r, 0).applyfunc(PHASES.to_trig)
    alpha, rotated_tangent = solve_rigid_rotation(tangent0)
    claims.append(
        identity(
            f"n{order}.rigid.alpha",
            SECTION,
            "the rotation keeping the radial tangent at the origin fixed is alpha(theta) = theta",
            alpha,
            theta,
        )
    )
    rot = rotation_z(PHASES.cos(q), PHASES.sin(q))  # R_z(alpha) with alpha = theta
    rigid = (rot * family).applyfunc(sp.cancel)
    rigid_normal = (rot * normal).applyfunc(sp.cancel)
    rigid_x_r = (rot * x_r).applyfunc(sp.cancel)
    claims.append(
        identity(
            f"n{order}.rigid.tangent_fixed",
            SECTION,
            "after R_z(theta) the radial tangent at the origin does not depend on theta",
            rigid_x_r.subs(r, 0).diff(q).applyfunc(sp.cancel),
            sp.zeros(3, 1),
        )
    )

    return dict(tangent0=tangent0, alpha=alpha, rotated_tangent=rotated_tangent, rot=rot,
                rigid=rigid, rigid_normal=rigid_normal, rigid_x_r=rigid_x_r)


def _curvatures(order, claims, integrand, f, normal, m):
    """The second fundamental form and the curvatures: H = 0 (minimal), K < 0."""
    on_disk, dphi_r, dphi_phi = f["on_disk"], f["dphi_r"], f["dphi_phi"]
    family, metric, conformal = f["family"], f["metric"], f["conformal"]
    rot, rigid_normal = m["rot"], m["rigid_normal"]
    # Second fundamental form: polar (the paper's coordinates) and reference-Cartesian.
    second = integrand.diff(w).subs(on_disk)
    x_rr = _vec_re(q * second * dphi_r**2)
    x_rphi = _vec_re(q * (second * dphi_r * dphi_phi + integrand.subs(on_disk) * sp.I * p))
    x_phiphi = _vec_re(q * (second * dphi_phi**2 + integrand.subs(on_disk) * dphi_phi * sp.I))
    claims.append(
        identity(
            f"n{order}.second_derivatives",
            SECTION,
            "second derivatives from the integrand equal those of X",
            sp.Matrix.hstack(x_rr, x_rphi, x_phiphi),
            sp.Matrix.hstack(family.diff(r, 2), _d_phi(family.diff(r)), _d_phi(_d_phi(family))),
        )
    )
    b_polar = sp.Matrix(
        [[x_rr.dot(normal), x_rphi.dot(normal)], [x_rphi.dot(normal), x_phiphi.dot(normal)]]
    ).applyfunc(sp.factor)
    b_uu = sp.factor(_vec_re(q * second).dot(normal))
    b_uv = sp.factor(_vec_re(sp.I * q * second).dot(normal))
    b_vv = sp.factor(_vec_re(-q * second).dot(normal))
    b_rigid = sp.factor(((rot * x_rr).applyfunc(sp.cancel)).dot(rigid_normal))
    claims.append(
        identity(
            f"n{order}.second_form.rigid_invariant",
            SECTION,
            "b_rr is unchanged by the rigid rotation (X_ij and N rotate together)",
            b_rigid,
            b_polar[0, 0],
        )
    )
    lam2 = conformal
    mean = sp.factor((b_uu + b_vv) / (2 * lam2))
    gauss = sp.factor((b_uu * b_vv - b_uv**2) / lam2**2)
    gauss_polar = sp.factor(b_polar.det() / metric.det())
    claims.append(
        identity(f"n{order}.H", SECTION, "H = 0 (minimal surface)", mean, 0)
    )
    claims.append(
        identity(
            f"n{order}.K.coordinates",
            SECTION,
            "K = det b / det g agrees in polar and reference-Cartesian coordinates",
            gauss_polar,
            gauss,
        )
    )
    k_closed = -4 * order**2 * r ** (2 * order - 2) / (
        c**2 * R ** (2 * order) * (1 + (r / R) ** (2 * order)) ** 4
    )
    claims.append(
        identity(
            f"n{order}.K.closed",
            SECTION,
            "K = -4 n^2 r^(2n-2) / (c^2 R^(2n) (1 + (r/R)^(2n))^4), independent of theta",
            gauss,
            k_closed,
        )
    )
    kappa = sp.factor(sp.sqrt(sp.factor(b_uu**2 + b_uv**2)) / lam2)
    kappa_closed = 2 * order * r ** (order - 1) / (c * R**order * (1 + (r / R) ** (2 * order)) ** 2)
    claims.append(
        identity(
            f"n{order}.principal",
            SECTION,
            "principal curvatures c_+- = +-sqrt(-K) = +-2 n r^(n-1) / (c R^n (1 + (r/R)^(2n))^2)",
            sp.Matrix([kappa**2, kappa]),
            sp.Matrix([-gauss, kappa_closed]),
        )
    )

    return dict(b_polar=b_polar, b_uu=b_uu, b_uv=b_uv, b_vv=b_vv, mean=mean, gauss=gauss,
                k_closed=k_closed, kappa_closed=kappa_closed)


def _kernels(d, g_disk, f, normal, m, k):
    """The expressions the runtime needs, as kernels over (r, phi, theta, c, R)."""
    family, metric, conformal, x_phi = f["family"], f["metric"], f["conformal"], f["x_phi"]
    rigid, rigid_normal, rigid_x_r, rot, alpha = (m[key] for key in (
        "rigid", "rigid_normal", "rigid_x_r", "rot", "alpha"))
    b_polar, b_uu, b_uv, b_vv, mean = (k[key] for key in ("b_polar", "b_uu", "b_uv", "b_vv",
                                                          "mean"))
    k_closed, kappa_closed = k["k_closed"], k["kappa_closed"]
    trig = PHASES.to_trig
    d.expressions.update(
        surface_bare=_trig(family),
        surface_rigid=_trig(rigid),
        surface_rigid_phases=rigid,
        unit_normal_bare=_trig(normal),
        unit_normal_rigid=_trig(rigid_normal),
        metric=metric,
        second_fundamental_form=b_polar.applyfunc(trig),
        second_fundamental_form_reference=sp.Matrix([[trig(b_uu), trig(b_uv)],
                                                     [trig(b_uv), trig(b_vv)]]),
        gaussian_curvature=k_closed,
        mean_curvature=mean,
        principal_curvature=kappa_closed,
        conformal_factor=conformal,
        gauss_map=g_disk,
        bonnet_velocity_rigid=_trig(rigid.diff(q) * sp.I * q),
        tangents_rigid=_trig(sp.Matrix.vstack(rigid_x_r, (rot * x_phi).applyfunc(sp.cancel))),
        rigid_rotation=alpha,
    )
    e = d.expressions

    def kernel(name, outs, doc, names=()):
        d.kernels.append(Kernel(name, ARGS, tuple(outs), doc, tuple(names), array=True,
                                shared=(c, R)))

    xyz = ("x", "y", "z")
    kernel("surface_bare", e["surface_bare"], "X(theta) of the bare associate family.", xyz)
    kernel("surface_rigid", e["surface_rigid"],
           "R_z(theta) X(theta): the constrained motion (radial tangent at the origin fixed).", xyz)
    kernel("unit_normal_bare", e["unit_normal_bare"], "Unit normal of the bare family.", xyz)
    kernel("unit_normal_rigid", e["unit_normal_rigid"], "Unit normal of the constrained motion.", xyz)
    kernel("bonnet_velocity_rigid", e["bonnet_velocity_rigid"],
           "dX/dtheta of the constrained motion (the Bonnet tangent field).", xyz)
    kernel("tangents_rigid", e["tangents_rigid"],
           "X_r and X_phi of the constrained motion.",
           ("x_r", "y_r", "z_r", "x_phi", "y_phi", "z_phi"))
    # Kernels use the scale-free closed forms proven equal above (no R**6 overflow).
    kernel("metric", [conformal, 0, conformal * r**2],
           "g_rr, g_rphi, g_phiphi (independent of theta).", ("g_rr", "g_rphi", "g_phiphi"))
    kernel("second_fundamental_form",
           [e["second_fundamental_form"][0, 0], e["second_fundamental_form"][0, 1],
            e["second_fundamental_form"][1, 1]],
           "b_rr, b_rphi, b_phiphi in the paper's polar coordinates.",
           ("b_rr", "b_rphi", "b_phiphi"))
    # K as -c_+ c_+ (proven above), c_+ kept whole: c^2 alone underflows for tiny c.
    kernel("curvatures", [mean, -sp.UnevaluatedExpr(kappa_closed) ** 2, kappa_closed,
                          -kappa_closed],
           "H, K and the principal curvatures c_+ >= c_-.",
           ("H", "K", "c_plus", "c_minus"))
    ref = e["second_fundamental_form_reference"]
    kernel("principal_direction_angle", [sp.atan2(ref[0, 1], ref[0, 0]) / 2],
           "Angle of the maximum principal direction from the reference phi = 0 axis.",
           ("psi",))


@cache  # other derivations build on it: derive once per process (records are read-only)
def derive(order: int = 1) -> Derivation:
    d = Derivation(
        name=f"geometry_n{order}",
        title=f"Enneper associate family of order n = {order} and its constrained motion",
        # one sincos of phi and of theta per point (or of one exact sum), vectorized array
        # loops on every core
        codegen=dict(unit_phases=("phi", "theta"), array_loops="parallel", contract=True,
                     nonnegative=("r",)),
    )
    claims = d.claims
    integrand, primitive, g = weierstrass(order)
    f = _bonnet_isometry(order, claims, integrand, primitive)
    normal, g_disk = _unit_normal(order, claims, g, f)
    m = _rigid_motion(order, claims, f, normal)
    k = _curvatures(order, claims, integrand, f, normal, m)
    if order == 1:  # the paper's plate
        _paper_claims_n1(claims, f["family"], f["metric"], normal, m["rigid_normal"],
                         m["tangent0"], f["x0"], f["xc"], m["rotated_tangent"], k["gauss"],
                         k["mean"], f["areal"])
    _kernels(d, g_disk, f, normal, m, k)
    return d


def _paper_claims_n1(claims, family, metric, normal, rigid_normal, tangent0, x0, xc,
                     rotated_tangent, gauss, mean, areal):
    trig = PHASES.to_trig
    claims.append(
        paper_claim(
            "geometry.family_xyz", SECTION,
            "x, y, z of the Enneper associate family (Methods)",
            paper_family(), family.applyfunc(trig),
            paper_text="x = c(r cos(theta+phi) - r^3/(3R^2) cos(theta+3phi)), "
            "y = -c(r sin(theta+phi) + r^3/(3R^2) sin(theta+3phi)), "
            "z = c r^2/R cos(theta+2phi)",
        )
    )
    claims.append(
        paper_claim(
            "geometry.conjugate", SECTION,
            "X_C(theta_bar) = -sin(theta_bar) X_0 + cos(theta_bar) X_C is the family at "
            "theta_bar + pi/2, and Bonnet angles add (Methods)",
            paper_family().subs(theta, theta + sp.pi / 2),
            (-sp.sin(theta) * x0 + sp.cos(theta) * xc).applyfunc(trig),
            paper_text="X_C(theta_bar) = -sin(theta_bar) X_0 + cos(theta_bar) X_C",
        )
    )
    claims.append(
        paper_claim(
            "geometry.metric", SECTION, "metric of the Enneper surface (Methods)",
            sp.diag(c**2 * (r**2 / R**2 + 1) ** 2, c**2 * (r**2 / R**2 + 1) ** 2 * r**2),
            metric,
            paper_text="g = c^2 (r^2/R^2 + 1)^2 (dr^2 + r^2 dphi^2)",
        )
    )
    claims.append(
        paper_claim(
            "geometry.areal_shrinking.methods", SECTION,
            "areal shrinking programmed on the flat disk (Methods)",
            (c * (1 + (r / R) ** 2)) ** 2, areal,
            paper_text="Omega(r) = [c (1 + (r/R)^2)]^2",
        )
    )
    claims.append(
        paper_claim(
            "geometry.areal_shrinking.intro", SECTION,
            "areal shrinking as printed in the main text",
            c * (1 + r**2 / R**2) ** 2, areal, expect="differs",
            because="the main text prints c (1 + r^2/R^2)^2; the metric gives c^2 (...)^2, as "
            "the Methods print it: the main text's c stands for c^2 (with c = 0.7 the two "
            "differ by a factor 0.7 at every r)",
            paper_text="Omega(r) = c (1 + r^2/R^2)^2",
        )
    )
    ttheta = theta  # our total angle is the paper's theta + theta_bar
    claims.append(
        paper_claim(
            "geometry.radial_tangent", SECTION,
            "radial tangent at the origin under the bare isometry (Methods); our theta is the "
            "paper's theta + theta_bar",
            sp.Matrix([c * sp.cos(ttheta + phi), -c * sp.sin(ttheta + phi), 0]), tangent0,
            paper_text="d_r X = c (cos[theta+theta_bar+phi] x - sin[theta+theta_bar+phi] y)",
        )
    )
    alpha = sp.Function("alpha")
    a = alpha(theta)
    rate = rotated_tangent.diff(theta)
    claims.append(
        paper_claim(
            "geometry.radial_tangent_rate", SECTION,
            "rate of the rotated radial tangent (Methods), d/dtheta of R_z(alpha) d_r X|_0",
            c * (a.diff(theta) - 1) * sp.Matrix([sp.sin(ttheta - a), sp.cos(ttheta - a), 0]),
            rate.applyfunc(sp.trigsimp), expect="differs",
            because="the paper's bracket drops phi: the derived rate is "
            "c (alpha' - 1)(sin[theta+theta_bar+phi-alpha], cos[theta+theta_bar+phi-alpha], 0); "
            "the two agree on phi = 0, and the conclusion alpha = theta is unaffected",
            paper_text="c (alpha' - 1) theta_dot (sin[theta+theta_bar-alpha] x + "
            "cos[theta+theta_bar-alpha] y)",
        )
    )
    n_center = normal.subs(r, 0).applyfunc(sp.cancel)
    claims.append(
        paper_claim(
            "geometry.rotation_axis", SECTION,
            "Eq. (1) rotates by theta about the unit normal at the centre; the Methods rotate "
            "by alpha = theta about +z. The derived constraint needs R_z(+theta)",
            axis_rotation(n_center, theta), rotation_z(sp.cos(theta), sp.sin(theta)),
            expect="differs",
            because="the paper's own normal at the centre is -z (its N_z = (r^4-R^4)/(r^2+R^2)^2 "
            "is -1 at r = 0), so 'by theta about N(0)' is R_z(-theta), which doubles the "
            "tangent's rotation instead of cancelling it; Eq. (1) holds with the rotation "
            "taken about +z = -N(0), as the Methods state it. The package uses R_z(+theta)",
            paper_text="R(theta, N(0)) with N(0) = -z",
        )
    )
    claims.append(
        paper_claim(
            "geometry.rotated_normal", SECTION,
            "unit normal of the constrained motion (Methods)",
            sp.Matrix([2 * r * R * sp.cos(theta + phi) / (r**2 + R**2),
                       2 * r * R * sp.sin(theta + phi) / (r**2 + R**2),
                       (r**4 - R**4) / (r**2 + R**2) ** 2]),
            rigid_normal.applyfunc(trig),
            paper_text="N = 2rR cos(theta+phi)/(r^2+R^2) x + 2rR sin(theta+phi)/(r^2+R^2) y "
            "+ (r^4-R^4)/(r^2+R^2)^2 z",
        )
    )
    claims.append(
        paper_claim(
            "geometry.H_zero", SECTION, "mean curvature H = (c_+ + c_-)/2 = 0", 0, mean,
            paper_text="H = 0",
        )
    )
    claims.append(
        paper_claim(
            "geometry.K_negative", SECTION,
            "K = c_+ c_- < 0 everywhere (the derived K is minus a square over a positive)",
            -1, sp.sign(gauss),
            paper_text="K < 0",
        )
    )
