"""Linear stability of the fixed-step methods, from their tableau data.

A fixed step h is stable on the linear test problem y' = lambda y when the method's
amplification |R(h lambda)| <= 1. For a Runge-Kutta tableau (c, A, b),
R(z) = 1 + z b^T (I - z A)^{-1} 1 (Hairer & Wanner II, Sec. IV.2). A kick-drift-kick
splitting applies only to conservative oscillations q'' = -omega^2 q: one step is a linear
map of unit determinant in (q, q'/omega), stable while |trace| <= 2 (x = omega h). Both are
computed from the records in :mod:`._tableaus`, so a method's limit is the method's own:
classical RK4 is stable on the imaginary axis up to |h omega| = 2 sqrt 2, velocity Verlet up to
2, the Yoshida/Forest-Ruth triple jump up to about 1.57.
"""

from __future__ import annotations

import numpy as np

from ._tableaus import ExplicitRK, Splitting


def amplification(tab: ExplicitRK, z: complex) -> complex:
    """R(z) of an explicit RK tableau (its stages, without the FSAL row)."""
    s = tab.stages
    a = tab.a[:s, :s]
    stage = np.linalg.solve(np.eye(s) - z * a, np.ones(s))
    return complex(1 + z * (tab.b @ stage))


def splitting_trace(scheme: Splitting, x: float) -> float:
    """tr M of one kick-drift-kick step on q'' = -omega^2 q at x = omega h."""
    m = np.eye(2)
    for j in range(scheme.drift.shape[0]):
        m = np.array([[1.0, 0.0], [-scheme.kick[j] * x, 1.0]]) @ m
        m = np.array([[1.0, scheme.drift[j] * x], [0.0, 1.0]]) @ m
    m = np.array([[1.0, 0.0], [-scheme.kick[-1] * x, 1.0]]) @ m
    return float(np.trace(m))


def stable(method_record, z: complex) -> bool:
    """Whether a step of the method is stable at z = h lambda (a splitting: z = i omega h)."""
    if isinstance(method_record, Splitting):
        return z.real == 0.0 and abs(splitting_trace(method_record, abs(z.imag))) <= 2.0
    return abs(amplification(method_record, z)) <= 1.0 + 1e-12


def imaginary_limit(method_record, top: float = 10.0) -> float:
    """The largest x such that the method is stable at every i s, 0 <= s <= x (a scan at
    steps of 1e-3, then bisection to 1e-12)."""
    grid = np.arange(1, int(top / 1e-3) + 1) * 1e-3
    bad = next((x for x in grid if not stable(method_record, 1j * x)), None)
    if bad is None:
        return top
    lo, hi = bad - 1e-3, bad
    while hi - lo > 1e-12:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if stable(method_record, 1j * mid) else (lo, mid)
    return lo
