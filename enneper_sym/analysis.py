"""Analysis of trajectories: regime, phase locking, the Methods' free-dynamics fit, and the
orientation angle the experiment measured."""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from fractions import Fraction

import numba
import numpy as np

from . import camera, geometry

# Criterion for "spinning": after the transient the Bonnet angle goes over the top
# (crosses an odd multiple of pi) at least this many times. One crossing is an escape
# into the next well, not a rotation.
SPINNING_CROSSINGS = 2
# The regime and the locking ratio are read off the samples after the transient: fewer
# than this many is not a measurement (one sample has no motion; a handful aliases).
MIN_SAMPLES = 10


class TooFewSamples(ValueError):
    """Not enough samples after the transient to classify the motion."""


def _after_transient(t, theta, transient, what):
    t, theta = np.asarray(t, float), np.asarray(theta, float)
    keep = t >= transient
    n = int(np.count_nonzero(keep))
    if n < MIN_SAMPLES:
        raise TooFewSamples(f"{what} needs at least {MIN_SAMPLES} samples after the transient "
                            f"(t >= {transient:g} s), got {n}: shorten time.output_step or "
                            "time.transient")
    return t[keep], theta[keep]


def over_the_top_crossings(theta) -> int:
    """How many times theta crosses an odd multiple of pi (every multiple passed between
    two samples counts: a spinning trajectory sampled coarsely is not undercounted)."""
    sector = np.floor((np.asarray(theta) + np.pi) / (2 * np.pi))
    return int(np.abs(np.diff(sector)).sum())


def regime(t, theta, transient=0.0) -> str:
    """'spinning' if the sampled theta goes over the top at least SPINNING_CROSSINGS times
    after the transient, else 'bounded'. Raises TooFewSamples below MIN_SAMPLES samples
    after it. (A simulation counts the crossings themselves: :func:`regime_of_crossings`.)"""
    _, theta = _after_transient(t, theta, transient, "the regime")
    return "spinning" if over_the_top_crossings(theta) >= SPINNING_CROSSINGS else "bounded"


def regime_of_crossings(t_crossings, transient=0.0) -> str:
    """The regime from the times theta crossed an odd multiple of pi (the integrators'
    ``over_top`` event, located on the solution itself): no output grid can alias it."""
    after = int(np.count_nonzero(np.asarray(t_crossings) >= transient))
    return "spinning" if after >= SPINNING_CROSSINGS else "bounded"


@numba.njit(cache=True, error_model="numpy")
def least_squares_slope(t, y):
    """The least-squares slope of y(t) (centred sums; the sweep engine and single runs
    share it, so they agree bit for bit)."""
    n = t.shape[0]
    t_mean = 0.0
    y_mean = 0.0
    for i in range(n):
        t_mean += t[i]
        y_mean += y[i]
    t_mean /= n
    y_mean /= n
    sty = 0.0
    stt = 0.0
    for i in range(n):
        sty += (t[i] - t_mean) * (y[i] - y_mean)
        stt += (t[i] - t_mean) ** 2
    return sty / stt


def locking_fraction(ratio, max_denominator=8) -> Fraction:
    """The nearest fraction n/m with m <= max_denominator to a locking ratio."""
    return Fraction(abs(ratio)).limit_denominator(max_denominator) * (1 if ratio >= 0 else -1)


def locking_ratio(t, theta, drive_frequency, transient=0.0, max_denominator=8):
    """The paper's n/m in theta(t) = 2 pi (f/2) (n/m) t: the mean angular velocity of the
    Bonnet angle after the transient (least squares) over pi f, and its nearest fraction
    with a small denominator. Returns (ratio, Fraction). Raises TooFewSamples below
    MIN_SAMPLES samples after the transient."""
    t, theta = _after_transient(t, theta, transient, "the locking ratio")
    slope = least_squares_slope(np.ascontiguousarray(t), np.ascontiguousarray(theta))
    ratio = slope / (math.pi * drive_frequency)
    return ratio, locking_fraction(ratio, max_denominator)


@dataclass(frozen=True)
class FreeFit:
    """The Methods' estimates from the peaks of an underdamped relaxation."""

    peak_times: np.ndarray
    peak_values: np.ndarray
    relaxation_time: float  # s, from an exponential fit to the peaks
    damped_frequency: float  # Hz, N / (T_last - T_first)
    natural_frequency: float  # Hz, from f_D and t_relax: omega_0^2 = omega_D^2 + 1/t_relax^2


def free_dynamics_fit(t, theta, equilibrium=0.0) -> FreeFit:
    """Materials and Methods: the times T_n of the peaks of delta theta, an exponential fit of
    delta theta(T_n) = A exp(-T_n / t_relax), f_D = N / (T_last - T_first) with N the number
    of periods between the first and last peak, and f_0 from the definition of f_D.

    A peak is the maximum of one positive half-cycle (between zero crossings of delta theta),
    so noise cannot add peaks; half-cycles shorter than a quarter of the median (noise near a
    crossing) are dropped. Peak times are refined by a parabola through three samples.
    """
    t, x = np.asarray(t, float), np.asarray(theta, float) - equilibrium
    crossings = np.flatnonzero(np.diff(np.signbit(x)))
    lobes = [(a + 1, b + 1) for a, b in zip(crossings[:-1], crossings[1:]) if x[a + 1] > 0]
    if lobes:
        length = np.median([b - a for a, b in lobes])
        lobes = [(a, b) for a, b in lobes if b - a >= 0.25 * length]
    i = np.array([a + int(np.argmax(x[a:b])) for a, b in lobes], dtype=int)
    i = i[(i > 0) & (i < x.size - 1)]
    if i.size < 3:
        raise ValueError(f"need at least 3 peaks for the fit, found {i.size}: "
                         "is the motion underdamped?")
    y0, y1, y2 = x[i - 1], x[i], x[i + 1]
    shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    dt = t[i + 1] - t[i]
    times = t[i] + shift * dt
    values = y1 - 0.25 * (y0 - y2) * shift
    slope, _ = np.polyfit(times, np.log(values), 1)
    t_relax = -1.0 / slope
    f_d = (times.size - 1) / (times[-1] - times[0])
    f_0 = math.sqrt(f_d**2 + (1.0 / (2 * math.pi * t_relax)) ** 2)
    return FreeFit(times, values, t_relax, f_d, f_0)


def _silhouette_grid(r_edge, n_r=32, n_phi=96):
    nodes, weights = np.polynomial.legendre.leggauss(n_r)
    r = 0.5 * r_edge * (nodes + 1)
    wr = 0.5 * r_edge * weights
    phi = np.arange(n_phi) * (2 * np.pi / n_phi)
    return r[:, None], phi[None, :], wr[:, None] * (2 * np.pi / n_phi)


class CameraBelowPlate(ValueError):
    """The pinhole is not above every point of the plate."""


class FoldedSilhouette(ValueError):
    """The top view of the plate folds over itself: no simple projection."""


class IsotropicSilhouette(ValueError):
    """The silhouette's second-moment ellipse is a circle: it has no axis."""


# Bonnet angles per block in the silhouette quadrature: the arrays of one block are
# (block, n_r, n_phi, 2, 3) floats (~2.4 MB per angle at the default grid, so ~40 MB), and
# nothing larger is ever held, whatever the number of angles.
MOMENT_BLOCK = 16


def silhouette_moments(theta, c, R, r_edge, camera_height=None, order=1, n_r=32, n_phi=96):
    """Area, centroid (x, y) and covariance (xx, yy, xy) of the plate's top-view silhouette
    for each Bonnet angle in ``theta``.

    The silhouette is the projection of the plate onto the horizontal plane, orthographic or
    through a pinhole camera at ``camera_height`` above the mount (:mod:`camera`); its
    moments are quadratures of the projected area element |det d(x', y')/d(r, phi)|
    (Gauss–Legendre in r, periodic in phi), valid while the projection does not fold
    (checked). Evaluated in blocks of MOMENT_BLOCK angles.
    """
    theta = np.atleast_1d(np.asarray(theta, float))
    grid = _silhouette_grid(r_edge, n_r, n_phi)
    parts = [_moments_block(theta[i:i + MOMENT_BLOCK], grid, c, R, camera_height, order)
             for i in range(0, theta.size, MOMENT_BLOCK)]
    area, centroid, cov = (np.concatenate(p) for p in zip(*parts)) if parts else \
        (np.empty(0), np.empty((0, 2)), np.empty((0, 3)))
    return area, centroid, cov


def _moments_block(theta, grid, c, R, camera_height, order):
    r, phi, w = grid
    th = theta[:, None, None]
    X = geometry.surface(r, phi, th, c, R, order=order)
    T = geometry.tangents(r, phi, th, c, R, order=order)
    if camera_height is not None and np.any(X[..., 2] >= camera_height):
        raise CameraBelowPlate(f"the camera ({camera_height:g} m) is not above the plate "
                               f"(which reaches z = {X[..., 2].max():.3g} m)")
    # Jacobian of the image (s x, s y) with respect to (r, phi).
    jx, jy = camera.projected_tangents(X, T, camera_height)
    det = jx[..., 0] * jy[..., 1] - jx[..., 1] * jy[..., 0]
    if np.any(det > 0) and np.any(det < 0):
        raise FoldedSilhouette("the top view folds over: its silhouette is not a simple "
                               "projection")
    weight = np.abs(det) * w
    image = camera.project(X, camera_height)
    xp, yp = image[..., 0], image[..., 1]
    area = weight.sum(axis=(1, 2))
    mx, my = (weight * xp).sum(axis=(1, 2)) / area, (weight * yp).sum(axis=(1, 2)) / area
    dx, dy = xp - mx[:, None, None], yp - my[:, None, None]
    cov = [(weight * a * b).sum(axis=(1, 2)) / area for a, b in ((dx, dx), (dy, dy), (dx, dy))]
    return area, np.stack([mx, my], -1), np.stack(cov, -1)


# The orientation on a periodic grid of one turn of the Bonnet angle: start with this many
# angles, double until the trigonometric interpolant's highest harmonics are below
# ORIENTATION_TOL of the moments' scale (and ORIENTATION_TOL rad for the phase) (the moments are analytic in theta), at most 4096.
ORIENTATION_GRID = 64
ORIENTATION_TOL = 1e-12
ORIENTATION_SAMPLES_BLOCK = 8192


class Orientation:
    """The silhouette's second moments and its orientation as functions of the Bonnet
    angle alone, from one period (2 pi) of them: the moments are 2 pi periodic in theta,
    the axis angle psi = atan2(2 cxy, cxx - cyy) / 2 winds by k pi per period, so
    psi - k theta / 2 and the moments are smooth periodic functions, interpolated
    trigonometrically (spectrally accurate); psi is unwrapped on the fine grid, never on
    the samples, so it does not depend on how a trajectory is sampled."""

    def __init__(self, c, R, r_edge, camera_height=None, order=1):
        n = ORIENTATION_GRID
        while True:
            grid = 2 * np.pi * np.arange(n) / n
            _, _, cov = silhouette_moments(grid, c, R, r_edge, camera_height, order)
            spread = np.hypot(cov[:, 0] - cov[:, 1], 2 * cov[:, 2])
            if np.any(spread <= 1e-9 * (cov[:, 0] + cov[:, 1])):
                where = grid[int(np.argmin(spread))]
                raise IsotropicSilhouette(f"the silhouette is isotropic (at a Bonnet angle "
                                 f"{where:.3g} rad): its orientation angle is undefined")
            phase = np.unwrap(np.arctan2(2 * cov[:, 2], cov[:, 0] - cov[:, 1]))
            closing = np.arctan2(2 * cov[0, 2], cov[0, 0] - cov[0, 1])
            step = phase[-1] + np.angle(np.exp(1j * (closing - phase[-1])))  # phase at 2 pi
            self.winding = int(round((step - phase[0]) / (2 * np.pi)))
            periodic = np.column_stack([cov, phase - self.winding * grid])
            self.coefficients = np.fft.rfft(periodic, axis=0) / n
            tail = np.abs(self.coefficients[-max(2, n // 16):]).max(axis=0)
            scale = np.array([*[np.abs(cov).max()] * 3, 1.0])  # moments; the phase in rad
            if np.all(tail <= ORIENTATION_TOL * scale):
                break
            if n >= 4096:
                raise ValueError("the silhouette's moments are not resolved by 4096 Bonnet "
                                 "angles per turn")
            n *= 2
        self.n = n

    def _periodic(self, theta):
        """The four periodic parts (cxx, cyy, cxy, phase - k theta) at the angles theta."""
        k = np.arange(self.coefficients.shape[0])
        weights = np.full(k.size, 2.0)
        weights[0] = 1.0
        if self.n % 2 == 0:
            weights[-1] = 1.0  # the Nyquist harmonic counts once
        out = np.empty((theta.size, 4))
        for i in range(0, theta.size, ORIENTATION_SAMPLES_BLOCK):
            block = theta[i:i + ORIENTATION_SAMPLES_BLOCK]
            modes = np.exp(1j * np.outer(block, k)) * weights
            out[i:i + block.size] = (modes @ self.coefficients).real
        return out

    def __call__(self, theta):
        """(orientation angle psi (rad), eccentricity 1 - minor/major axis) at theta."""
        theta = np.asarray(theta, float)
        parts = self._periodic(theta.ravel())
        cxx, cyy, cxy, periodic_phase = parts.T
        angle = 0.5 * (periodic_phase + self.winding * theta.ravel())
        spread = np.hypot(cxx - cyy, 2 * cxy)
        major, minor = 0.5 * (cxx + cyy + spread), 0.5 * (cxx + cyy - spread)
        ecc = 1 - np.sqrt(np.maximum(minor, 0) / major)
        return angle.reshape(theta.shape), ecc.reshape(theta.shape)


@functools.lru_cache(maxsize=8)
def orientation_of(c, R, r_edge, camera_height=None, order=1) -> Orientation:
    """The :class:`Orientation` of one plate and camera (built once: checking a scene
    before it runs and computing its observable share it). Raises CameraBelowPlate,
    FoldedSilhouette or IsotropicSilhouette over any Bonnet angle."""
    return Orientation(c, R, r_edge, camera_height, order)


def orientation_angle(theta, c, R, r_edge, camera_height=None, order=1):
    """The experiment's orientation angle (rad): the major axis of the second-moment ellipse
    of the top-view silhouette, continuous in ``theta`` (see :class:`Orientation`: it does
    not depend on the sampling of ``theta``, and memory stays a few arrays of its size).
    Returns (angle, eccentricity 1 - minor/major axis); eccentricity zero means the
    orientation is undefined, as it is for the orthographic view (ledger:
    observables.orthographic_isotropic)."""
    return orientation_of(float(c), float(R), float(r_edge),
                          None if camera_height is None else float(camera_height),
                          int(order))(theta)


def surface_moments(X, faces, camera_height=None):
    """Area, centroid (x, y) and covariance (xx, yy, xy) of the top-view silhouette of a
    triangulated surface, lab vertex positions ``X`` (..., N, 3), for each leading index.

    The central projection of a flat triangle is the triangle of its projected vertices, so
    the moments are the projected triangles' exact ones (int x x^T dA = A/12 (sum v v^T +
    s s^T), s the vertex sum), valid while the projection does not fold (checked: all signed
    areas of one sign). The polyhedral counterpart of :func:`silhouette_moments`."""
    X = np.asarray(X, float)
    if camera_height is not None and np.any(X[..., 2] >= camera_height):
        raise CameraBelowPlate(f"the camera ({camera_height:g} m) is not above the plate "
                               f"(which reaches z = {X[..., 2].max():.3g} m)")
    p = camera.project(X, camera_height)[..., faces, :]  # (..., M, 3, 2)
    e1, e2 = p[..., 1, :] - p[..., 0, :], p[..., 2, :] - p[..., 0, :]
    signed = 0.5 * (e1[..., 0] * e2[..., 1] - e1[..., 1] * e2[..., 0])
    if np.any(signed > 0) and np.any(signed < 0):
        raise FoldedSilhouette("the top view folds over: its silhouette is not a simple "
                               "projection")
    a = np.abs(signed)
    area = a.sum(-1)
    s = p.sum(-2)
    centroid = (a[..., None] * s).sum(-2) / (3 * area[..., None])
    pairs = ((0, 0), (1, 1), (0, 1))
    second = np.stack([(a * ((p[..., i] * p[..., j]).sum(-1) + s[..., i] * s[..., j])).sum(-1)
                       for i, j in pairs], -1) / (12 * area[..., None])
    cov = second - np.stack([centroid[..., i] * centroid[..., j] for i, j in pairs], -1)
    return area, centroid, cov


def surface_orientation(X, faces, camera_height, start=0.0):
    """The orientation angle (rad) of a triangulated surface's silhouette at each leading
    index of ``X`` (T, N, 3): its second-moment ellipse's major axis, unwrapped (pi-periodic)
    along the series from the branch nearest ``start`` (e.g. :func:`orientation_angle` of
    the Bonnet angle fitted to the first configuration)."""
    _, _, cov = surface_moments(X, faces, camera_height)
    cov = np.atleast_2d(cov)
    doubled = np.unwrap(np.arctan2(2 * cov[:, 2], cov[:, 0] - cov[:, 1]))
    angle = 0.5 * doubled
    return angle + np.pi * np.round((start - angle[0]) / np.pi)
