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
    ``image`` (rows / s, columns / s), s the samples per pixel side. Only the pixels under
    the vertices' bounding box are sampled; the rest is background.
    """
    rows, cols = samples.shape
    s = rows // image.shape[0]
    image[:] = background
    if faces.shape[0] == 0:
        return
    # Whole pixels around the faces: the only samples that can change.
    p0 = max(int(math.floor(points[:, 1].min() / s)), 0)
    p1 = min(int(math.floor(points[:, 1].max() / s)), image.shape[0] - 1)
    q0 = max(int(math.floor(points[:, 0].min() / s)), 0)
    q1 = min(int(math.floor(points[:, 0].max() / s)), image.shape[1] - 1)
    if p1 < p0 or q1 < q0:
        return
    samples[p0 * s:(p1 + 1) * s, q0 * s:(q1 + 1) * s] = background
    nearest[p0 * s:(p1 + 1) * s, q0 * s:(q1 + 1) * s] = np.inf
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
            # Edge functions (area times the barycentric weights of a, b, c) along the row:
            # linear in x, stepped by their x-derivatives.
            ea = (bx - x0) * (cy - y) - (by - y) * (cx - x0)
            eb = (cx - x0) * (ay - y) - (cy - y) * (ax - x0)
            ec = (ax - x0) * (by - y) - (ay - y) * (bx - x0)
            for x in range(x0, x1 + 1):
                if sign * ea >= slack and sign * eb >= slack and sign * ec >= slack:
                    d = ea * da + eb * db + ec * dc
                    if d < nearest[y, x]:
                        nearest[y, x] = d
                        samples[y, x] = value[f]
                ea += by - cy
                eb += cy - ay
                ec += ay - by
    for i in range(p0, p1 + 1):
        for j in range(q0, q1 + 1):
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
