"""What the overhead camera sees: the orientation angle of the plate's silhouette.

Paper: "the orientation angle measured in our experiments is twice the Bonnet angle";
Methods: the orientation is that of the major axis of the ellipse with the same second
moments as the binarized top-view image.

Derivation. Write the top view of the constrained motion as zeta = x + i y. Through a
pinhole camera at height H above the mount a point appears at zeta' = s zeta with
s = H / (H - z) = 1 + eps z + O(eps^2), eps = 1/H. The silhouette's complex second moment
is M2 = int (zeta' - centroid)^2 |det d(x', y')/d(r, phi)| dr dphi, and the orientation is
arg(M2) / 2. The phi-integral of a phase expression is 2 pi times its p^0 coefficient, so
M2 is exact order by order in eps.
"""

from __future__ import annotations

import sympy as sp

from . import geometry
from .geometry import PHASES, R, c, p, q, r
from .record import Derivation, identity, paper_claim

SECTION = "observables"
eps, r_edge = sp.symbols("epsilon r_edge", positive=True)


def phi_average(expr):
    """(1 / 2 pi) int_0^{2 pi} dphi of a Laurent polynomial in p: its p^0 coefficient."""
    expr = sp.expand(sp.cancel(expr) * p**40)  # shift all powers of p to be non-negative
    return sp.cancel(sp.Poly(expr, p).coeff_monomial(p**40))


def _d_phi(e):
    return sp.cancel(sp.diff(e, p) * sp.I * p)


def derive() -> Derivation:
    d = Derivation("observables", "The overhead camera's orientation angle")
    surface = geometry.derive(1)
    rigid = surface.expressions["surface_rigid_phases"]
    x, y, z = rigid
    jac = sp.Matrix([[sp.diff(x, r), _d_phi(x)], [sp.diff(y, r), _d_phi(y)]])
    det0 = sp.factor(sp.expand(jac.det()))
    claims = d.claims
    claims.append(identity(
        "observables.top_view_jacobian", SECTION,
        "the orthographic top view has det d(x, y)/d(r, phi) = -c^2 r (1 - r^4/R^4): "
        "it reverses orientation and does not fold for r < R, whatever theta",
        det0, -c**2 * r * (1 - r**4 / R**4)))
    zeta = sp.expand(x + sp.I * y)
    # Zeroth order: the second moment vanishes (the outline has four-fold symmetry).
    m2_ortho = phi_average(zeta**2 * -det0)
    claims.append(identity(
        "observables.orthographic_isotropic", SECTION,
        "seen orthographically from above, the silhouette's second moments are isotropic "
        "(M2 = 0 at every r and theta): the orientation angle is undefined without "
        "perspective", m2_ortho, 0))
    # First order in eps = 1/H: zeta' = (1 + eps z) zeta.
    a = sp.Matrix([[sp.diff(z * x, r), _d_phi(z * x)], [sp.diff(z * y, r), _d_phi(z * y)]])
    ddet = sp.expand(jac[1, 1] * a[0, 0] - jac[0, 1] * a[1, 0] - jac[1, 0] * a[0, 1]
                     + jac[0, 0] * a[1, 1])
    centroid = phi_average(z * zeta * -det0)
    claims.append(identity(
        "observables.centroid", SECTION,
        "the silhouette's centroid stays on the mount to first order in 1/H",
        centroid, 0))
    # |det J'| = -(det J + eps ddet) while det J < 0.
    m2_first = phi_average(2 * z * zeta**2 * -det0 + zeta**2 * -ddet)
    m2 = sp.factor(sp.integrate(sp.expand(m2_first), (r, 0, r_edge)))
    phase_power = sp.Poly(sp.expand(m2 * q**10), q).monoms()
    (k,) = {m[0] - 10 for m in phase_power}
    rate = sp.Rational(k, 2)
    coefficient = sp.cancel(m2 / q**k)
    s = sp.Symbol("s", positive=True)
    profile = sp.Poly(sp.cancel(coefficient.subs(r_edge, s * R) * 54 * R / (c**5 * s**6 * R**6)), s)
    claims.append(identity(
        "observables.first_order_moment", SECTION,
        "through a pinhole at height H, M2 = 2 pi eps C(r_edge) exp(i theta) + O(eps^2) with "
        "C = c^5 r_edge^6 (27 - 9 s^2 - 15 s^4 + 7 s^6) / (54 R), s = r_edge/R, positive for "
        "0 < s < 1 (no root there, by Sturm): the major axis turns at half the Bonnet angle",
        sp.Matrix([k, profile.count_roots(0, 1), sp.sign(profile.eval(0))]),
        sp.Matrix([1, 0, 1])))
    claims.append(paper_claim(
        "observables.orientation_vs_bonnet", SECTION,
        "d(orientation angle)/d(Bonnet angle) for the constrained motion seen from above",
        2, rate, expect="differs",
        because="the derived silhouette axis turns at theta/2 (factor 1/4 from the paper's "
        "statement): 'twice' holds the other way round, the Bonnet angle is twice the "
        "orientation angle. The same 1/2 appears in the principal directions "
        "(psi = (pi - theta)/2 in the material frame). The orientation is defined only "
        "through the camera's perspective, at O(plate size / camera height). The pipeline "
        "of the experiment shows the same: frames rendered through this pinhole and tracked "
        "by thresholding and regionprops turn at 1/2 per radian of Bonnet angle "
        "(`enneper-sym render | track`, tests/test_footage.py), not at 2",
        paper_text="orientation angle = 2 x Bonnet angle"))
    d.expressions["silhouette_second_moment_first_order"] = m2
    return d

