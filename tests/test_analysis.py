"""Analysis: the Methods' free-dynamics fit, regimes, locking and the orientation angle."""

import math

import numpy as np
import pytest

from enneper_sym import analysis


@pytest.mark.parametrize("f0,t_relax", [(6.0, 1 / 6), (3.0, 0.8), (10.0, 0.1)])
def test_free_dynamics_fit_round_trip(f0, t_relax):
    """Simulated underdamped relaxation with noise, sampled like a 1 kHz camera."""
    omega_d = math.sqrt((2 * math.pi * f0) ** 2 - 1 / t_relax**2)
    t = np.arange(0, 4 * t_relax, 1e-3)
    rng = np.random.default_rng(1)
    theta = 0.8 * np.exp(-t / t_relax) * np.cos(omega_d * t + 0.3) + rng.normal(0, 1e-4, t.size)
    fit = analysis.free_dynamics_fit(t, theta)
    assert fit.relaxation_time == pytest.approx(t_relax, rel=0.01)
    assert fit.natural_frequency == pytest.approx(f0, rel=0.01)
    assert fit.damped_frequency == pytest.approx(omega_d / (2 * math.pi), rel=0.01)


def test_free_dynamics_fit_refuses_overdamped_data():
    t = np.linspace(0, 2, 2001)
    with pytest.raises(ValueError, match="underdamped"):
        analysis.free_dynamics_fit(t, np.exp(-t))


def test_regime_criterion():
    t = np.linspace(0, 10, 10001)
    spinning = 2 * np.pi * 0.7 * t + 0.3 * np.sin(5 * t)
    bounded = 2.5 * np.sin(3 * t)  # large but never over the top
    escape = np.where(t < 5, 0.5 * np.sin(3 * t), 2 * np.pi + 0.5 * np.sin(3 * t))
    assert analysis.regime(t, spinning) == "spinning"
    assert analysis.regime(t, bounded) == "bounded"
    assert analysis.over_the_top_crossings(escape) == 1
    assert analysis.regime(t, escape) == "bounded"
    assert analysis.regime(t, -spinning, transient=2.0) == "spinning"


def test_coarse_samples_count_every_turn_and_too_few_are_refused():
    """Sampled every 0.9 s, a rotation at 0.7 turns/s passes over the top between most
    samples, sometimes twice: every multiple of pi passed counts. One sample (or fewer than
    MIN_SAMPLES) after the transient is no measurement: refused, not classified."""
    t = np.arange(0, 10.01, 0.9)
    theta = 2 * np.pi * 0.7 * t
    exact = int(np.floor((theta[-1] + np.pi) / (2 * np.pi)))
    assert analysis.over_the_top_crossings(theta) == exact == 7
    with pytest.raises(analysis.TooFewSamples, match="got 1: shorten time.output_step"):
        analysis.regime(t, theta, transient=9.5)
    with pytest.raises(analysis.TooFewSamples, match="the locking ratio needs at least 10"):
        analysis.locking_ratio(t, theta, 4.0, transient=9.5)
    assert analysis.regime(t, theta, transient=0.0) == "spinning"  # 12 samples


def test_locking_ratio_of_the_paper_formula():
    f = 4.0
    t = np.linspace(0, 5, 5001)
    theta = 2 * np.pi * (f / 2) * 0.5 * t + 0.2 * np.sin(2 * np.pi * f * t)
    ratio, frac = analysis.locking_ratio(t, theta, f)
    assert ratio == pytest.approx(0.5, rel=1e-3) and str(frac) == "1/2"
    assert str(analysis.locking_ratio(t, -theta, f)[1]) == "-1/2"


C, R, R_EDGE = 0.7, 0.12, 0.06


def test_orthographic_silhouette_has_no_orientation():
    _, centroid, cov = analysis.silhouette_moments(np.linspace(0, 3, 7), C, R, R_EDGE)
    scale = cov[:, 0]
    assert np.max(np.abs(cov[:, 0] - cov[:, 1])) <= 1e-13 * scale.max()
    assert np.max(np.abs(cov[:, 2])) <= 1e-13 * scale.max()
    assert np.max(np.abs(centroid)) <= 1e-14


def test_pinhole_silhouette_matches_the_derived_first_order_moment():
    """M2 = 2 pi eps C e^{i theta} with C = c^5 r_e^6 (27 - 9 s^2 - 15 s^4 + 7 s^6) / (54 R)
    (derive/observables.py); the quadrature must agree to O(plate size / H)."""
    s = R_EDGE / R
    closed = C**5 * R_EDGE**6 * (27 - 9 * s**2 - 15 * s**4 + 7 * s**6) / (54 * R)
    theta = np.array([0.0, 0.9, 2.5])
    for H, tol in ((10.0, 1e-2), (1000.0, 1e-4)):
        area, _, cov = analysis.silhouette_moments(theta, C, R, R_EDGE, camera_height=H)
        m2 = area * (cov[:, 0] - cov[:, 1] + 2j * cov[:, 2])
        expected = 2 * np.pi / H * closed * np.exp(1j * theta)
        assert np.max(np.abs(m2 - expected)) <= tol * abs(expected[0])


def test_orientation_turns_at_half_the_bonnet_angle():
    theta = np.linspace(-3, 3, 13)
    angle, ecc = analysis.orientation_angle(theta, C, R, R_EDGE, camera_height=0.4)
    slope = np.polyfit(theta, angle, 1)[0]
    assert slope == pytest.approx(0.5, abs=1e-9)
    assert np.all(ecc > 0.01)


def test_orientation_does_not_depend_on_the_output_grid():
    """paper-spinning (shortened to 4 s) sampled every 1 ms and every 0.25 s: the Bonnet
    angle agrees at the common times and so must the orientation (unwrapping the coarse
    samples used to alias: 0.13 rad against -97.26 rad at 10 s). Each value is the
    silhouette's axis at that Bonnet angle (direct quadrature, modulo pi)."""
    from enneper_sym import engine, scene

    runs = [engine.simulate(scene.load("paper-spinning", ["time.duration=4.0",
                                                          "time.transient=1.0",
                                                          f"time.output_step={step!r}"]))
            for step in (1e-3, 0.25)]
    fine, coarse = runs
    common = np.isin(np.round(fine.t, 9), np.round(coarse.t, 9))
    assert common.sum() == coarse.t.size == 17
    assert np.allclose(fine.theta[common], coarse.theta, rtol=0, atol=1e-9)
    assert np.abs(coarse.theta).max() > 20  # it spins: several turns between coarse samples
    assert np.allclose(fine.observables["orientation"][common],
                       coarse.observables["orientation"], rtol=0, atol=1e-9)
    sheet = coarse.scene.sheet
    total = coarse.theta + sheet.preferred_angle
    _, _, cov = analysis.silhouette_moments(total, sheet.c, sheet.R, sheet.r_edge,
                                            coarse.scene.observables["camera_height"])
    axis = 0.5 * np.arctan2(2 * cov[:, 2], cov[:, 0] - cov[:, 1])
    off = np.angle(np.exp(2j * (coarse.observables["orientation"] - axis))) / 2
    assert np.abs(off).max() < 1e-12


def test_orientation_memory_does_not_grow_with_the_samples():
    """Peak traced allocation (NumPy reports to tracemalloc) of orientation_angle for 2 000
    and 200 000 angles, each building its moments afresh (after a warm-up call, so that
    one-time allocations are not counted): what grows with the samples is the output and a
    few arrays like it, not the quadrature (the old full (samples, n_r, n_phi, 2, 3) arrays
    took ~0.55 MB per sample). Measured 8.6 and 18.6 MB: 53 bytes per sample; asserted
    < 1 kB per sample and < 100 MB."""
    import tracemalloc

    analysis.orientation_angle([0.1], C, R, R_EDGE, camera_height=0.4)
    peaks = []
    for n in (2_000, 200_000):
        theta = np.linspace(-50, 50, n)
        analysis.orientation_of.cache_clear()
        tracemalloc.start()
        analysis.orientation_angle(theta, C, R, R_EDGE, camera_height=0.4)
        peaks.append(tracemalloc.get_traced_memory()[1])
        tracemalloc.stop()
    per_sample = (peaks[1] - peaks[0]) / 198_000
    assert 0 < per_sample < 1024 and max(peaks) < 100 * 2**20, (peaks, per_sample)


def test_isotropic_silhouette_is_refused():
    """Order 2 (three-fold symmetric plate): the second-moment ellipse is a circle, so it
    has no axis (the old unwrapping returned rounding noise)."""
    with pytest.raises(ValueError, match="isotropic"):
        analysis.orientation_angle([0.1, 0.2], C, R, R_EDGE, camera_height=0.4, order=2)
