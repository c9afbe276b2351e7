"""Enneper associate family of order n = 2 and its constrained motion.

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/geometry.py derive(order=2)
Sources sha256: f3d77b165350a7f6 (derive/codegen.py, derive/geometry.py, derive/phases.py, derive/record.py)
SymPy 1.14.0; CodegenConfig(cse=True, cancellation_free=True, fastmath=False, error_model='numpy')
"""

import math

import numba


@numba.njit(cache=True, error_model="numpy")
def surface_bare(r, phi, theta, c, R):
    """X(theta) of the bare associate family. Returns (x, y, z). 30 operations."""
    t0 = phi + theta
    t1 = c*r
    t2 = 5.0*phi + theta
    t3 = (0.2)*c*r**5/(R*R*R*R)
    return (t1*math.cos(t0) - t3*math.cos(t2), -t1*math.sin(t0) - t3*math.sin(t2), (0.6666666666666666)*c*(r*r*r)*math.cos(3.0*phi + theta)/(R*R),)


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
    """R_z(theta) X(theta): the constrained motion (radial tangent at the origin fixed). Returns (x, y, z). 30 operations."""
    t0 = c*r
    t1 = 5.0*phi + 2.0*theta
    t2 = (0.2)*c*r**5/(R*R*R*R)
    return (t0*math.cos(phi) - t2*math.cos(t1), -t0*math.sin(phi) - t2*math.sin(t1), (0.6666666666666666)*c*(r*r*r)*math.cos(3.0*phi + theta)/(R*R),)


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
    """Unit normal of the bare family. Returns (x, y, z). 20 operations."""
    t0 = 2.0*phi
    t1 = (1.0/((R*R*R*R) + (r*r*r*r)))
    t2 = (R*R)
    t3 = (r*r)
    t4 = 2.0*t1*t2*t3
    return (t4*math.cos(t0), t4*math.sin(t0), t1*(-R + r)*(R + r)*(t2 + t3),)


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
    """Unit normal of the constrained motion. Returns (x, y, z). 21 operations."""
    t0 = 2.0*phi + theta
    t1 = (1.0/((R*R*R*R) + (r*r*r*r)))
    t2 = (R*R)
    t3 = (r*r)
    t4 = 2.0*t1*t2*t3
    return (t4*math.cos(t0), t4*math.sin(t0), t1*(-R + r)*(R + r)*(t2 + t3),)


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
    """dX/dtheta of the constrained motion (the Bonnet tangent field). Returns (x, y, z). 25 operations."""
    t0 = 5.0*phi + 2.0*theta
    t1 = (0.4)*c*r**5/(R*R*R*R)
    return (t1*math.sin(t0), -t1*math.cos(t0), -0.6666666666666666*c*(r*r*r)*math.sin(3.0*phi + theta)/(R*R),)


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
    """X_r and X_phi of the constrained motion. Returns (x_r, y_r, z_r, x_phi, y_phi, z_phi). 44 operations."""
    t0 = c*math.cos(phi)
    t1 = 5.0*phi + 2.0*theta
    t2 = math.cos(t1)
    t3 = (1.0/(R*R*R*R))
    t4 = c*t3
    t5 = (r*r*r*r)*t4
    t6 = c*math.sin(phi)
    t7 = math.sin(t1)
    t8 = 3.0*phi + theta
    t9 = 2.0*c/(R*R)
    t10 = r**5
    return (t0 - t2*t5, -t5*t7 - t6, (r*r)*t9*math.cos(t8), c*t10*t3*t7 - r*t6, -r*t0 - t10*t2*t4, -(r*r*r)*t9*math.sin(t8),)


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
    """g_rr, g_rphi, g_phiphi (independent of theta). Returns (g_rr, g_rphi, g_phiphi). 9 operations."""
    t0 = (c*c)*((1.0 + (r*r*r*r)/(R*R*R*R))*(1.0 + (r*r*r*r)/(R*R*R*R)))
    return (t0, 0.0, (r*r)*t0,)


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
    """b_rr, b_rphi, b_phiphi in the paper's polar coordinates. Returns (b_rr, b_rphi, b_phiphi). 15 operations."""
    t0 = 3.0*phi + theta
    t1 = 4.0*c/(R*R)
    t2 = t1*math.cos(t0)
    return (-r*t2, (r*r)*t1*math.sin(t0), (r*r*r)*t2,)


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
    """H, K and the principal curvatures c_+ >= c_-. Returns (H, K, c_plus, c_minus). 13 operations."""
    t0 = 4.0*r/((R*R)*c*((1.0 + (r*r*r*r)/(R*R*R*R))*(1.0 + (r*r*r*r)/(R*R*R*R))))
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
    """Angle of the maximum principal direction from the reference phi = 0 axis. 12 operations."""
    t0 = phi + theta
    t1 = 4.0*c*r/(R*R)
    return (0.5)*math.atan2(t1*math.sin(t0), -t1*math.cos(t0))


@numba.njit(cache=True, error_model="numpy")
def principal_direction_angle_array(r, phi, theta, c, R, out):
    """principal_direction_angle over 1-D arrays of equal length n; out has shape (n,)."""
    for i in range(r.shape[0]):
        out[i] = principal_direction_angle(r[i], phi[i], theta[i], c[i], R[i])
