"""Geometry kernels against closed forms typed here from the paper, and finite differences."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from enneper_sym import geometry

TOL = 1e-12

# Points on the plate in scale-free form: s = r/R, plus physical c and R.
points = st.tuples(
    st.floats(0.0, 3.0),  # r / R
    st.floats(-2 * np.pi, 2 * np.pi),  # phi
    st.floats(-2 * np.pi, 2 * np.pi),  # theta
    st.floats(0.1, 2.0),  # c
    st.floats(1e-3, 10.0),  # R (m)
)


def paper_xyz(r, phi, theta, c, R):
    """The paper's x, y, z of the associate family (Methods), typed from the paper."""
    return np.array([
        c * (r * np.cos(theta + phi) - r**3 / (3 * R**2) * np.cos(theta + 3 * phi)),
        -c * (r * np.sin(theta + phi) + r**3 / (3 * R**2) * np.sin(theta + 3 * phi)),
        c * r**2 / R * np.cos(theta + 2 * phi),
    ])


def rotation_z(a):
    return np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])


def paper_rotated_normal(r, phi, theta, R):
    """The paper's unit normal of the constrained motion (Methods)."""
    return np.array([
        2 * r * R * np.cos(theta + phi) / (r**2 + R**2),
        2 * r * R * np.sin(theta + phi) / (r**2 + R**2),
        (r**4 - R**4) / (r**2 + R**2) ** 2,
    ])


def paper_K(r, c, R):
    """K for the metric c^2 (1 + r^2/R^2)^2 |dw|^2: K = -Laplacian(log lambda) / lambda^2."""
    return -4.0 / (c**2 * R**2 * (1 + r**2 / R**2) ** 4)


def close(actual, expected, scale, tol=TOL):
    err = np.max(np.abs(np.asarray(actual) - np.asarray(expected)))
    assert err <= tol * scale, f"error {err:.3e} exceeds {tol:g} x scale {scale:.3e}"


@settings(max_examples=60, deadline=None)
@given(points)
def test_surfaces_match_the_paper(point):
    s, phi, theta, c, R = point
    r = s * R
    scale = c * r * (1 + s**2) + 1e-300
    bare = paper_xyz(r, phi, theta, c, R)
    close(geometry.surface(r, phi, theta, c, R, rigid=False), bare, scale)
    close(geometry.surface(r, phi, theta, c, R), rotation_z(theta) @ bare, scale)


@settings(max_examples=60, deadline=None)
@given(points)
def test_normals_metric_and_curvatures_match_closed_forms(point):
    s, phi, theta, c, R = point
    r = s * R
    close(geometry.unit_normal(r, phi, theta, c, R), paper_rotated_normal(r, phi, theta, R), 1)
    close(geometry.unit_normal(r, phi, theta, c, R, rigid=False),
          paper_rotated_normal(r, phi, 0.0, R), 1)
    lam2 = c**2 * (1 + s**2) ** 2
    close(geometry.metric(r, phi, theta, c, R), [[lam2, 0], [0, lam2 * r**2]], lam2 * (1 + r**2))
    H, K, cp, cm = geometry.curvatures(r, phi, theta, c, R)
    k_ref = paper_K(r, c, R)
    close(K, k_ref, abs(k_ref))
    close([cp, cm], [np.sqrt(-k_ref), -np.sqrt(-k_ref)], np.sqrt(-k_ref))
    assert abs(H) <= TOL * np.sqrt(-k_ref)


@settings(max_examples=60, deadline=None)
@given(points)
def test_principal_direction_rotates_at_minus_half_the_bonnet_angle(point):
    s, phi, theta, c, R = point
    psi = geometry.principal_direction_angle(s * R, phi, theta, c, R)
    # For Enneper b ~ (2c/R) [[-cos t, sin t], [sin t, cos t]] in reference Cartesian axes:
    # the maximum direction is at (pi - theta)/2 modulo pi.
    diff = np.angle(np.exp(2j * (psi - (np.pi - theta) / 2))) / 2
    assert abs(diff) <= 1e-12 * (1 + abs(theta))
    assert -np.pi / 2 <= psi <= np.pi / 2  # a direction modulo pi


def d1(f, x, h):
    """Fourth-order central first difference."""
    return (-f(x + 2 * h) + 8 * f(x + h) - 8 * f(x - h) + f(x - 2 * h)) / (12 * h)


def d2(f, x, h):
    """Fourth-order central second difference."""
    return (-f(x + 2 * h) + 16 * f(x + h) - 30 * f(x) + 16 * f(x - h) - f(x - 2 * h)) / (12 * h * h)


def _derivatives(fn, r, phi, h_r, h_phi):
    """First and second differences of fn(r, phi)."""
    f_r = d1(lambda x: fn(x, phi), r, h_r)
    f_p = d1(lambda x: fn(r, x), phi, h_phi)
    f_rr = d2(lambda x: fn(x, phi), r, h_r)
    f_pp = d2(lambda x: fn(r, x), phi, h_phi)
    f_rp = d1(lambda y: d1(lambda x: fn(x, y), r, h_r), phi, h_phi)
    return f_r, f_p, f_rr, f_rp, f_pp


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("s,phi,theta", [(0.3, 0.4, 0.7), (1.0, 2.0, -1.1), (2.5, -0.9, 3.0)])
def test_K_from_theorema_egregium_by_finite_differences(order, s, phi, theta):
    """K from the metric alone (Brioschi, F = 0) against the kernel's K."""
    c, R = 0.7, 0.12
    r, step, dphi = s * R, 1e-3 * R, 1e-3

    def E(rr, pp):
        return geometry.metric(rr, pp, theta, c, R, order=order)[0, 0]

    def G(rr, pp):
        return geometry.metric(rr, pp, theta, c, R, order=order)[1, 1]

    def root(rr, pp):
        return np.sqrt(E(rr, pp) * G(rr, pp))

    def gr_over(rr, pp):
        return d1(lambda x: G(x, pp), rr, step) / root(rr, pp)

    def ep_over(rr, pp):
        return d1(lambda x: E(rr, x), pp, dphi) / root(rr, pp)

    d_r = d1(lambda x: gr_over(x, phi), r, step)
    d_p = d1(lambda x: ep_over(r, x), phi, dphi)
    K_fd = -(d_r + d_p) / (2 * root(r, phi))
    K = geometry.gaussian_curvature(r, phi, theta, c, R, order=order)
    assert K_fd == pytest.approx(K, rel=1e-7)


@pytest.mark.parametrize("order", [1, 2])
@pytest.mark.parametrize("s,phi,theta", [(0.2, 0.1, 0.3), (1.0, 2.0, -1.1), (2.0, -0.9, 2.0)])
def test_second_fundamental_form_and_H_by_finite_differences(order, s, phi, theta):
    """b_ij = X_ij . N from differences of the surface kernel; H = g^ij b_ij / 2 from them."""
    c, R = 0.7, 0.12
    r = s * R
    X = lambda rr, pp: geometry.surface(rr, pp, theta, c, R, order=order)  # noqa: E731
    _, _, x_rr, x_rp, x_pp = _derivatives(X, r, phi, 1e-3 * R, 1e-3)
    N = geometry.unit_normal(r, phi, theta, c, R, order=order)
    b_fd = np.array([[x_rr @ N, x_rp @ N], [x_rp @ N, x_pp @ N]])
    b = geometry.second_fundamental_form(r, phi, theta, c, R, order=order)
    scale = np.max(np.abs(b))
    assert np.max(np.abs(b_fd - b)) <= 1e-8 * scale
    g = geometry.metric(r, phi, theta, c, R, order=order)
    H_fd = 0.5 * np.trace(np.linalg.solve(g, b_fd))
    kappa = geometry.principal_curvatures(r, phi, theta, c, R, order=order)[0]
    assert abs(H_fd) <= 1e-7 * kappa
    assert geometry.mean_curvature(r, phi, theta, c, R, order=order) == 0.0


@pytest.mark.parametrize("s", [0.0, 1e-9, 20.0])
@pytest.mark.parametrize("k", range(-2, 5))
def test_special_points(s, k):
    """r = 0, r = 1e-9 R, r = 20 R and theta at multiples of pi/2: finite, closed forms hold."""
    c, R, phi = 0.7, 0.12, 0.3
    r, theta = s * R, k * np.pi / 2
    for fn in (geometry.surface, geometry.unit_normal, geometry.metric,
               geometry.second_fundamental_form, geometry.curvatures,
               geometry.principal_direction_angle):
        assert np.all(np.isfinite(fn(r, phi, theta, c, R)))
    close(geometry.surface(r, phi, theta, c, R, rigid=False), paper_xyz(r, phi, theta, c, R),
          c * r * (1 + s**2) + 1e-300)
    close(geometry.unit_normal(r, phi, theta, c, R), paper_rotated_normal(r, phi, theta, R), 1)
    K = geometry.gaussian_curvature(r, phi, theta, c, R)
    close(K, paper_K(r, c, R), abs(paper_K(r, c, R)))
    if s == 0.0:
        close(geometry.unit_normal(r, phi, theta, c, R), [0, 0, -1], 1)


EDGE = dict(r=0.12, phi=0.7, c=0.7, R=0.12)


def test_bare_edge_point_traces_an_ellipse():
    """X(theta) = cos(theta) X_0 + sin(theta) X_C: a planar ellipse centred on the mount."""
    r, phi, c, R = EDGE.values()
    theta = np.linspace(0, 2 * np.pi, 721)
    path = geometry.surface(r, phi, theta, c, R, rigid=False)
    A, B = paper_xyz(r, phi, 0.0, c, R), paper_xyz(r, phi, np.pi / 2, c, R)
    scale = np.linalg.norm(A) + np.linalg.norm(B)
    normal = np.cross(A, B)
    assert np.max(np.abs(path @ normal)) <= TOL * scale * np.linalg.norm(normal)
    coords, *_ = np.linalg.lstsq(np.stack([A, B], 1), path.T, rcond=None)
    np.testing.assert_allclose(coords[0] ** 2 + coords[1] ** 2, 1.0, rtol=0, atol=1e-12)
    phase = np.angle((coords[0] + 1j * coords[1]) * np.exp(-1j * theta))
    assert np.max(np.abs(phase)) <= 1e-10


def test_constrained_edge_point_traces_a_figure_eight():
    """Under R_z(theta) X(theta) the paper's x + i y = c conj(w) - c e^{2 i theta} w^3/(3R^2):
    the top view is a circle of radius rho = c r^3/(3 R^2) run twice per cycle while
    z = (c r^2/R) cos(theta + 2 phi) runs once, so the side view across the circle is the
    lemniscate of Gerono, v^2 = 4 u^2 (1 - u^2) with v = sin(2s), u = cos(s)."""
    r, phi, c, R = EDGE.values()
    theta = np.linspace(0, 2 * np.pi, 721)
    path = geometry.surface(r, phi, theta, c, R)
    rho, Z = c * r**3 / (3 * R**2), c * r**2 / R
    centre = np.array([c * r * np.cos(phi), -c * r * np.sin(phi)])
    offset = (path[:, 0] - centre[0]) + 1j * (path[:, 1] - centre[1])
    np.testing.assert_allclose(np.abs(offset), rho, rtol=1e-12)
    winding = np.sum(np.diff(np.unwrap(np.angle(offset)))) / (2 * np.pi)
    assert winding == pytest.approx(2.0, abs=1e-9)
    np.testing.assert_allclose(path[:, 2], Z * np.cos(theta + 2 * phi), atol=1e-12 * Z)
    # Rotate the top view so that the offset reads rho e^{2 i s}, s = theta + 2 phi.
    aligned = offset * -np.exp(1j * phi) / rho
    u, v = path[:, 2] / Z, aligned.imag
    np.testing.assert_allclose(v**2, 4 * u**2 * (1 - u**2), atol=1e-11)
    # One self-crossing in the side view (s = pi/2 and 3 pi/2 meet at v = u = 0),
    # unlike the bare family's ellipse, whose projections never cross.
    s = theta + 2 * phi
    crossing = np.isclose(np.cos(s), 0, atol=1e-9)
    assert np.allclose(v[crossing], 0, atol=1e-9)


def test_broadcasting_and_refusals():
    r = np.linspace(0, 0.1, 5)[:, None]
    theta = np.linspace(0, 1, 3)[None, :]
    assert geometry.surface(r, 0.2, theta, 0.7, 0.12).shape == (5, 3, 3)
    assert geometry.metric(r, 0.2, theta, 0.7, 0.12).shape == (5, 3, 2, 2)
    assert geometry.gaussian_curvature(r, 0.2, theta, 0.7, 0.12).shape == (5, 3)
    with pytest.raises(ValueError, match="order"):
        geometry.surface(0.1, 0, 0, 0.7, 0.12, order=7)
    with pytest.raises(ValueError, match="r must be"):
        geometry.surface(-0.1, 0, 0, 0.7, 0.12)
    with pytest.raises(ValueError, match="c and R"):
        geometry.surface(0.1, 0, 0, 0.7, -0.12)
    # the loops count r < 0 as they go: one such point among many, threaded or not, with
    # several (c, R), or in any kernel, is refused; NaN is not negative
    many = np.full(40000, 0.05)
    many[31234] = -1e-300
    for kernel in (geometry.curvatures, geometry.unit_normal, geometry.metric):
        with pytest.raises(ValueError, match="r must be"):
            kernel(many, 0.2, 0.3, 0.7, 0.12)
    with pytest.raises(ValueError, match="r must be"):
        geometry.surface(many[31230:31240], 0.2, 0.3, np.array([0.7, 0.6] * 5), 0.12)
    assert np.isnan(geometry.surface(np.nan, 0.2, 0.3, 0.7, 0.12)).all()
