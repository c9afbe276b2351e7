"""The discrete shell on a flat plate against classical Kirchhoff plate theory.

References (independent of the package): the exact frequency equations of the circular and
the annular Kirchhoff plate, solved here with ``scipy.special`` Bessel functions and
``brentq``. w = [A J_n(k r) + B Y_n(k r) + C I_n(k r) + D K_n(k r)] cos(n phi),
k^4 = rho h omega^2 / D, D = Y h^3 / (12 (1 - nu^2)), lambda = k a (a the outer radius):

* circular plate clamped at r = a: J_n(lambda) I_n+1(lambda) + I_n(lambda) J_n+1(lambda) = 0
  (Leissa, Vibration of Plates, NASA SP-160, 1969, eq. 2.6; its Table 2.1: lambda^2 =
  10.2158, 21.260, 34.877, 39.771 for (n, s) = (0, 0), (1, 0), (2, 0), (0, 1));
* annular plate clamped at r = b, free at r = a (the sample on its post): the 4 x 4
  determinant of w = w' = 0 at b and M_r = 0, V_r = 0 at a, with
  M_r = -D [w'' + nu (w'/r - n^2 w/r^2)] and the Kirchhoff shear
  V_r = -D [(lap_n w)' - (1 - nu) n^2 (w'/r^2 - w/r^3)] (Leissa Sec. 2.3).

The discrete plate is the flat, stress-free :class:`FlatPlate` (bbar = 0); its transverse
modes must converge to these at second order in the spacing (the element is Morley's).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy import special
from scipy.optimize import brentq

from enneper_sym import mesh, modes, shell

PLATE = shell.FlatPlate(r_edge=0.06, thickness=1e-3, poisson=0.3)


def _bessel(n, lam, r):
    """(w, w', w'', (lap_n w)') of J, Y, I, K at radius r of a plate of radius 1."""
    z, out = lam * r, []
    for f, modified, sign in ((special.jv, False, 1), (special.yv, False, 1),
                              (special.iv, True, 1), (special.kv, True, -1)):
        w = f(n, z)
        d = sign * lam * ((f(n - 1, z) + f(n + 1, z)) if modified else (f(n - 1, z) - f(n + 1, z))) / 2
        s = 1 if modified else -1  # the Bessel equation: lap_n w = s lam^2 w
        out.append((w, d, -d / r + (s * lam**2 + n**2 / r**2) * w, s * lam**2 * d))
    return out


def _clamped_disk(n, lam):
    return special.jv(n, lam) * special.iv(n + 1, lam) + special.iv(n, lam) * special.jv(n + 1, lam)


def _annulus(n, lam, b, nu):
    rows = [[w for w, *_ in _bessel(n, lam, b)], [d for _, d, *_ in _bessel(n, lam, b)],
            [dd + nu * (d - n**2 * w) for w, d, dd, _ in _bessel(n, lam, 1.0)],
            [lap - (1 - nu) * n**2 * (d - w) for w, d, _, lap in _bessel(n, lam, 1.0)]]
    rows = np.array(rows)
    return np.linalg.det(rows / np.abs(rows).max(0))


def _roots(f, upper, step=0.02):
    grid = np.arange(0.2, upper, step)
    values = [f(x) for x in grid]
    return [brentq(f, a, b, xtol=1e-14) for a, b, fa, fb in
            zip(grid, grid[1:], values, values[1:]) if fa * fb < 0]


def _spectrum(equation, count):
    """The lowest ``count`` frequency parameters lambda^2, each n >= 1 twice (cos, sin)."""
    lam2 = [lam**2 for n in range(6) for lam in _roots(lambda x: equation(n, x), 11)
            for _ in range(1 if n == 0 else 2)]
    return np.sort(lam2)[:count]


def _frequencies(plate, grid, clamp, count):
    """Transverse frequencies (Hz) and their harmonics on the flat, unstressed plate."""
    s = shell.Shell(plate, grid, clamp=clamp)
    rest = shell.Statics(s.rest_state(), s.rest(), 0.0, 0, 0.0, 0.0)  # flat: no prestress
    result = modes.spectrum(s, 2 * count, statics=rest)
    transverse = [m for m in result.modes if m.normal_fraction > 0.99][:count]
    return np.array([m.frequency for m in transverse]), [m.harmonic for m in transverse]


def _scale(plate):
    """f = lambda^2 / (2 pi a^2) sqrt(D / (rho h))."""
    rigidity = plate.young * plate.thickness**3 / (12 * (1 - plate.poisson**2))
    return np.sqrt(rigidity / (plate.density * plate.thickness)) / (2 * np.pi * plate.r_edge**2)


def test_the_reference_reproduces_leissas_clamped_plate_table():
    lam2 = [_roots(lambda x: _clamped_disk(n, x), 7)[0] ** 2 for n in range(3)]
    lam2.append(_roots(lambda x: _clamped_disk(0, x), 7)[1] ** 2)
    assert lam2 == pytest.approx([10.2158, 21.260, 34.877, 39.771], abs=1e-3)


def test_clamped_circular_plate_converges_to_the_bessel_frequencies_at_second_order():
    exact = _spectrum(_clamped_disk, 8) * _scale(PLATE)
    errors = []
    for rings in (16, 32):
        f, harmonics = _frequencies(PLATE, mesh.disk(rings, PLATE.r_edge), "edge", 8)
        assert harmonics == [0, 1, 1, 2, 2, 0, 3, 3]  # (n, s) in the order of the roots
        errors.append((f - exact) / exact)
    orders = np.log2(np.abs(errors[0] / errors[1]))
    assert (orders >= 1.8).all(), orders  # measured 1.94 - 1.99
    assert np.abs(errors[1]).max() < 0.01  # measured 0.98 % (the 6th), 0.20 % (the lowest)


def test_annular_plate_clamped_inside_free_outside_converges_at_second_order():
    # The sample on its post: clamped at b = 0.05 a (3 mm of 6 cm), free at the edge; the
    # free edge is a natural boundary condition of the edge directors, the clamp holds them.
    b = 0.05
    exact = _spectrum(lambda n, x: _annulus(n, x, b, PLATE.poisson), 8) * _scale(PLATE)
    errors = []
    for rings in (10, 20):
        f, harmonics = _frequencies(PLATE, mesh.disk(rings, PLATE.r_edge, b * PLATE.r_edge),
                                    "inner", 8)
        assert harmonics == [1, 1, 0, 2, 2, 3, 3, 4]
        errors.append((f - exact) / exact)
    orders = np.log2(np.abs(errors[0] / errors[1]))
    assert (orders >= 1.8).all(), orders  # measured 1.96 - 1.98
    assert np.abs(errors[1]).max() < 0.01  # measured 0.74 % (m = 4), 0.59 % (the lowest)
