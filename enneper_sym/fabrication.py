"""Fabrication of the Enneper plate (Materials and Methods): the programmed areal shrinking
and its approximation by annuli of constant shrinking.

The areal shrinking is the area ratio of the target surface to the flat disk,
Omega(r) = sqrt(det g) / r for the metric g of the Enneper family in polar coordinates
(r, phi) on the reference disk; here it comes from the generated metric kernel
(:func:`enneper_sym.geometry.metric`), and equals the Methods' [c (1 + (r/R)^2)]^2
(ledger row ``geometry.areal_shrinking.methods``).

The six-step approximation. The Methods: "The target metric was divided into 6 steps of
equal areal shrinking, Omega, and the corresponding radii of the annuli were determined
such that the smooth metric intersected each step in Omega at its midpoint". We read it as:
the range [Omega(0), Omega(r_edge)] is cut into ``steps`` equal intervals; annulus k
carries the constant value at the middle of interval k, and its radii are where the smooth
Omega(r) crosses the ends of interval k. The smooth curve then meets each step at the
step's midpoint in Omega. (Reading "midpoint" as the midpoint in r of each annulus has no
solution with a first annulus starting at r = 0 for the paper's c, R: the recursion
a_k = 2 m_k - a_(k-1) through the crossings m_k runs backwards.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from . import geometry


def areal_shrinking(r, c, R, *, order=1):
    """Omega(r) = sqrt(det g)/r from the generated metric kernel (g_rr at r = 0, its limit
    for the conformal metric). Broadcasts over ``r``."""
    r = np.asarray(r, dtype=float)
    g = geometry.metric(r, 0.0, 0.0, c, R, order=order)
    det = g[..., 0, 0] * g[..., 1, 1] - g[..., 0, 1] ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        omega = np.sqrt(np.maximum(det, 0.0)) / r
    return np.where(r > 0, omega, g[..., 0, 0])


@dataclass(frozen=True)
class Steps:
    """A step-function approximation of Omega(r): annulus k spans
    ``radii[k] <= r < radii[k + 1]`` with shrinking ``levels[k]``."""

    radii: np.ndarray  # steps + 1 radii (m), from 0 to r_edge
    levels: np.ndarray  # steps values of Omega, equally spaced
    crossings: np.ndarray  # radius (m) where the smooth Omega equals each level

    def __call__(self, r):
        """The step function at ``r`` (the last annulus includes r_edge)."""
        k = np.clip(np.searchsorted(self.radii, np.asarray(r, float), side="right") - 1,
                    0, self.levels.size - 1)
        return self.levels[k]


def _inverse(value, c, R, r_edge, order):
    """The radius in [0, r_edge] where Omega(r) = value (Omega increases with r)."""
    f = lambda r: float(areal_shrinking(r, c, R, order=order)) - value  # noqa: E731
    if f(0.0) >= 0:
        return 0.0
    if f(r_edge) <= 0:
        return float(r_edge)
    return brentq(f, 0.0, r_edge, xtol=1e-15, rtol=1e-14)


def annuli(c, R, r_edge, steps=6, *, order=1) -> Steps:
    """The Methods' annuli of equal steps in Omega (see the module docstring)."""
    if int(steps) != steps or steps < 1:
        raise ValueError(f"steps must be a positive integer, got {steps!r}")
    if not r_edge > 0:
        raise ValueError(f"r_edge must be > 0 (m), got {r_edge!r}")
    steps = int(steps)
    lo, hi = (float(areal_shrinking(x, c, R, order=order)) for x in (0.0, r_edge))
    bounds = np.linspace(lo, hi, steps + 1)
    levels = 0.5 * (bounds[:-1] + bounds[1:])
    radii = np.array([0.0] + [_inverse(b, c, R, r_edge, order) for b in bounds[1:-1]]
                     + [float(r_edge)])
    crossings = np.array([_inverse(v, c, R, r_edge, order) for v in levels])
    return Steps(radii, levels, crossings)
