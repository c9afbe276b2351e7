"""The dipole drive as a Fourier table in theta: the same torque at a fraction of the cost,
with a measured error.

The derivation writes the torque as ``Q(theta, t) = Qc(theta) cos(2 pi f t) + Qs(theta)
sin(2 pi f t)`` (ledger ``magnet.torque_harmonics``), Qc and Qs smooth and 2 pi periodic in
theta (the associate family is): their Fourier series converge geometrically. A table holds
the first K harmonics of both, computed by an FFT of the generated kernel
``dipole_torque_harmonics`` on M equispaced angles (M doubled until the top quarter of the
spectrum is negligible against the tolerance), with K the smallest truncation whose error

    max over theta of |(Qc, Qs)_table - (Qc, Qs)_exact| / max over theta of |(Qc, Qs)_exact|

(|.| the Euclidean norm of the pair: the largest error of Q over all t at that theta,
relative to the largest |Q|) is at most the tolerance on a check grid of CHECK_POINTS
angles halfway between FFT samples (so aliasing is measured, not hidden), at least 16 per
wavelength of the highest harmonic the samples hold. The error a table reports is that
maximum measured with the compiled evaluator itself.

Evaluation (:func:`tabulated_harmonics`, the pendulum's ``drive_table`` effect): one sine
and cosine of theta and Clenshaw's recurrence over the K harmonics, then the generated
``torque_of_harmonics`` for the time dependence.

Layout of a table array (the ``drive_table`` effect): ``(f, K, row_0, ..., row_K)`` with
``row_k = (a_k, b_k, c_k, e_k)``: ``Qc = sum a_k cos k theta + b_k sin k theta``, ``Qs =
sum c_k cos k theta + e_k sin k theta`` (N m).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np

from enneper_sym.generated import magnet as _normal
from enneper_sym.generated import magnet_radial as _radial

HEAD = 2  # f, K
ROW = 4  # a_k, b_k, c_k, e_k
CHECK_POINTS = 4096
FIRST_SAMPLES = 64
MAX_SAMPLES = 2**14
#: Tolerances the scene accepts: below ~1e-13 the table's own rounding (Clenshaw over K
#: terms, the kernel's samples) is what one measures.
TOLERANCE_RANGE = (1e-13, 0.1)


class TableError(ValueError):
    """The tolerance cannot be reached with the harmonics the samples resolve."""


@dataclass(frozen=True)
class Table:
    """A drive table: the effect array (frequency ``f`` in its first entry) and its error."""

    array: np.ndarray
    harmonics: int
    samples: int
    error: float  # measured, relative (see the module doc)
    tolerance: float

    def at(self, f: float) -> np.ndarray:
        """The effect array for drive frequency ``f`` (the table does not depend on it)."""
        out = self.array.copy()
        out[0] = f
        return out

    def note(self) -> str:
        return (f"drive tabulated: {self.harmonics} harmonics in theta (from {self.samples} "
                f"samples), measured torque error {self.error:.2g} of max |Q| (tolerance "
                f"{self.tolerance:g})")


@numba.njit(cache=True, error_model="numpy")
def tabulated_harmonics(theta, table):
    """(Qc, Qs) at theta from a table (layout in the module doc): Clenshaw's recurrence."""
    x = math.cos(theta)
    y = math.sin(theta)
    two_x = 2.0 * x
    u1 = u2 = v1 = v2 = p1 = p2 = q1 = q2 = 0.0
    for k in range(int(table[1]), 0, -1):
        j = HEAD + ROW * k
        u0 = table[j] + two_x * u1 - u2
        v0 = table[j + 1] + two_x * v1 - v2
        p0 = table[j + 2] + two_x * p1 - p2
        q0 = table[j + 3] + two_x * q1 - q2
        u2, u1, v2, v1, p2, p1, q2, q1 = u1, u0, v1, v0, p1, p0, q1, q0
    return (table[HEAD] + x * u1 - u2 + y * v1,
            table[HEAD + 2] + x * p1 - p2 + y * q1)


@numba.njit(cache=True, error_model="numpy")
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


def _spectrum(values: np.ndarray) -> np.ndarray:
    """Rows (a_k, b_k, c_k, e_k), k = 0 .. M/2 - 1, of samples (M, 2) at 2 pi j / M."""
    m = values.shape[0]
    coef = np.fft.rfft(values, axis=0) / m
    rows = np.empty((m // 2, ROW))
    rows[:, 0::2] = 2.0 * coef[: m // 2].real
    rows[:, 1::2] = -2.0 * coef[: m // 2].imag
    rows[0, 0::2] = coef[0].real
    rows[0, 1::2] = 0.0
    return rows


def build(p, moment: str, tolerance: float) -> Table:
    """The table of the drive with kernel parameters ``p`` (``DIPOLE_TORQUE_P``; its ``f``
    entry is kept) meeting ``tolerance`` (relative, see the module doc)."""
    lo, hi = TOLERANCE_RANGE
    if not lo <= tolerance <= hi:
        raise TableError(f"tolerance {tolerance:g} outside [{lo:g}, {hi:g}]")
    p = np.ascontiguousarray(p, dtype=np.float64)
    samples = FIRST_SAMPLES
    while True:
        values = exact_harmonics(2 * np.pi * np.arange(samples) / samples, p, moment)
        rows = _spectrum(values)
        scale = float(np.max(np.hypot(values[:, 0], values[:, 1])))
        if np.max(np.abs(rows[samples // 4:])) <= 1e-2 * tolerance * scale \
                or samples >= MAX_SAMPLES:
            break
        samples *= 2
    n = max(CHECK_POINTS, 16 * (samples // 2))
    check = 2 * np.pi * (np.arange(n) + 0.5) / n  # halfway between the samples' angles
    exact = exact_harmonics(check, p, moment)
    scale = float(np.max(np.hypot(exact[:, 0], exact[:, 1])))
    if scale == 0.0:  # no moment, no torque
        return Table(np.concatenate(([p[0], 0.0], np.zeros(ROW))), 0, samples, 0.0, tolerance)
    # The partial sums on the check grid by inverse FFTs: g_j = Re sum_k C_k e^{i k theta_j},
    # C_k = a_k - i b_k, theta_j = 2 pi (j + 1/2) / n (irfft's weights: n for k = 0, n/2).
    weights = np.full(rows.shape[0], n / 2)
    weights[0] = n
    spectrum = np.zeros((n // 2 + 1, 2), dtype=complex)
    best = np.inf
    for K in range(rows.shape[0]):
        spectrum[K] = (weights[K] * np.exp(1j * np.pi * K / n)
                       * (rows[K, 0::2] - 1j * rows[K, 1::2]))
        partial = np.fft.irfft(spectrum, n=n, axis=0)
        error = float(np.max(np.hypot(*(partial - exact).T))) / scale
        best = min(best, error)
        if error <= tolerance:
            array = np.concatenate(([p[0], float(K)], rows[:K + 1].ravel()))
            error = measured_error(array, exact, scale, check)
            if error <= tolerance:
                return Table(array, K, samples, error, tolerance)
    raise TableError(f"the drive's torque cannot be tabulated to {tolerance:g} with "
                     f"{samples} samples in theta (best {best:.2g})")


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
