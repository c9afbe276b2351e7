"""Enneper associate family of order n = 1 and its constrained motion.

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/geometry.py derive(order=1)
Sources sha256: f3d77b165350a7f6 (derive/codegen.py, derive/geometry.py, derive/phases.py, derive/record.py)
SymPy 1.14.0; CodegenConfig(cse=True, cancellation_free=True, fastmath=False, error_model='numpy')
"""

import math

import numba


@numba.njit(cache=True, error_model="numpy")
def surface_bare(r, phi, theta, c, R):
    """X(theta) of the bare associate family. Returns (x, y, z). 27 operations."""
    t0 = phi + theta
    t1 = c*r
    t2 = 3.0*phi + theta
    t3 = (0.3333333333333333)*c*(r*r*r)/(R*R)
    return (t1*math.cos(t0) - t3*math.cos(t2), -t1*math.sin(t0) - t3*math.sin(t2), c*(r*r)*math.cos(2.0*phi + theta)/R,)


@numba.njit(cache=True, error_model="numpy")
def surface_bare_array(r, phi, theta, c, R, out):
    """surface_bare over 1-D arrays of equal length n; out has shape (n, 3)."""
    for i in range(r.shape[0]):
        v = surface_bare(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]


@numba.njit(cache=True, error_model="numpy")
def surface_rigid(r, phi, theta, c, R):
    """R_z(theta) X(theta): the constrained motion (radial tangent at the origin fixed). Returns (x, y, z). 27 operations."""
    t0 = c*r
    t1 = 3.0*phi + 2.0*theta
    t2 = (0.3333333333333333)*c*(r*r*r)/(R*R)
    return (t0*math.cos(phi) - t2*math.cos(t1), -t0*math.sin(phi) - t2*math.sin(t1), c*(r*r)*math.cos(2.0*phi + theta)/R,)


@numba.njit(cache=True, error_model="numpy")
def surface_rigid_array(r, phi, theta, c, R, out):
    """surface_rigid over 1-D arrays of equal length n; out has shape (n, 3)."""
    for i in range(r.shape[0]):
        v = surface_rigid(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]


@numba.njit(cache=True, error_model="numpy")
def unit_normal_bare(r, phi, theta, c, R):
    """Unit normal of the bare family. Returns (x, y, z). 15 operations."""
    t0 = (1.0/((R*R) + (r*r)))
    t1 = 2.0*R*r*t0
    return (t1*math.cos(phi), t1*math.sin(phi), t0*(-R + r)*(R + r),)


@numba.njit(cache=True, error_model="numpy")
def unit_normal_bare_array(r, phi, theta, c, R, out):
    """unit_normal_bare over 1-D arrays of equal length n; out has shape (n, 3)."""
    for i in range(r.shape[0]):
        v = unit_normal_bare(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]


@numba.njit(cache=True, error_model="numpy")
def unit_normal_rigid(r, phi, theta, c, R):
    """Unit normal of the constrained motion. Returns (x, y, z). 16 operations."""
    t0 = phi + theta
    t1 = (1.0/((R*R) + (r*r)))
    t2 = 2.0*R*r*t1
    return (t2*math.cos(t0), t2*math.sin(t0), t1*(-R + r)*(R + r),)


@numba.njit(cache=True, error_model="numpy")
def unit_normal_rigid_array(r, phi, theta, c, R, out):
    """unit_normal_rigid over 1-D arrays of equal length n; out has shape (n, 3)."""
    for i in range(r.shape[0]):
        v = unit_normal_rigid(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]


@numba.njit(cache=True, error_model="numpy")
def bonnet_velocity_rigid(r, phi, theta, c, R):
    """dX/dtheta of the constrained motion (the Bonnet tangent field). Returns (x, y, z). 22 operations."""
    t0 = 3.0*phi + 2.0*theta
    t1 = (0.6666666666666666)*c*(r*r*r)/(R*R)
    return (t1*math.sin(t0), -t1*math.cos(t0), -c*(r*r)*math.sin(2.0*phi + theta)/R,)


@numba.njit(cache=True, error_model="numpy")
def bonnet_velocity_rigid_array(r, phi, theta, c, R, out):
    """bonnet_velocity_rigid over 1-D arrays of equal length n; out has shape (n, 3)."""
    for i in range(r.shape[0]):
        v = bonnet_velocity_rigid(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]


@numba.njit(cache=True, error_model="numpy")
def tangents_rigid(r, phi, theta, c, R):
    """X_r and X_phi of the constrained motion. Returns (x_r, y_r, z_r, x_phi, y_phi, z_phi). 41 operations."""
    t0 = c*math.cos(phi)
    t1 = 3.0*phi + 2.0*theta
    t2 = math.cos(t1)
    t3 = (r*r)
    t4 = (1.0/(R*R))
    t5 = c*t4
    t6 = t3*t5
    t7 = c*math.sin(phi)
    t8 = math.sin(t1)
    t9 = 2.0*phi + theta
    t10 = 2.0*c/R
    t11 = (r*r*r)
    return (t0 - t2*t6, -t6*t8 - t7, r*t10*math.cos(t9), c*t11*t4*t8 - r*t7, -r*t0 - t11*t2*t5, -t10*t3*math.sin(t9),)


@numba.njit(cache=True, error_model="numpy")
def tangents_rigid_array(r, phi, theta, c, R, out):
    """tangents_rigid over 1-D arrays of equal length n; out has shape (n, 6)."""
    for i in range(r.shape[0]):
        v = tangents_rigid(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]
        out[i, 3] = v[3]
        out[i, 4] = v[4]
        out[i, 5] = v[5]


@numba.njit(cache=True, error_model="numpy")
def metric(r, phi, theta, c, R):
    """g_rr, g_rphi, g_phiphi (independent of theta). Returns (g_rr, g_rphi, g_phiphi). 8 operations."""
    t0 = (r*r)
    t1 = (c*c)*((1.0 + t0/(R*R))*(1.0 + t0/(R*R)))
    return (t1, 0.0, t0*t1,)


@numba.njit(cache=True, error_model="numpy")
def metric_array(r, phi, theta, c, R, out):
    """metric over 1-D arrays of equal length n; out has shape (n, 3)."""
    for i in range(r.shape[0]):
        v = metric(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]


@numba.njit(cache=True, error_model="numpy")
def second_fundamental_form(r, phi, theta, c, R):
    """b_rr, b_rphi, b_phiphi in the paper's polar coordinates. Returns (b_rr, b_rphi, b_phiphi). 12 operations."""
    t0 = 2.0*phi + theta
    t1 = 2.0*c/R
    t2 = t1*math.cos(t0)
    return (-t2, r*t1*math.sin(t0), (r*r)*t2,)


@numba.njit(cache=True, error_model="numpy")
def second_fundamental_form_array(r, phi, theta, c, R, out):
    """second_fundamental_form over 1-D arrays of equal length n; out has shape (n, 3)."""
    for i in range(r.shape[0]):
        v = second_fundamental_form(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]


@numba.njit(cache=True, error_model="numpy")
def curvatures(r, phi, theta, c, R):
    """H, K and the principal curvatures c_+ >= c_-. Returns (H, K, c_plus, c_minus). 11 operations."""
    t0 = 2.0/(R*c*((1.0 + (r*r)/(R*R))*(1.0 + (r*r)/(R*R))))
    return (0.0, -(t0*t0), t0, -t0,)


@numba.njit(cache=True, error_model="numpy")
def curvatures_array(r, phi, theta, c, R, out):
    """curvatures over 1-D arrays of equal length n; out has shape (n, 4)."""
    for i in range(r.shape[0]):
        v = curvatures(r[i], phi[i], theta[i], c[i], R[i])
        out[i, 0] = v[0]
        out[i, 1] = v[1]
        out[i, 2] = v[2]
        out[i, 3] = v[3]


@numba.njit(cache=True, error_model="numpy")
def principal_direction_angle(r, phi, theta, c, R):
    """Angle of the maximum principal direction from the reference phi = 0 axis. 9 operations."""
    t0 = 2.0*c/R
    return (0.5)*math.atan2(t0*math.sin(theta), -t0*math.cos(theta))


@numba.njit(cache=True, error_model="numpy")
def principal_direction_angle_array(r, phi, theta, c, R, out):
    """principal_direction_angle over 1-D arrays of equal length n; out has shape (n,)."""
    for i in range(r.shape[0]):
        out[i] = principal_direction_angle(r[i], phi[i], theta[i], c[i], R[i])
