"""Floquet analysis of the damped Mathieu equation from the generated linear kernel.

``x'' + 2 eps_mu x' + (1 + eps_gamma cos(w tbar + phase_g)) x = 0`` (dimensionless time
``tbar = omega0 t``). The monodromy matrix over one drive period ``T = 2 pi / w`` is the
fundamental matrix of the generated variational system ``mathieu_variational`` of
``derive/mathieu.py`` at T, integrated by the package's classical fourth-order Runge–Kutta
loop (``generated/integrators/mathieu_variational.py``) with a fixed number of steps
(``steps`` per period for ``w >= 2``, proportionally more below, so that the step stays
below ``pi / steps`` of the natural period).

Stability: for the real 2x2 monodromy ``M`` with ``det M = exp(-2 eps_mu T) <= 1`` the
multipliers leave the unit disk exactly when ``|tr M| > 1 + det M``; the indicator
``|tr M| - (1 + det M)`` is positive inside a tongue and zero on its edges.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from scipy.optimize import brentq

from enneper_sym import integrators

_variational = integrators.module_of("mathieu_variational")
RK4 = integrators.TABLEAUS["rk4"]
IDENTITY = np.array([1.0, 0.0, 0.0, 1.0])  # Phi(0), stored by columns

DEFAULT_STEPS = 2048


@numba.njit(cache=True)
def _n_steps(w, steps):
    return int(math.ceil(steps * max(1.0, 2.0 / w)))


@numba.njit(cache=True)
def _monodromy(eps_mu, eps_gamma, w, phase_g, steps):
    """Phi(2 pi / w) (rows (x, x'), a column per solution) by the emitted RK4 loop, called
    from compiled code so that a grid of them runs in one parallel loop (`solve` runs the
    same loop from Python: :func:`monodromy`)."""
    n = _n_steps(w, steps)
    save = _variational.Save(np.empty(0), False, False)
    events = _variational.Events(np.empty(0, dtype=np.int64), np.empty(0), np.empty(0))
    p = np.array([eps_mu, eps_gamma, w, phase_g])
    res = _variational.fixed_erk(RK4, IDENTITY, 0.0, 2.0 * math.pi / w, n, 0, n, n, save,
                                 events, p)
    return res.y_final.reshape(2, 2).T.copy()


@numba.njit(cache=True)
def _indicator(eps_mu, eps_gamma, w, steps):
    m = _monodromy(eps_mu, eps_gamma, w, 0.0, steps)
    tr = m[0, 0] + m[1, 1]
    det = m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]
    return abs(tr) - (1.0 + det)


@numba.njit(cache=True, parallel=True)
def _indicator_grid(eps_mu, eps_gamma, w, steps, out):
    """out[i, j] = indicator at (eps_gamma[i], w[j]); eps_mu scalar."""
    for i in numba.prange(eps_gamma.shape[0]):
        for j in range(w.shape[0]):
            out[i, j] = _indicator(eps_mu, eps_gamma[i], w[j], steps)


def _check(eps_mu, eps_gamma, w, steps):
    for name, value in (("eps_mu", eps_mu), ("eps_gamma", eps_gamma), ("w", w)):
        if not np.all(np.isfinite(value)):
            raise ValueError(f"{name} must be finite, got {value!r}")
    if np.any(np.asarray(w) <= 0):
        raise ValueError(f"w = omega/omega0 must be > 0, got {w!r}")
    if np.any(np.asarray(eps_mu) < 0):
        raise ValueError(f"eps_mu must be >= 0 (damping), got {eps_mu!r}")
    if int(steps) != steps or steps < 16:
        raise ValueError(f"steps must be an integer >= 16, got {steps!r}")


def monodromy(eps_mu: float, eps_gamma: float, w: float, phase_g: float = 0.0,
              steps: int = DEFAULT_STEPS) -> np.ndarray:
    """The 2x2 monodromy matrix of (x, x') over one drive period 2 pi / w."""
    _check(eps_mu, eps_gamma, w, steps)
    period = 2.0 * math.pi / float(w)
    n = int(_n_steps(float(w), int(steps)))
    sol = integrators.solve("rk4", IDENTITY, (0.0, period),
                            (eps_mu, eps_gamma, w, phase_g), system="mathieu_variational",
                            dt=period / n, t_eval=[period])
    return sol.y[:, -1].reshape(2, 2).T.copy()


def multipliers(eps_mu, eps_gamma, w, phase_g=0.0, steps=DEFAULT_STEPS) -> np.ndarray:
    """Floquet multipliers (eigenvalues of the monodromy matrix), largest modulus first."""
    lam = np.linalg.eigvals(monodromy(eps_mu, eps_gamma, w, phase_g, steps))
    return lam[np.argsort(-np.abs(lam))]


def exponent(eps_mu, eps_gamma, w, steps=DEFAULT_STEPS) -> float:
    """Largest Floquet exponent ln|lambda_max| / T per unit tbar (> 0: unstable)."""
    lam = multipliers(eps_mu, eps_gamma, w, 0.0, steps)
    return float(np.log(np.abs(lam[0])) * w / (2.0 * np.pi))


def indicator(eps_mu, eps_gamma, w, steps=DEFAULT_STEPS) -> float:
    """|tr M| - (1 + det M): > 0 inside a tongue, 0 on its edges."""
    _check(eps_mu, eps_gamma, w, steps)
    return float(_indicator(float(eps_mu), float(eps_gamma), float(w), int(steps)))


def instability_map(w, eps_gamma, eps_mu, steps=DEFAULT_STEPS) -> np.ndarray:
    """Indicator over the grid eps_gamma x w (shape (len(eps_gamma), len(w))); > 0 unstable.

    ``eps_gamma`` may stand for any parameter the parametric drive depends on, e.g. the
    rotor distance d through eps_gamma(d) (see :func:`enneper_sym.drive.instability_map_fd`).
    """
    w = np.ascontiguousarray(w, dtype=np.float64).ravel()
    g = np.ascontiguousarray(eps_gamma, dtype=np.float64).ravel()
    _check(eps_mu, g, w, steps)
    out = np.empty((g.size, w.size))
    _indicator_grid(float(eps_mu), g, w, int(steps), out)
    return out


def tongue_edges(eps_mu: float, eps_gamma: float, *, center: float = 2.0,
                 half_width: float | None = None, scan: int = 81,
                 steps: int = DEFAULT_STEPS, xtol: float = 1e-13) -> tuple[float, float]:
    """Edges (w_minus, w_plus) of the principal (2:1) tongue at fixed eps_mu, eps_gamma.

    Scans ``w`` in ``center +- half_width`` (default: 0.75 eps_gamma + 0.02, about 1.5 times
    the multiple-scales half width, doubled while the tongue reaches the end of the scan) for
    the unstable interval containing the most unstable point, then refines both ends with
    Brent's method. Returns ``(nan, nan)`` if no scanned
    point is unstable (below threshold, or a tongue narrower than the scan).
    """
    _check(eps_mu, eps_gamma, center, steps)
    if half_width is None:
        half_width = 0.75 * abs(eps_gamma) + 0.02
    if not (0 < half_width < center):
        raise ValueError(f"half_width must be in (0, center), got {half_width!r}")
    while True:
        ws = np.linspace(center - half_width, center + half_width, int(scan))
        ind = np.array([_indicator(float(eps_mu), float(eps_gamma), x, int(steps)) for x in ws])
        if not np.any(ind > 0):
            return math.nan, math.nan
        peak = int(np.argmax(ind))
        lo = peak
        while lo > 0 and ind[lo - 1] > 0:
            lo -= 1
        hi = peak
        while hi < ws.size - 1 and ind[hi + 1] > 0:
            hi += 1
        if lo > 0 and hi < ws.size - 1:
            break
        if half_width >= 0.9 * center:
            raise ValueError(f"the tongue at eps_gamma = {eps_gamma!r} is wider than "
                             f"w in (0.1, 1.9) x center; not a small-parameter tongue")
        half_width = min(2 * half_width, 0.9 * center)

    def g(x):
        return _indicator(float(eps_mu), float(eps_gamma), x, int(steps))

    w_minus = brentq(g, ws[lo - 1], ws[lo], xtol=xtol)
    w_plus = brentq(g, ws[hi], ws[hi + 1], xtol=xtol)
    return w_minus, w_plus


def _guard():
    import sys

    from enneper_sym import _cache_guard

    _cache_guard.guard("floquet", _cache_guard.dispatchers_of(sys.modules[__name__]),
                       [__file__, _variational.__file__, *_cache_guard.generated_sources()])


_guard()
