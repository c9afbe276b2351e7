"""Filling projected triangles into an image: the camera's sensor for :mod:`render`.

Each pixel is sampled on a ``supersample`` x ``supersample`` grid and averaged, so a pixel on
the sheet's outline takes the fraction of its area the sheet covers (what a sensor pixel
integrates); a depth buffer keeps, at each sample, the face nearest the camera.
"""

from __future__ import annotations

import math

import numba
import numpy as np

# A sample on an edge shared by two faces belongs to both (it is painted twice, the depth
# buffer picks one), never to neither: edge functions are compared with this slack.
EDGE_SLACK = 1e-9


@numba.njit(cache=True)
def paint(points, depth, faces, value, background, samples, nearest, image):
    """Paint ``value[f]`` over the samples inside face f where it is the nearest face, on a
    ``background``, and average the samples of each pixel into ``image``.

    ``points`` (N, 2): vertex positions in sample units (column, row; sample (i, j) is
    centred at column j, row i); ``depth`` (N,): distance from the camera along its axis;
    ``faces`` (M, 3) vertex indices; ``samples`` and ``nearest`` (rows, columns) scratch;
    ``image`` (rows / s, columns / s), s the samples per pixel side.
    """
    rows, cols = samples.shape
    samples[:] = background
    nearest[:] = np.inf
    for f in range(faces.shape[0]):
        a, b, c = faces[f, 0], faces[f, 1], faces[f, 2]
        ax, ay, bx, by, cx, cy = (points[a, 0], points[a, 1], points[b, 0], points[b, 1],
                                  points[c, 0], points[c, 1])
        area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
        if area == 0.0:
            continue
        sign = 1.0 if area > 0 else -1.0  # edge functions of either winding made positive
        slack = -EDGE_SLACK * abs(area)
        da, db, dc = depth[a] / area, depth[b] / area, depth[c] / area
        x0 = max(int(math.ceil(min(ax, bx, cx))), 0)
        x1 = min(int(math.floor(max(ax, bx, cx))), cols - 1)
        y0 = max(int(math.ceil(min(ay, by, cy))), 0)
        y1 = min(int(math.floor(max(ay, by, cy))), rows - 1)
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                ea = (bx - x) * (cy - y) - (by - y) * (cx - x)  # area times barycentric a
                if sign * ea < slack:
                    continue
                eb = (cx - x) * (ay - y) - (cy - y) * (ax - x)
                if sign * eb < slack:
                    continue
                ec = (ax - x) * (by - y) - (ay - y) * (bx - x)
                if sign * ec < slack:
                    continue
                d = ea * da + eb * db + ec * dc
                if d < nearest[y, x]:
                    nearest[y, x] = d
                    samples[y, x] = value[f]
    s = rows // image.shape[0]
    for i in range(image.shape[0]):
        for j in range(image.shape[1]):
            total = 0.0
            for u in range(s):
                for v in range(s):
                    total += samples[i * s + u, j * s + v]
            image[i, j] = total / (s * s)


class Canvas:
    """A square sensor of ``pixels`` per side sampled ``supersample`` times per pixel side,
    its scratch buffers kept from frame to frame."""

    def __init__(self, pixels: int, supersample: int):
        n = pixels * supersample
        self.pixels, self.supersample = pixels, supersample
        self._samples, self._nearest = np.empty((n, n)), np.empty((n, n))

    def draw(self, pixels_xy, depth, faces, value, background: float) -> np.ndarray:
        """The image of the faces: ``pixels_xy`` (N, 2) vertex positions in pixel units
        (column, row), ``depth`` (N,), ``value`` (M,) each face's brightness, ``background``
        where no face is."""
        points = (np.asarray(pixels_xy, float) + 0.5) * self.supersample - 0.5
        image = np.empty((self.pixels, self.pixels))
        paint(np.ascontiguousarray(points), np.ascontiguousarray(depth, dtype=float),
              np.ascontiguousarray(faces, dtype=np.int64),
              np.ascontiguousarray(value, dtype=float), float(background), self._samples,
              self._nearest, image)
        return image
