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


def _least(values):
    """The smallest value ignoring NaN (NaN if all are): one pass, no temporary array."""
    return np.fmin.reduce(values, axis=None) if values.size else np.nan


NEGATIVE_R = "r must be >= 0 (a polar radius on the reference disk)"


def _refuse(c, R):
    if _least(c) <= 0 or _least(R) <= 0:
        raise ValueError("c and R must be > 0")


def _evaluate(kernel: str, width: int, r, phi, theta, c, R, order):
    """The kernel's array loop over the broadcast inputs. The loops take (c, R) as one value
    for all points: the usual scalar c and R are passed as they are, and several values run
    the loop once per distinct pair."""
    points = [np.asarray(v, dtype=np.float64) for v in (r, phi, theta)]
    c, R = (np.asarray(v, dtype=np.float64) for v in (c, R))
    shape = np.broadcast_shapes(*(v.shape for v in points), c.shape, R.shape)
    _refuse(c, R)  # on the inputs before broadcasting: no full-size temporaries
    size = int(np.prod(shape, dtype=np.int64))
    flat = [_flat(v, shape, size) for v in points]
    out = np.empty((size, width) if width > 1 else size)
    loop = getattr(_module(order), f"{kernel}_array")
    # the loops count the points with r < 0 as they go (no pass of their own over r): the
    # result is then refused, not returned
    if c.size == 1 and R.size == 1:
        negative = loop(*flat, float(c.reshape(-1)[0]), float(R.reshape(-1)[0]), out)
    else:
        negative = 0
        pairs = np.stack([_flat(c, shape, size), _flat(R, shape, size)], axis=1)
        unique, group = np.unique(pairs, axis=0, return_inverse=True)
        by_pair = np.argsort(group.reshape(-1), kind="stable")
        edges = np.searchsorted(group.reshape(-1)[by_pair], np.arange(len(unique) + 1))
        for k, (ck, Rk) in enumerate(unique):
            at = by_pair[edges[k]:edges[k + 1]]
            part = np.empty((at.size, width) if width > 1 else at.size)
            negative += loop(*(v[at] for v in flat), float(ck), float(Rk), part)
            out[at] = part
    if negative:
        raise ValueError(NEGATIVE_R)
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
