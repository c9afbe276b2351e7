"""Magnetic drive: point-dipole energy and generalized torque on the Bonnet angle.

Paper: "magnetic driving" (main text) and Materials and Methods ("a cylindrical neodymium
magnet ... superglued to a point on the edge of the sheet, while a larger cylindrical
neodymium magnet ... clamped on the overhead stirrer ... positioned 4 - 7 cm away from the
edge ... at the same height as the surface's center"). The SI's Sec. 4 is not public; this
module derives the drive itself.

Placement conventions (stated once, used by every kernel here and in :mod:`mathieu`):

* ``theta`` is the Bonnet angle away from the preferred one, ``theta_bar`` the preferred
  angle; the plate's shape is the constrained motion ``X_rigid(r, phi; theta_bar + theta)``
  of :mod:`geometry` (order n = 1), the mount at the origin, lab ``z`` along the normal at
  the mount.
* Sheet magnet: a point dipole of moment ``m1`` (A m^2) at the material point
  ``(r_m, phi_m)`` of the reference disk, carried by the constrained motion:
  ``P(theta) = X_rigid(r_m, phi_m; theta_bar + theta)``. Its moment is glued to the
  material, ``m1 * n(theta)`` with ``n`` the local unit normal ``N_rigid`` (default,
  ``moment="normal"``) or the unit radial material tangent
  ``d_r X_rigid / |d_r X_rigid|`` (``moment="radial"``).
* Rotor magnet: a point dipole of moment ``m2`` whose centre ``S`` sits at the height of
  the sheet's centre (z = 0) on the horizontal line from the mount through the sheet
  magnet's rest position ``P(0)``, at horizontal distance ``d`` beyond it:
  ``S = (rho_m + d) e_h`` with ``rho_m = |P(0)_xy|`` and ``e_h = P(0)_xy / rho_m``. (The
  paper's magnet is on the edge, so ``d`` is "the distance from the edge".)
* The rotor's moment turns at frequency ``f`` in the plane spanned by two orthonormal
  vectors ``a`` and ``b``, given by their components in the frame
  ``(e_h, e_t = z x e_h, z)``: ``m2(t) = m2 (cos(2 pi f t) a + sin(2 pi f t) b)``. The
  paper's horizontal stirrer with its moment turning in the vertical plane through the
  sheet's centre and the rotor is ``a = e_h, b = z`` (the runtime's default).
* ``U = mu0 / (4 pi |s|^3) [m1 . m2 - 3 (m1 . s_hat)(m2 . s_hat)]`` with ``s = S - P``;
  the generalized torque on the Bonnet angle is ``Q = -dU/dtheta`` (N m per radian).
"""

from __future__ import annotations

from functools import cache

import mpmath
import sympy as sp

from . import geometry
from .record import Claim, Derivation, IdentityFailed, Kernel, Pack, identity, is_zero

SECTION = "magnet"

theta = sp.Symbol("theta", real=True)  # Bonnet angle away from the preferred one
theta_bar = geometry.theta_bar
r_m, d = sp.symbols("r_m d", positive=True)
phi_m = sp.Symbol("phi_m", real=True)
c, R = geometry.c, geometry.R
m1, m2, mu0 = sp.symbols("m1 m2 mu0", real=True)
t = sp.Symbol("t", real=True)
f = sp.Symbol("f", positive=True)
a_h, a_t, a_z, b_h, b_t, b_z = sp.symbols("a_h a_t a_z b_h b_t b_z", real=True)
PLANE = (a_h, a_t, a_z, b_h, b_t, b_z)
PLACEMENT = (r_m, phi_m, theta_bar, c, R, d)
MOMENTS = ("normal", "radial")

# Base dimensions (M, L, T, A) of every physical symbol, for the scaling checks.
DIMENSIONS = {
    r_m: (0, 1, 0, 0), R: (0, 1, 0, 0), d: (0, 1, 0, 0), c: (0, 0, 0, 0),
    phi_m: (0, 0, 0, 0), theta_bar: (0, 0, 0, 0), theta: (0, 0, 0, 0),
    m1: (0, 2, 0, 1), m2: (0, 2, 0, 1), mu0: (1, 1, -2, -2),
    t: (0, 0, 1, 0), f: (0, 0, -1, 0),
    **{s: (0, 0, 0, 0) for s in PLANE},
}
ENERGY = (1, 2, -2, 0)


def check_dimensions(id, statement, expr, dims, expected, *, digits=40, points=2):
    """Dimensional homogeneity by scaling each base unit, evaluated at ``digits`` digits.

    Every symbol ``x`` of dimension ``M^a L^b T^c A^e`` is replaced by
    ``x * lM^a lL^b lT^c lA^e``; the expression must scale by the monomial of the expected
    dimension. Exact scaling of expressions this large defeats ``simplify``; the check is
    done numerically at random points, far beyond float accuracy, and raises
    :class:`IdentityFailed` when it fails.
    """
    symbols = sorted(expr.free_symbols, key=str)
    unknown = [s for s in symbols if s not in dims]
    if unknown:
        raise ValueError(f"{id}: no dimension for {unknown}")
    fn = sp.lambdify(symbols, expr, "mpmath")
    rng = __import__("random").Random(20240917)
    scales = (mpmath.mpf(2), mpmath.mpf(3), mpmath.mpf(5), mpmath.mpf(7))
    with mpmath.workdps(digits + 10):
        for _ in range(points):
            values = [mpmath.mpf(rng.uniform(0.3, 1.2)) for _ in symbols]
            base = fn(*values)
            scaled_values = [
                v * mpmath.fprod(s ** e for s, e in zip(scales, dims[sym]))
                for v, sym in zip(values, symbols)
            ]
            scaled = fn(*scaled_values)
            monomial = mpmath.fprod(s ** e for s, e in zip(scales, expected))
            if abs(scaled - monomial * base) > mpmath.mpf(10) ** (-digits) * (abs(base) * monomial + 1e-300):
                raise IdentityFailed(f"dimension check {id!r} fails: {statement}")
    return Claim(id, SECTION, statement, "", f"dimension M^{expected[0]} L^{expected[1]} "
                 f"T^{expected[2]} A^{expected[3]}", "ours",
                 f"scaling check at {digits} digits, {points} random points")


def dipole_energy(moment1, moment2, separation, mu0_):
    """The point-dipole energy, vectors as SymPy matrices (s = separation, any sign)."""
    s2 = separation.dot(separation)
    return mu0_ / (4 * sp.pi) * (
        moment1.dot(moment2) / s2 ** sp.Rational(3, 2)
        - 3 * moment1.dot(separation) * moment2.dot(separation) / s2 ** sp.Rational(5, 2)
    )


def _unit_h(p0):
    raw = sp.expand(p0[0] ** 2 + p0[1] ** 2)
    rho2 = sp.factor(sp.fu(raw))
    if not is_zero(rho2 - raw):
        raise IdentityFailed("rho_m^2: the trig-simplified form differs from |P(0)_xy|^2")
    rho = sp.sqrt(rho2)
    return rho, sp.Matrix([p0[0] / rho, p0[1] / rho, 0])


Q_COS, Q_SIN = sp.symbols("Qc Qs", real=True)  # the torque's harmonics in t (N m)


def harmonics_torque(q_cos, q_sin):
    """The torque from its two harmonics in t: the rotor turns at f (see the module doc)."""
    wt = 2 * sp.pi * f * t
    return q_cos * sp.cos(wt) + q_sin * sp.sin(wt)


@cache  # magnet and mathieu both build on it: once per process (records are read-only)
def model(moment: str = "normal"):
    """Position, moment direction, rotor placement and the energy of the drive.

    Returns a dict of SymPy objects: ``P`` (3-vector), ``n`` (unit moment direction of the
    sheet magnet), ``S`` (rotor centre), ``frame`` (e_h, e_t, z), ``rho_m``, ``A`` and ``B``
    (``U = A cos(2 pi f t) + B sin(2 pi f t)``) and ``U``.
    """
    if moment not in MOMENTS:
        raise ValueError(f"moment must be one of {MOMENTS}, got {moment!r}")
    geo = geometry.derive(1).expressions
    total = {geometry.r: r_m, geometry.phi: phi_m, geometry.theta: theta_bar + theta}
    position = geo["surface_rigid"].xreplace(total)
    if moment == "normal":
        direction = geo["unit_normal_rigid"].xreplace(total)
    else:
        x_r = geo["surface_rigid"].diff(geometry.r)
        direction = (x_r / (c * (1 + geometry.r**2 / R**2))).xreplace(total)
    rest = position.subs(theta, 0)
    rho, e_h = _unit_h(rest)
    e_t = sp.Matrix([-e_h[1], e_h[0], 0])
    e_z = sp.Matrix([0, 0, 1])
    centre = (rho + d) * e_h
    vec_a = a_h * e_h + a_t * e_t + a_z * e_z
    vec_b = b_h * e_h + b_t * e_t + b_z * e_z
    sep = centre - position
    big_a = dipole_energy(m1 * direction, m2 * vec_a, sep, mu0)
    big_b = dipole_energy(m1 * direction, m2 * vec_b, sep, mu0)
    wt = 2 * sp.pi * f * t
    return dict(P=position, n=direction, S=centre, frame=(e_h, e_t, e_z), rho_m=rho,
                A=big_a, B=big_b, U=big_a * sp.cos(wt) + big_b * sp.sin(wt))


def derive(moment: str = "normal") -> Derivation:
    m = model(moment)
    label = {"normal": "along the local unit normal", "radial": "along the radial material tangent"}
    dname = "magnet" if moment == "normal" else f"magnet_{moment}"
    rec = Derivation(
        name=dname,
        title=f"Point-dipole drive of the Bonnet angle (sheet moment {label[moment]})",
        # The trig of the angles and of the rotor phase omega_D t = 2 pi f t from one sincos
        # each (13 libm calls in the torque otherwise), the phase reduced in cycles of f t;
        # |s|^-3, |s|^-5 from one sqrt (3 pow calls otherwise).
        codegen=dict(unit_phases=("theta", "phi_m", "theta_bar"),
                     cycle_phases=(("omega_D_t", "f", "t"),), sqrt_powers=True),
    )
    claims = rec.claims
    sec = f"{SECTION} ({moment})"

    # Structure: the drive is the first harmonic only, because U is linear in m2(t).
    gm1, gm2a, gm2b, gs = (sp.Matrix(sp.symbols(f"{n}1:4", real=True)) for n in ("u", "a", "b", "s"))
    w = sp.Symbol("w", real=True)
    lhs = dipole_energy(gm1, sp.cos(w) * gm2a + sp.sin(w) * gm2b, gs, mu0)
    rhs = sp.cos(w) * dipole_energy(gm1, gm2a, gs, mu0) + sp.sin(w) * dipole_energy(gm1, gm2b, gs, mu0)
    claims.append(identity(
        f"{dname}.first_harmonic", sec,
        "the dipole energy is linear in the rotor moment, so U(theta, t) = A(theta) cos(2 pi f t) "
        "+ B(theta) sin(2 pi f t): the rotor drives the first harmonic only",
        sp.expand(lhs - rhs), 0))
    claims.append(identity(
        f"{dname}.dipole_symmetric", sec,
        "the dipole energy is symmetric in the two moments and even in the separation",
        dipole_energy(gm1, gm2a, gs, mu0) - dipole_energy(gm2a, gm1, -gs, mu0), 0))

    # The moment direction is a unit vector (the radial tangent's length is the conformal factor).
    unit = m["n"].dot(m["n"])
    claims.append(identity(
        f"{dname}.unit_moment", sec,
        "the sheet magnet's moment direction is a unit vector for every theta",
        sp.factor(sp.expand(unit)), 1))
    if moment == "normal":
        claims.append(identity(
            f"{dname}.moment_normal", sec,
            "the normal moment is orthogonal to both material tangents at the magnet point",
            # identity's exact zero test decides the raw dot products (0.2 s); simplifying
            # them first took 9 s
            sp.Matrix([m["n"].dot(m["P"].diff(r_m)), m["n"].dot(m["P"].diff(phi_m))]),
            sp.Matrix([0, 0])))
    else:
        tangent = m["P"].diff(r_m)
        claims.append(identity(
            f"{dname}.moment_radial", sec,
            "the radial moment is parallel to the material tangent d_r X (n x d_r X = 0), "
            "with |d_r X| = c (1 + r_m^2/R^2) the conformal factor",
            sp.Matrix([*m["n"].cross(tangent),
                       tangent.dot(tangent) - (c * (1 + r_m**2 / R**2)) ** 2]).applyfunc(sp.expand),
            sp.zeros(4, 1)))
    frame = m["frame"]
    claims.append(identity(
        f"{dname}.frame", sec,
        "(e_h, e_t, z) is orthonormal, e_h along the horizontal projection of the rest position",
        sp.Matrix(3, 3, lambda i, j: sp.cancel(sp.expand(frame[i].dot(frame[j])))), sp.eye(3)))
    claims.append(identity(
        f"{dname}.rotor_height", sec,
        "the rotor centre is at the height of the sheet's centre, at horizontal distance "
        "rho_m + d from the mount (d beyond the magnet's rest position)",
        sp.Matrix([m["S"][2], sp.cancel(sp.expand(m["S"][0] ** 2 + m["S"][1] ** 2))]),
        sp.Matrix([0, sp.expand((m["rho_m"] + d) ** 2)])))

    # Dimensions: U is an energy, Q an energy per radian.
    torque = -sp.diff(m["U"], theta)
    claims.append(check_dimensions(
        f"{dname}.U.dimensions", "U has the dimension of an energy (J)", m["U"], DIMENSIONS, ENERGY))
    claims.append(check_dimensions(
        f"{dname}.Q.dimensions", "Q = -dU/dtheta has the dimension of a torque (N m)",
        torque, DIMENSIONS, ENERGY))

    # The torque's two harmonics in t: Q = Qc(theta) cos(2 pi f t) + Qs(theta) sin(2 pi f t)
    # with Qc = -A', Qs = -B' (what a per-scene table of the drive in theta is built from).
    q_cos, q_sin = -sp.diff(m["A"], theta), -sp.diff(m["B"], theta)
    claims.append(identity(
        f"{dname}.torque_harmonics", sec,
        "the torque is Q = Qc(theta) cos(2 pi f t) + Qs(theta) sin(2 pi f t), Qc = -dA/dtheta, "
        "Qs = -dB/dtheta: two functions of theta alone (2 pi periodic, as the associate "
        "family is), for any drive frequency",
        torque - harmonics_torque(q_cos, q_sin), 0))
    rec.expressions.update(
        magnet_position=m["P"], moment_direction=m["n"], rotor_centre=m["S"],
        energy=m["U"], energy_cos=m["A"], energy_sin=m["B"], torque=torque,
        torque_cos=q_cos, torque_sin=q_sin,
    )
    # The drive's parameters as one vector p (its layout: the module constant DIPOLE_*_P).
    args = (theta, t, Pack("p", (f,) + PLACEMENT + (m1, m2, mu0) + PLANE))
    rec.kernels += [
        Kernel("dipole_energy", args, (m["U"],),
               "Point-dipole energy U(theta, t) (J) of the sheet and rotor magnets.", ("U",)),
        Kernel("dipole_torque", args, (torque,),
               "Generalized torque Q = -dU/dtheta (N m) on the Bonnet angle.", ("Q",),
               array=True),
        Kernel("dipole_torque_harmonics", (theta, args[2]), (q_cos, q_sin),
               "The torque's harmonics (N m): Q(theta, t) = Qc cos(2 pi f t) + Qs sin(2 pi f "
               "t) with Qc = -dA/dtheta, Qs = -dB/dtheta (f is not used).", ("Qc", "Qs"),
               array=True),
        Kernel("torque_of_harmonics", (t, f, Q_COS, Q_SIN), (harmonics_torque(Q_COS, Q_SIN),),
               "Q (N m) at time t from the harmonics Qc, Qs at the drive frequency f.",
               ("Q",)),
        Kernel("magnet_pose", (theta,) + PLACEMENT,
               tuple(m["P"]) + tuple(m["n"]) + tuple(m["S"]) + tuple(frame[0]),
               "Sheet magnet position and moment direction, rotor centre and e_h (lab frame).",
               ("Px", "Py", "Pz", "nx", "ny", "nz", "Sx", "Sy", "Sz", "ehx", "ehy", "ehz")),
    ]
    return rec
