"""The experiment's overhead camera: a pinhole on the mount's axis at height H.

A lab point (x, y, z) (z up, the mount at the origin) appears on the mount plane z = 0 at
s (x, y) with s = H / (H - z), its central projection through the pinhole (0, 0, H);
``height=None`` is the orthographic top view (s = 1). ``analysis`` integrates the
silhouette's moments through this projection and ``render`` draws frames through it, so the
render -> track -> fit loop sees one camera in both directions.

The sensor looks down with lab y up on the screen: image columns run along lab x, rows along
-y (no mirror: seen from above, x to the right and y up is right-handed with z towards the
viewer), square pixels of ``pixel_size`` metres on the mount plane, the optical axis through
the image centre. An angle measured counter-clockwise from the image's column axis (as
displayed) is the lab angle counter-clockwise from x, seen from above.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def scale(z, height):
    """s = H / (H - z) for points at heights z (m); ones for the orthographic view."""
    z = np.asarray(z, float)
    if height is None:
        return np.ones_like(z)
    if np.any(z >= height):
        raise ValueError("the camera is not above the plate")
    return height / (height - z)


def project(X, height):
    """(..., 3) lab points -> (..., 2) their images (s x, s y) on the mount plane (m)."""
    X = np.asarray(X, float)
    return scale(X[..., 2], height)[..., None] * X[..., :2]


def projected_tangents(X, T, height):
    """The Jacobian of the projection along a surface: for points X (..., 3) and their
    tangents T (..., 2, 3) (d X / d(r, phi)), the pair (d(s x)/d(r, phi), d(s y)/d(r, phi)),
    each (..., 2)."""
    X, T = np.asarray(X, float), np.asarray(T, float)
    s = scale(X[..., 2], height)
    if height is None:
        ds = np.zeros(s.shape + (2,))
    else:
        ds = (s**2 / height)[..., None] * T[..., :, 2]  # d s / d(r, phi)
    jx = s[..., None] * T[..., :, 0] + X[..., 0, None] * ds
    jy = s[..., None] * T[..., :, 1] + X[..., 1, None] * ds
    return jx, jy


def view_direction(X, height):
    """Unit vectors (..., 3) from lab points towards the camera (the light of a ring light
    around the lens travels back along them); (0, 0, 1) for the orthographic view."""
    X = np.asarray(X, float)
    if height is None:
        return np.broadcast_to(np.array([0.0, 0.0, 1.0]), X.shape)
    to_camera = np.array([0.0, 0.0, height]) - X
    return to_camera / np.linalg.norm(to_camera, axis=-1, keepdims=True)


@dataclass(frozen=True)
class Sensor:
    """The image: ``pixels`` x ``pixels`` square pixels of ``pixel_size`` m on the mount
    plane; pixel (row i, column j) is centred at column j, row i."""

    pixels: int
    pixel_size: float

    @property
    def centre(self) -> float:
        return 0.5 * (self.pixels - 1)

    def to_pixels(self, uv):
        """(..., 2) mount-plane points (m) -> (..., 2) (column, row) in pixels."""
        uv = np.asarray(uv, float)
        return np.stack([self.centre + uv[..., 0] / self.pixel_size,
                         self.centre - uv[..., 1] / self.pixel_size], -1)
