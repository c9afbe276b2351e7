"""Magnetic drive of the Bonnet pendulum: torque, forced-Mathieu coefficients, 2:1 tongue.

Everything here wraps kernels generated from ``derive/magnet.py`` and ``derive/mathieu.py``
(placement conventions in their docstrings): the sheet magnet at the material point
``(r_m, phi_m)`` carried by the constrained Bonnet motion, moment ``m1`` along the local
normal; the rotor (moment ``m2``) at height z = 0, horizontal distance ``d`` beyond the
sheet magnet's rest position, its moment turning at ``f`` in a ``plane``:

* ``"vertical"`` (default, the paper's horizontal stirrer): the vertical plane through the
  sheet's centre and the rotor, ``m2(t) = m2 (cos(2 pi f t) e_h + sin(2 pi f t) z)``;
* ``"axial"``: the vertical plane perpendicular to ``e_h`` (stirrer shaft pointing at the
  sheet), ``(e_t, z)``;
* ``"horizontal"``: ``(e_h, e_t)``;
* or a pair of orthonormal 3-vectors ``(a, b)`` in the frame ``(e_h, e_t, z)``.

The dimensionless equation (tbar = omega0 t, w = f / f0):
``x'' + 2 eps mu x' + [1 + eps gamma cos(w tbar + phase_g)] x = eps F cos(w tbar + phase_F)``
with ``eps = r_m / R``. Tongue edges are reported as ``w`` and in Hz (``f = w f0``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.constants import mu_0

from enneper_sym.generated import magnet as _magnet
from enneper_sym.generated import mathieu as _mathieu

PLANES = {
    "vertical": ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
    "axial": ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0)),
    "horizontal": ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
}


def rotor_plane(plane) -> tuple[float, ...]:
    """The six components (a_h, a_t, a_z, b_h, b_t, b_z) of the rotor's plane of rotation."""
    if isinstance(plane, str):
        if plane not in PLANES:
            raise ValueError(f"plane must be one of {sorted(PLANES)} or a pair of "
                             f"orthonormal vectors, got {plane!r}")
        a, b = PLANES[plane]
    else:
        try:
            a, b = (np.asarray(v, dtype=float) for v in plane)
        except (TypeError, ValueError):
            raise ValueError(f"plane must be a name or two 3-vectors, got {plane!r}") from None
        if a.shape != (3,) or b.shape != (3,):
            raise ValueError("plane vectors must have 3 components (e_h, e_t, z)")
        gram = np.array([[a @ a, a @ b], [a @ b, b @ b]])
        if not np.allclose(gram, np.eye(2), atol=1e-12):
            raise ValueError(f"plane vectors must be orthonormal, got a = {a}, b = {b}")
    return tuple(float(x) for x in (*a, *b))


def _finite(name, value):
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number, got {value!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


def _positive(name, value, unit=""):
    value = _finite(name, value)
    if value <= 0:
        raise ValueError(f"{name} must be > 0{' ' + unit if unit else ''}, got {value!r}")
    return value


@dataclass(frozen=True)
class Placement:
    """Sheet geometry and magnet placement (SI units, angles in rad)."""

    c: float
    R: float
    r_m: float
    phi_m: float
    theta_bar: float
    d: float
    m1: float
    m2: float
    plane: object = "vertical"
    mu0: float = mu_0

    def __post_init__(self):
        _positive("c", self.c)
        _positive("R", self.R, "m")
        _positive("r_m", self.r_m, "m (the magnet cannot sit on the mount)")
        _positive("d", self.d, "m")
        _positive("mu0", self.mu0)
        for name in ("phi_m", "theta_bar", "m1", "m2"):
            _finite(name, getattr(self, name))
        rotor_plane(self.plane)

    def args(self) -> tuple[float, ...]:
        """(r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z)."""
        return (float(self.r_m), float(self.phi_m), float(self.theta_bar), float(self.c),
                float(self.R), float(self.d), float(self.m1), float(self.m2),
                float(self.mu0)) + rotor_plane(self.plane)


def drive_vector(f, placement: Placement) -> np.ndarray:
    """The generated torque's parameter vector p (layout DIPOLE_TORQUE_P): (f, placement)."""
    return np.array((float(f),) + placement.args())


def energy(theta, t, f, placement: Placement):
    """Dipole energy U(theta, t) (J); theta (rad) away from theta_bar, t (s), f (Hz)."""
    return _magnet.dipole_energy(float(theta), float(t), drive_vector(f, placement))


def torque(theta, t, f, placement: Placement):
    """Generalized torque Q = -dU/dtheta (N m)."""
    return _magnet.dipole_torque(float(theta), float(t), drive_vector(f, placement))


def torque_array(theta, t, f, placement: Placement) -> np.ndarray:
    """Q over arrays of theta and t (broadcast together), f scalar."""
    th, tt = np.broadcast_arrays(np.asarray(theta, float), np.asarray(t, float))
    out = np.empty(th.size)
    _magnet.dipole_torque_array(np.ascontiguousarray(th.ravel()),
                                np.ascontiguousarray(tt.ravel()), drive_vector(f, placement), out)
    return out.reshape(th.shape)


def magnetic_derivatives(placement: Placement) -> tuple[float, float, float, float]:
    """(A'(0), B'(0), A''(0), B''(0)) (J) of U = A(theta) cos(omega t) + B(theta) sin(omega t)."""
    return _mathieu.magnetic_derivatives(*placement.args())


@dataclass(frozen=True)
class MathieuCoefficients:
    """Coefficients of the forced Mathieu equation; ``w`` and ``f0`` may be NaN if unknown."""

    eps: float
    mu: float
    gamma: float
    F: float
    phase_g: float = 0.0
    phase_F: float = 0.0
    w: float = math.nan
    f0: float = math.nan

    @property
    def eps_mu(self):
        return self.eps * self.mu

    @property
    def eps_gamma(self):
        return self.eps * self.gamma

    @property
    def eps_F(self):
        return self.eps * self.F

    @property
    def omega0(self):
        return 2 * math.pi * self.f0


def dimensionless(eps, mu, gamma, F=0.0, *, phase_g=0.0, phase_F=0.0, w=math.nan,
                  f0=math.nan) -> MathieuCoefficients:
    """Coefficients given directly (eps > 0, mu >= 0, gamma >= 0)."""
    eps = _positive("eps", eps)
    mu, gamma, F = (_finite(n, v) for n, v in (("mu", mu), ("gamma", gamma), ("F", F)))
    if mu < 0:
        raise ValueError(f"mu must be >= 0 (damping), got {mu!r}")
    if gamma < 0:
        raise ValueError(f"gamma must be >= 0 (its sign belongs in phase_g), got {gamma!r}")
    if not math.isnan(f0):
        _positive("f0", f0, "Hz")
    return MathieuCoefficients(eps, mu, gamma, F, _finite("phase_g", phase_g),
                               _finite("phase_F", phase_F), float(w), float(f0))


def coefficients(placement: Placement, *, I, beta, k, f=math.nan) -> MathieuCoefficients:
    """Mathieu coefficients of the dipole-driven pendulum I th'' + 2 beta th' + k sin th = Q.

    ``I`` (kg m^2), ``beta`` (J s, >= 0), ``k`` (J); ``f`` (Hz) the rotor frequency (only
    enters ``w = f / f0``; NaN allowed).
    """
    I, k = _positive("I", I, "kg m^2"), _positive("k", k, "J")
    beta = _finite("beta", beta)
    if beta < 0:
        raise ValueError(f"beta must be >= 0, got {beta!r}")
    f_arg = 1.0 if math.isnan(float(f)) else _positive("f", f, "Hz")
    out = _mathieu.mathieu_coefficients(f_arg, *placement.args(), I, beta, k)
    eps, mu, gamma, F, phase_g, phase_F, w, omega0 = out[:8]
    return MathieuCoefficients(eps, mu, gamma, F, phase_g, phase_F,
                               math.nan if math.isnan(float(f)) else w, omega0 / (2 * math.pi))


@dataclass(frozen=True)
class Tongue:
    """Edges of the 2:1 tongue, in w = f/f0 and (if f0 is known) in Hz."""

    w_minus: float
    w_plus: float
    f0: float = math.nan
    method: str = ""
    gamma_c: float = math.nan  # threshold in gamma (multiple scales)
    note: str = ""  # why there are no edges, or how far to trust them

    @property
    def f_minus(self):
        return self.w_minus * self.f0

    @property
    def f_plus(self):
        return self.w_plus * self.f0

    @property
    def exists(self):
        return not math.isnan(self.w_minus)


def tongue_multiple_scales(coef: MathieuCoefficients) -> Tongue:
    """First-order multiple-scales edges w = 2 + eps sigma_pm (NaN below gamma_c = 4 mu).

    An expansion in eps gamma, eps mu: meaningful for eps gamma << 1 (error O(eps^2)). A
    lower edge at w <= 0 is the expansion outside its validity, not a tongue: NaN edges
    with a note; for eps gamma >= 1 the edges carry a note that they are indicative only.
    """
    if coef.gamma < 4 * coef.mu:
        return Tongue(math.nan, math.nan, coef.f0, "multiple scales", 4 * coef.mu,
                      "below the threshold gamma_c = 4 mu")
    s_m, s_p, w_m, w_p, g_c = _mathieu.tongue_multiple_scales(coef.eps, coef.mu, coef.gamma)
    if w_m <= 0:
        return Tongue(math.nan, math.nan, coef.f0, "multiple scales", g_c,
                      f"outside the method's validity: eps gamma = {coef.eps_gamma:.3g} is "
                      f"not small and the first-order edges w = 2 + eps sigma are "
                      f"[{w_m:.3g}, {w_p:.3g}], a lower edge below zero")
    note = ""
    if coef.eps_gamma >= 1:
        note = (f"eps gamma = {coef.eps_gamma:.3g} is not small: the first-order edges are "
                "indicative only (Floquet's are exact)")
    return Tongue(w_m, w_p, coef.f0, "multiple scales", g_c, note)


def growth_rate_multiple_scales(coef: MathieuCoefficients, w) -> float:
    """Multiple-scales growth rate per unit tbar at w (NaN outside the resonance band)."""
    sigma = (float(w) - 2.0) / coef.eps
    if coef.gamma**2 / 16 < sigma**2 / 4:
        return math.nan
    return _mathieu.growth_rate_multiple_scales(coef.eps, coef.mu, coef.gamma, sigma)


def tongue_floquet(coef: MathieuCoefficients, **options) -> Tongue:
    """Floquet edges of the principal tongue (see :func:`floquet.tongue_edges`)."""
    from enneper_sym import floquet  # scipy.optimize: not for every user of the drive

    w_m, w_p = floquet.tongue_edges(coef.eps_mu, coef.eps_gamma, **options)
    return Tongue(w_m, w_p, coef.f0, "Floquet", 4 * coef.mu)


def regions_floquet(coef: MathieuCoefficients, orders=(1, 2, 3, 4),
                    **options) -> list[floquet.Region]:
    """The Floquet instability regions of the given orders, each labelled by the resonance
    it is born from (see :func:`floquet.instability_regions`); Hz = w f0."""
    from enneper_sym import floquet

    return floquet.instability_regions(coef.eps_mu, coef.eps_gamma, orders, **options)


def instability_map_fd(f, d, placement: Placement, *, I, beta, k, steps=1024) -> np.ndarray:
    """Floquet indicator over rotor frequency f (Hz) x distance d (m): shape (len(d), len(f)).

    > 0 where the linearized motion grows (the multipliers leave the unit circle). The
    placement's own ``d`` is replaced by each entry of ``d``.
    """
    f = np.asarray(f, dtype=float).ravel()
    d = np.asarray(d, dtype=float).ravel()
    if np.any(~np.isfinite(f)) or np.any(f <= 0):
        raise ValueError("f must be finite and > 0 (Hz)")
    if np.any(~np.isfinite(d)) or np.any(d <= 0):
        raise ValueError("d must be finite and > 0 (m)")
    from dataclasses import replace

    from enneper_sym import floquet

    coefs = [coefficients(replace(placement, d=float(x)), I=I, beta=beta, k=k) for x in d]
    f0 = coefs[0].f0
    eps_gamma = np.array([c.eps_gamma for c in coefs])
    return floquet.instability_map(f / f0, eps_gamma, coefs[0].eps_mu, steps)
