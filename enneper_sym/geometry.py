"""Geometry of the Enneper plate: thin, broadcasting wrappers over the generated kernels.

All functions take the reference-disk polar coordinates ``r`` (m) and ``phi`` (rad), the
Bonnet angle ``theta`` (rad; the total angle, i.e. the paper's theta + theta_bar), the
Enneper scale ``c`` (dimensionless) and radius of curvature ``R`` (m), as scalars or arrays
that broadcast together. ``rigid=True`` is the paper's constrained motion (the rotation
R_z(theta) that keeps the radial tangent at the mount fixed); ``rigid=False`` the bare
associate family. ``order`` is n in g = (w/R)^n (1: the paper's two-lobed plate).
"""

from __future__ import annotations

import importlib
from functools import cache

import numpy as np

ORDERS = (1, 2)


@cache
def _module(order: int):
    if order not in ORDERS:
        raise ValueError(f"order must be one of {ORDERS} (the generated Enneper families), "
                         f"got {order!r}")
    return importlib.import_module(f"enneper_sym.generated.geometry_n{order}")


def _flat(value, shape, size):
    """``value`` broadcast to ``shape`` as a contiguous 1-D array: no copy if it already has
    that shape and is contiguous; a fill (not a strided copy) for a scalar."""
    if value.shape == shape:
        return np.ascontiguousarray(value).reshape(-1)
    if value.size == 1:
        return np.full(size, value.reshape(-1)[0])
    return np.ascontiguousarray(np.broadcast_to(value, shape)).reshape(-1)


def _evaluate(kernel: str, width: int, r, phi, theta, c, R, order):
    values = [np.asarray(v, dtype=np.float64) for v in (r, phi, theta, c, R)]
    shape = np.broadcast_shapes(*(v.shape for v in values))
    # Checked on the inputs before broadcasting (same verdicts, no full-size temporaries).
    if np.any(values[0] < 0):
        raise ValueError("r must be >= 0 (a polar radius on the reference disk)")
    if np.any(values[3] <= 0) or np.any(values[4] <= 0):
        raise ValueError("c and R must be > 0")
    size = int(np.prod(shape, dtype=np.int64))
    flat = [_flat(v, shape, size) for v in values]
    out = np.empty((size, width) if width > 1 else size)
    getattr(_module(order), f"{kernel}_array")(*flat, out)
    return out.reshape(shape + ((width,) if width > 1 else ()))


def _tensor(components):
    """(..., 3) symmetric components (11, 12, 22) -> (..., 2, 2)."""
    a, b, d = components[..., 0], components[..., 1], components[..., 2]
    return np.stack([np.stack([a, b], -1), np.stack([b, d], -1)], -2)


def surface(r, phi, theta, c, R, *, rigid=True, order=1):
    """Position X (m), shape (..., 3)."""
    return _evaluate("surface_rigid" if rigid else "surface_bare", 3, r, phi, theta, c, R, order)


def unit_normal(r, phi, theta, c, R, *, rigid=True, order=1):
    """Unit normal N = X_r x X_phi / |X_r x X_phi|, shape (..., 3)."""
    name = "unit_normal_rigid" if rigid else "unit_normal_bare"
    return _evaluate(name, 3, r, phi, theta, c, R, order)


def bonnet_velocity(r, phi, theta, c, R, *, order=1):
    """dX/dtheta of the constrained motion (m/rad), shape (..., 3)."""
    return _evaluate("bonnet_velocity_rigid", 3, r, phi, theta, c, R, order)


def tangents(r, phi, theta, c, R, *, order=1):
    """(X_r, X_phi) of the constrained motion, shape (..., 2, 3)."""
    out = _evaluate("tangents_rigid", 6, r, phi, theta, c, R, order)
    return out.reshape(out.shape[:-1] + (2, 3))


def metric(r, phi, theta, c, R, *, rigid=True, order=1):
    """g_ij in (r, phi), shape (..., 2, 2); independent of theta and of the rotation."""
    return _tensor(_evaluate("metric", 3, r, phi, theta, c, R, order))


def second_fundamental_form(r, phi, theta, c, R, *, rigid=True, order=1):
    """b_ij = X_ij . N in (r, phi) (1/m times coordinate factors), shape (..., 2, 2).

    The rigid rotation moves X_ij and N together, so b is the same for both motions.
    """
    return _tensor(_evaluate("second_fundamental_form", 3, r, phi, theta, c, R, order))


def curvatures(r, phi, theta, c, R, *, rigid=True, order=1):
    """(H, K, c_plus, c_minus) stacked on the last axis, shape (..., 4)."""
    return _evaluate("curvatures", 4, r, phi, theta, c, R, order)


def gaussian_curvature(r, phi, theta, c, R, *, rigid=True, order=1):
    """K (1/m^2)."""
    return curvatures(r, phi, theta, c, R, order=order)[..., 1]


def mean_curvature(r, phi, theta, c, R, *, rigid=True, order=1):
    """H (1/m); zero for every member of the family."""
    return curvatures(r, phi, theta, c, R, order=order)[..., 0]


def principal_curvatures(r, phi, theta, c, R, *, rigid=True, order=1):
    """(c_plus, c_minus) (1/m), shape (..., 2)."""
    return curvatures(r, phi, theta, c, R, order=order)[..., 2:]


def principal_direction_angle(r, phi, theta, c, R, *, rigid=True, order=1):
    """Angle (rad, in [-pi/2, pi/2]; a direction modulo pi) of the maximum principal direction in the reference disk,
    from its phi = 0 axis. A material angle: the rigid rotation does not change it."""
    return _evaluate("principal_direction_angle", 1, r, phi, theta, c, R, order)
