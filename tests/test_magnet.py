"""Dipole drive: the generated energy against the dipole formula typed here in numpy, the
torque kernel against central finite differences of the energy."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from enneper_sym import drive
from enneper_sym.generated import magnet as gen
from enneper_sym.generated import magnet_radial as gen_radial

MU0 = 1.25663706212e-6


def surface(r, phi, theta, c, R):
    """Constrained Bonnet motion R_z(theta) X(theta) of the n = 1 plate (theta total)."""
    x = c * r * np.cos(phi + theta) - c * r**3 / (3 * R**2) * np.cos(theta + 3 * phi)
    y = -c * r * np.sin(phi + theta) - c * r**3 / (3 * R**2) * np.sin(theta + 3 * phi)
    z = c * r**2 / R * np.cos(theta + 2 * phi)
    ct, st_ = np.cos(theta), np.sin(theta)
    return np.array([ct * x - st_ * y, st_ * x + ct * y, z])


def tangents(r, phi, theta, c, R, h=1e-6):
    xr = (surface(r + h, phi, theta, c, R) - surface(r - h, phi, theta, c, R)) / (2 * h)
    xp = (surface(r, phi + h, theta, c, R) - surface(r, phi - h, theta, c, R)) / (2 * h)
    return xr, xp


def dipole_energy(m1, m2, s, mu0=MU0):
    s_norm = np.linalg.norm(s)
    s_hat = s / s_norm
    return mu0 / (4 * np.pi * s_norm**3) * (m1 @ m2 - 3 * (m1 @ s_hat) * (m2 @ s_hat))


def reference_energy(theta, t, f, r_m, phi_m, theta_bar, c, R, d, m1, m2, plane, moment):
    total = theta_bar + theta
    p = surface(r_m, phi_m, total, c, R)
    xr, xp = tangents(r_m, phi_m, total, c, R)
    if moment == "normal":
        n = np.cross(xr, xp)
    else:
        n = xr
    n = n / np.linalg.norm(n)
    p0 = surface(r_m, phi_m, theta_bar, c, R)
    rho = math.hypot(p0[0], p0[1])
    e_h = np.array([p0[0] / rho, p0[1] / rho, 0.0])
    e_t = np.array([-e_h[1], e_h[0], 0.0])
    e_z = np.array([0.0, 0.0, 1.0])
    centre = (rho + d) * e_h
    frame = np.array([e_h, e_t, e_z]).T
    a, b = frame @ np.array(plane[:3]), frame @ np.array(plane[3:])
    wt = 2 * np.pi * f * t
    moment2 = m2 * (np.cos(wt) * a + np.sin(wt) * b)
    return dipole_energy(m1 * n, moment2, centre - p)


placements = st.fixed_dictionaries(dict(
    r_m=st.floats(0.01, 0.08), phi_m=st.floats(-np.pi, np.pi),
    theta_bar=st.floats(-np.pi, np.pi), c=st.floats(0.3, 1.2), R=st.floats(0.06, 0.2),
    d=st.floats(0.02, 0.1), m1=st.floats(0.01, 1.0), m2=st.floats(1.0, 30.0),
))
planes = st.sampled_from(sorted(drive.PLANES))


def _args(theta, t, f, p, plane):
    """(theta, t, p) of the generated kernels: p packs (f, placement) as DIPOLE_TORQUE_P."""
    return (theta, t, np.array((f, p["r_m"], p["phi_m"], p["theta_bar"], p["c"], p["R"],
                                p["d"], p["m1"], p["m2"], MU0) + drive.rotor_plane(plane)))


@settings(max_examples=60, deadline=None)
@given(p=placements, plane=planes, theta=st.floats(-3, 3), t=st.floats(0, 1),
       f=st.floats(0.5, 8.0), moment=st.sampled_from(["normal", "radial"]))
def test_energy_matches_numpy_dipole_formula(p, plane, theta, t, f, moment):
    kern = gen if moment == "normal" else gen_radial
    got = kern.dipole_energy(*_args(theta, t, f, p, plane))
    ref = reference_energy(theta, t, f, **p, plane=drive.rotor_plane(plane), moment=moment)
    scale = MU0 / (4 * np.pi) * p["m1"] * p["m2"] / p["d"] ** 3
    assert got == pytest.approx(ref, rel=1e-7, abs=1e-8 * scale)


@settings(max_examples=60, deadline=None)
@given(p=placements, plane=planes, theta=st.floats(-3, 3), t=st.floats(0, 1),
       f=st.floats(0.5, 8.0), moment=st.sampled_from(["normal", "radial"]))
def test_torque_is_minus_derivative_of_energy(p, plane, theta, t, f, moment):
    kern = gen if moment == "normal" else gen_radial
    h = 1e-5
    up = kern.dipole_energy(*_args(theta + h, t, f, p, plane))
    down = kern.dipole_energy(*_args(theta - h, t, f, p, plane))
    fd = -(up - down) / (2 * h)
    got = kern.dipole_torque(*_args(theta, t, f, p, plane))
    scale = MU0 / (4 * np.pi) * p["m1"] * p["m2"] / p["d"] ** 3
    assert got == pytest.approx(fd, rel=1e-6, abs=1e-7 * scale)


def test_first_harmonic_only():
    """U(t) = A cos(w t) + B sin(w t): a fit on three harmonics leaves no 2nd harmonic."""
    p = dict(r_m=0.05, phi_m=0.4, theta_bar=1.37, c=0.7, R=0.12, d=0.05, m1=0.1, m2=10.0)
    f = 3.0
    t = np.linspace(0, 1 / f, 64, endpoint=False)
    u = np.array([gen.dipole_energy(*_args(0.2, ti, f, p, "vertical")) for ti in t])
    spec = np.fft.rfft(u) / len(t)
    assert abs(spec[0]) < 1e-12 * abs(spec[1])
    assert np.all(np.abs(spec[2:]) < 1e-12 * abs(spec[1]))


def test_pose_places_rotor_at_distance_d_beyond_magnet():
    p = dict(r_m=0.05, phi_m=0.4, theta_bar=1.37, c=0.7, R=0.12, d=0.05)
    pose = np.array(gen.magnet_pose(0.0, *p.values()))
    P, n, S, e_h = pose[:3], pose[3:6], pose[6:9], pose[9:]
    assert S[2] == 0.0
    assert np.hypot(*S[:2]) - np.hypot(*P[:2]) == pytest.approx(p["d"], rel=1e-13)
    assert np.linalg.norm(n) == pytest.approx(1.0, rel=1e-14)
    assert np.cross(S, e_h) == pytest.approx(np.zeros(3), abs=1e-15)
    ref = surface(p["r_m"], p["phi_m"], p["theta_bar"], p["c"], p["R"])
    assert P == pytest.approx(ref, rel=1e-13)


def test_placement_refuses_bad_input():
    good = dict(c=0.7, R=0.12, r_m=0.05, phi_m=0.0, theta_bar=1.37, d=0.05, m1=0.1, m2=10.0)
    drive.Placement(**good)
    for key, bad, fragment in [("r_m", 0.0, "r_m"), ("d", -0.01, "d must be > 0"),
                               ("R", float("nan"), "R must be finite"),
                               ("plane", "diagonal", "plane must be one of"),
                               ("plane", ((1, 0, 0), (1, 0, 0)), "orthonormal"),
                               ("m1", "a lot", "m1 must be a real number")]:
        with pytest.raises(ValueError, match=fragment):
            drive.Placement(**{**good, key: bad})
