"""The dipole drive as a table in theta: the same torque at a fraction of the cost, with a
measured error.

The derivation writes the torque as ``Q(theta, t) = Qc(theta) cos(2 pi f t) + Qs(theta)
sin(2 pi f t)`` (ledger ``magnet.torque_harmonics``), Qc and Qs smooth and 2 pi periodic in
theta (the associate family is). A table holds both as piecewise polynomials of degree
DEGREE on M equal intervals of [0, 2 pi): on each, the interpolant of the generated kernel
``dipole_torque_harmonics`` at the DEGREE + 1 Chebyshev points of the second kind (the
interval's ends among them, so the table is continuous), stored as monomial coefficients
in the interval's variable x in [-1, 1]. M is the smallest power of two (from MIN_INTERVALS)
whose error

    max over theta of |(Qc, Qs)_table - (Qc, Qs)_exact| / max over theta of |(Qc, Qs)_exact|

(|.| the Euclidean norm of the pair: the largest error of Q over all t at that theta,
relative to the largest |Q|), measured with the compiled evaluator on CHECK_PER_INTERVAL
equispaced angles per interval (at least CHECK_POINTS in all), is at most the tolerance.
The error a table reports is that maximum. (A Fourier series in theta converges as fast,
~2.8x per harmonic here, but its evaluation costs one sine and cosine plus ~2.5 ns a
harmonic, 80 ns for the ~23 harmonics of 1e-9; a polynomial piece costs ~12 ns.)

Evaluation (:func:`tabulated_harmonics`, the pendulum's ``drive_table`` effect): the
interval of theta (a power of two: a mask, whatever the turns), Horner's rule for both
functions, then the generated ``torque_of_harmonics`` for the time dependence. The degree is
the compiled constant DEGREE (a table of another is refused, ``equation``), so the loops
unroll, and M / (2 pi) is M times 1 / (2 pi) (the same double for M a power of two): a third
of the time of the loops over a degree read from the table (12 ns against 36 ns an
evaluation on a 2 GHz core), the same bits (the 100 x 100 phase diagram's every step count).

Layout of a table array (the ``drive_table`` effect): ``(f, M, DEGREE, then for each
interval i and each of Qc, Qs the coefficients c_0 .. c_DEGREE)`` (N m) with ``x = 2 (u -
i) - 1``, ``u = theta M / (2 pi)``.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numba
import numpy as np

from enneper_sym.generated import magnet as _normal
from enneper_sym.generated import magnet_radial as _radial

HEAD = 3  # f, M, degree
DEGREE = 7
_INV_TWO_PI = 1.0 / (2.0 * math.pi)
MIN_INTERVALS = 8
MAX_INTERVALS = 2**14
CHECK_PER_INTERVAL = 64
CHECK_POINTS = 4096
#: Tolerances the scene accepts: below ~1e-13 the table's own rounding is what one
#: measures.
TOLERANCE_RANGE = (1e-13, 0.1)


def table_size(intervals: int) -> int:
    return HEAD + intervals * 2 * (DEGREE + 1)


class TableError(ValueError):
    """The tolerance cannot be reached with the harmonics the samples resolve."""


@dataclass(frozen=True)
class Table:
    """A drive table: the effect array (frequency ``f`` in its first entry) and its error."""

    array: np.ndarray
    intervals: int
    error: float  # measured, relative (see the module doc)
    tolerance: float

    def at(self, f: float) -> np.ndarray:
        """The effect array for drive frequency ``f`` (the table does not depend on it)."""
        out = self.array.copy()
        out[0] = f
        return out

    def note(self) -> str:
        return (f"drive tabulated: {self.intervals} polynomial pieces of degree "
                f"{int(self.array[2])} in theta, measured torque error {self.error:.2g} of "
                f"max |Q| (tolerance {self.tolerance:g})")


# Called every evaluation with the table array: compiled without reference counting (an
# atomic operation per array per call otherwise, see enneper_sym.integrators._core), and
# with fused multiply-adds (the error it reports is measured with this very code).
@numba.njit(cache=True, error_model="numpy", _nrt=False, fastmath={"contract"})
def tabulated_harmonics(theta, table):
    """(Qc, Qs) at theta from a table (layout in the module doc)."""
    m = table[1]
    u = theta * (m * _INV_TWO_PI)
    whole = math.floor(u)
    x = 2.0 * (u - whole) - 1.0
    base = HEAD + (int(whole) & (int(m) - 1)) * 2 * (DEGREE + 1)  # m is a power of two
    q_cos = table[base + DEGREE]
    q_sin = table[base + 2 * DEGREE + 1]
    for k in range(DEGREE - 1, -1, -1):
        q_cos = q_cos * x + table[base + k]
        q_sin = q_sin * x + table[base + DEGREE + 1 + k]
    return q_cos, q_sin


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def tabulated_torque(theta, t, table):
    """Q(theta, t) (N m) from a table."""
    q_cos, q_sin = tabulated_harmonics(theta, table)
    return _normal.torque_of_harmonics(t, table[0], q_cos, q_sin)


@numba.njit(cache=True, error_model="numpy")
def _tabulated_array(theta, table, out):
    for i in range(theta.shape[0]):
        out[i, 0], out[i, 1] = tabulated_harmonics(theta[i], table)


def exact_harmonics(theta, p, moment="normal") -> np.ndarray:
    """(Qc, Qs) of the generated kernel at the angles ``theta``: shape (n, 2).

    ``p``: the kernel's parameter vector (``DIPOLE_TORQUE_P``); moment "normal" or
    "radial" (the sheet magnet's moment direction)."""
    theta = np.ascontiguousarray(theta, dtype=np.float64)
    out = np.empty((theta.size, 2))
    kernel = _normal if moment == "normal" else _radial
    kernel.dipole_torque_harmonics_array(theta, np.ascontiguousarray(p, dtype=np.float64),
                                         out)
    return out


@functools.cache
def _interpolation(degree: int):
    """(the Chebyshev points of the second kind on [-1, 1], the Vandermonde matrix of the
    Chebyshev polynomials there, the matrix whose column k is T_k in powers of x): the same
    for every table of a degree, so built once (most of a table's cost otherwise)."""
    from numpy.polynomial import chebyshev

    x = np.cos(np.pi * np.arange(degree + 1) / degree)
    to_monomial = np.zeros((degree + 1, degree + 1))
    for k in range(degree + 1):
        power = chebyshev.cheb2poly(np.eye(degree + 1)[k])
        to_monomial[:power.size, k] = power
    return x, chebyshev.chebvander(x, degree), to_monomial


def _pieces(p, moment, intervals) -> np.ndarray:
    """Monomial coefficients (intervals, 2, DEGREE + 1) of the interpolants at the Chebyshev
    points of the second kind of each interval (the degree the evaluator is compiled for)."""
    x, vander, to_monomial = _interpolation(DEGREE)
    theta = (np.arange(intervals)[:, None] + 0.5 * (x[None, :] + 1)) * (2 * np.pi / intervals)
    values = exact_harmonics(theta.ravel(), p, moment).reshape(intervals, DEGREE + 1, 2)
    cheb = np.linalg.solve(vander, values.transpose(1, 0, 2).reshape(DEGREE + 1, -1))
    return (to_monomial @ cheb).reshape(DEGREE + 1, intervals, 2).transpose(1, 2, 0)


def build(p, moment: str, tolerance: float) -> Table:
    """The table of the drive with kernel parameters ``p`` (``DIPOLE_TORQUE_P``; its ``f``
    entry is kept) meeting ``tolerance`` (relative, see the module doc)."""
    lo, hi = TOLERANCE_RANGE
    if not lo <= tolerance <= hi:
        raise TableError(f"tolerance {tolerance:g} outside [{lo:g}, {hi:g}]")
    p = np.ascontiguousarray(p, dtype=np.float64)
    intervals, best, n = MIN_INTERVALS, np.inf, 0
    while intervals <= MAX_INTERVALS:
        if n < CHECK_PER_INTERVAL * intervals or n == 0:  # a finer check grid
            n = max(CHECK_POINTS, CHECK_PER_INTERVAL * intervals)
            check = 2 * np.pi * (np.arange(n) + 0.5) / n
            exact = exact_harmonics(check, p, moment)
            scale = float(np.max(np.hypot(exact[:, 0], exact[:, 1])))
        array = np.concatenate(([p[0], float(intervals), float(DEGREE)],
                                _pieces(p, moment, intervals).ravel()))
        if scale == 0.0:  # no moment, no torque
            return Table(array, intervals, 0.0, tolerance)
        error = measured_error(array, exact, scale, check)
        if error <= tolerance:
            return Table(array, intervals, error, tolerance)
        best = min(best, error)
        intervals *= 2
    raise TableError(f"the drive's torque cannot be tabulated to {tolerance:g} with "
                     f"{MAX_INTERVALS} pieces in theta (best {best:.2g})")


def measured_error(array, exact, scale, check) -> float:
    """max |(Qc, Qs)_table - exact| / scale over the angles ``check``, by the compiled
    evaluator."""
    got = np.empty((check.size, 2))
    _tabulated_array(check, array, got)
    return float(np.max(np.hypot(*(got - exact).T)) / scale)


def _guard():
    import sys

    from enneper_sym import _cache_guard

    _cache_guard.guard("drive_table", _cache_guard.dispatchers_of(sys.modules[__name__]),
                       [__file__, *_cache_guard.generated_sources()])


_guard()
