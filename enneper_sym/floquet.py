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
from dataclasses import dataclass
from fractions import Fraction

import numba
import numpy as np
from scipy.optimize import brentq, minimize_scalar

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
    events = _variational.Events(np.empty(0, dtype=np.int64), np.empty(0), np.empty(0),
                                 np.empty(0, dtype=np.int64), np.empty(0))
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


# --- which instability region is which ------------------------------------------------
#
# x = exp(-eps_mu tbar) y turns the damped equation into Hill's equation
# y'' + (lambda + eps_gamma cos(w tbar)) y = 0 with lambda = 1 - eps_mu^2, and the
# multipliers into exp(-eps_mu T) times Hill's: the damped motion can grow only inside a
# tongue of Hill's equation (where |tr| > 2), and every damped instability region lies
# in exactly one of them. By oscillation theory (Magnus & Winkler, "Hill's equation",
# ch. 2) the periodic and antiperiodic eigenvalues of -d^2/dt^2 - eps_gamma cos(w t) on one
# period interlace as e_0 < e_1 <= e_2 < e_3 <= e_4 < ..., the n-th tongue is
# e_{2n-1} < lambda < e_{2n}: the number of these eigenvalues below lambda is 2n inside
# the n-th tongue and odd in the stable bands between. The count labels a region, and
# brackets it, without following it in the parameters: the n-th tongue is born at
# w = 2/n (drive : response = 2 : n), and a strong drive bends it away from there.


MAX_HILL_MODES = 20_000


def _hill_count(eps_mu: float, eps_gamma: float, w: float) -> int:
    """How many periodic and antiperiodic eigenvalues of -d^2/dt^2 - eps_gamma cos(w t)
    lie below 1 - eps_mu^2 (Fourier bases exp(i k w t), k integer or half-integer: a
    symmetric tridiagonal matrix each, truncated where (k w)^2 is far above the spectrum
    in question, which leaves the low eigenvalues exact to rounding)."""
    from scipy.linalg import eigvalsh_tridiagonal

    lam = 1.0 - eps_mu**2
    modes = int(math.ceil(math.sqrt(abs(lam) + 2.0 * abs(eps_gamma) + 1.0) / w)) + 24
    if modes > MAX_HILL_MODES:
        raise ValueError(f"cannot count the tongues at w = {w:.3g} with eps gamma = "
                         f"{eps_gamma:.3g}: it needs {modes} Fourier modes (at most "
                         f"{MAX_HILL_MODES})")
    count = 0
    for shift in (0.0, 0.5):
        k = np.arange(-modes, modes + (1 if shift == 0.0 else 0)) + shift
        off = np.full(k.size - 1, -0.5 * eps_gamma)
        count += int(np.count_nonzero(eigvalsh_tridiagonal((k * w) ** 2, off) < lam))
    return count


def tongue_order(eps_mu: float, eps_gamma: float, w: float) -> int:
    """n if w lies in the n-th tongue of Hill's equation y'' + (1 - eps_mu^2 + eps_gamma
    cos(w tbar)) y = 0, where any damped instability at w belongs; 0 in a stable band."""
    _check(eps_mu, eps_gamma, w, DEFAULT_STEPS)
    count = _hill_count(float(eps_mu), float(eps_gamma), float(w))
    return count // 2 if count % 2 == 0 else 0


def _edge(eps_mu, eps_gamma, target, w_low=1e-3):
    """sup {w : count(w) >= target} (count falls with w: the kinetic term grows), or NaN
    if the count stays below target down to w_low."""
    def above(w):
        return _hill_count(eps_mu, eps_gamma, w) >= target

    hi = 4.0
    while above(hi):
        hi *= 2.0
    lo = hi / 2.0
    while not above(lo):
        if lo < w_low:
            return math.nan
        hi, lo = lo, lo / 2.0
    while hi - lo > 4 * np.finfo(float).eps * hi:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if above(mid) else (lo, mid)
    return lo


def undamped_tongue(order: int, eps_mu: float, eps_gamma: float) -> tuple[float, float]:
    """(w_lo, w_hi) of the n-th tongue of Hill's equation (the bracket of every damped
    instability region of that order); (nan, nan) if it is empty (eps_gamma = 0)."""
    if int(order) != order or order < 1:
        raise ValueError(f"order must be an integer >= 1, got {order!r}")
    _check(eps_mu, eps_gamma, 2.0, DEFAULT_STEPS)
    eps_mu, eps_gamma = float(eps_mu), abs(float(eps_gamma))
    hi = _edge(eps_mu, eps_gamma, 2 * order)
    lo = _edge(eps_mu, eps_gamma, 2 * order + 1)
    if not (lo < hi):  # no w with count exactly 2n (coexistence: a closed tongue)
        return math.nan, math.nan
    return lo, hi


def resonance_label(order: int) -> str:
    """drive : response frequency at the resonance the n-th tongue is born from, 2 : n."""
    ratio = Fraction(2, order)
    return f"{ratio.numerator}:{ratio.denominator}"


@dataclass(frozen=True)
class Region:
    """An interval of w = f/f0 where the damped motion grows, inside the ``order``-th tongue
    of Hill's equation; ``peak`` is the largest indicator found in it."""

    order: int
    w_minus: float
    w_plus: float
    peak: float
    note: str = ""

    @property
    def label(self) -> str:
        return resonance_label(self.order)


def _regions_in(eps_mu, eps_gamma, order, lo, hi, scan, steps, xtol):
    """The damped instability intervals inside the bracket [lo, hi] of one order."""
    def g(w):
        return indicator(eps_mu, eps_gamma, w, steps)

    # At Hill's edges the damped indicator is -(1 - exp(-eps_mu T))^2 < 0. Undamped it is
    # 0 there (step outward into the stable band for a sign); with a strong drive the
    # monodromy's entries are large and its trace near an edge is lost to cancellation:
    # then the region reaches the Hill edge to within that rounding, and says so.
    ends, lost = [], []
    for end, outward in ((lo, -1.0), (hi, 1.0)):
        for rel in (0.0, 1e-12, 1e-10, 1e-8):
            w = end * (1.0 + outward * rel)
            if g(w) <= 0 and (rel == 0.0 or tongue_order(eps_mu, eps_gamma, w) == 0):
                ends.append(w)
                lost.append(False)
                break
        else:
            ends.append(end)
            lost.append(True)
    ws = np.linspace(ends[0], ends[1], int(scan))
    ind = np.array([g(w) for w in ws])
    if not np.any(ind > 0):  # just above threshold: a region narrower than the scan
        k = int(np.argmax(ind))
        if 0 < k < ws.size - 1:
            best = minimize_scalar(lambda w: -g(w), bounds=(ws[k - 1], ws[k + 1]),
                                   method="bounded", options={"xatol": xtol})
            if -best.fun > 0:
                ws = np.array([ws[k - 1], best.x, ws[k + 1]])
                ind = np.array([ind[k - 1], -best.fun, ind[k + 1]])
    out = []
    unstable = np.concatenate([[False], ind > 0, [False]]).astype(int)
    starts = np.flatnonzero(np.diff(unstable) == 1)
    stops = np.flatnonzero(np.diff(unstable) == -1)
    for a, b in zip(starts, stops):  # ind[a:b] > 0
        first, last = a == 0, b == ws.size
        w_minus = float(ws[0]) if first else brentq(g, ws[a - 1], ws[a], xtol=xtol)
        w_plus = float(ws[-1]) if last else brentq(g, ws[b - 1], ws[b], xtol=xtol)
        sides = [s for s, hit in (("lower", first and lost[0]), ("upper", last and lost[1]))
                 if hit]
        note = (f"{' and '.join(sides)} edge at the Hill tongue's: the monodromy's trace is "
                "lost to rounding there (a strong drive)") if sides else ""
        out.append(Region(order, w_minus, w_plus, float(ind[a:b].max()), note))
    return out


def instability_regions(eps_mu: float, eps_gamma: float, orders=(1, 2, 3, 4), *,
                        scan: int = 81, steps: int = DEFAULT_STEPS,
                        xtol: float = 1e-13) -> list[Region]:
    """The damped instability regions of the given orders (1: the principal 2:1 tongue),
    highest w first: each order's Hill tongue is bracketed by its eigenvalue count, the
    Floquet indicator scanned across it and both ends refined by Brent's method."""
    _check(eps_mu, eps_gamma, 2.0, steps)
    if int(scan) != scan or scan < 3:
        raise ValueError(f"scan must be an integer >= 3, got {scan!r}")
    out = []
    for order in sorted(set(orders)):
        lo, hi = undamped_tongue(order, eps_mu, eps_gamma)
        if not math.isnan(lo):
            out += _regions_in(float(eps_mu), float(eps_gamma), order, lo, hi, scan, steps,
                               xtol)
    return out


def tongue_edges(eps_mu: float, eps_gamma: float, *, scan: int = 81,
                 steps: int = DEFAULT_STEPS, xtol: float = 1e-13) -> tuple[float, float]:
    """Edges (w_minus, w_plus) of the principal (2:1) tongue at fixed eps_mu, eps_gamma:
    the damped instability region inside the first tongue of Hill's equation (the one born
    at w = 2; see :func:`instability_regions`). ``(nan, nan)`` below threshold."""
    regions = instability_regions(eps_mu, eps_gamma, (1,), scan=scan, steps=steps, xtol=xtol)
    if not regions:
        return math.nan, math.nan
    best = max(regions, key=lambda r: r.peak)
    return best.w_minus, best.w_plus


def _guard():
    import sys

    from enneper_sym import _cache_guard

    _cache_guard.guard("floquet", _cache_guard.dispatchers_of(sys.modules[__name__]),
                       [__file__, _variational.__file__, *_cache_guard.generated_sources()])


_guard()
