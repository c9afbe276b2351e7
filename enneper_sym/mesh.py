"""Triangulated reference disk and the element stencils of the discrete shell.

The disk r <= r_edge of the paper's reference coordinates (r, phi) is cut into ``rings``
concentric rings of the hexagonal lattice: ring i has 6 i vertices at r = i r_edge / rings,
equally spaced in phi, so every triangle is close to equilateral and the mesh spacing is
r_edge / rings. Faces are counter-clockwise in (u, v) = (r cos phi, r sin phi).

An element is a face with the three vertices across its edges (edge i is opposite vertex i),
the stencil of :mod:`enneper_sym.derive.shell`. A face with an edge on the plate's edge is
rotated so that this edge is edge 0 (no face of this mesh has two).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DiskMesh:
    """Reference vertices (polar), faces, element stencils."""

    rings: int
    r_edge: float
    r: np.ndarray  # (n_vertices,)
    phi: np.ndarray
    ring: np.ndarray  # ring index of each vertex (0 = centre)
    faces: np.ndarray  # (n_faces, 3), counter-clockwise
    interior: np.ndarray  # (n_interior, 6) stencils
    boundary: np.ndarray  # (n_boundary, 5) stencils: face (edge 0 on the edge), then v4, v5

    @property
    def uv(self) -> np.ndarray:
        return np.stack([self.r * np.cos(self.phi), self.r * np.sin(self.phi)], -1)

    @property
    def spacing(self) -> float:
        return self.r_edge / self.rings

    @property
    def n_vertices(self) -> int:
        return self.r.size


def _hexagonal_faces(rings: int, start: list[int]) -> np.ndarray:
    def outer(i, k):
        return start[i] + k % (6 * i)

    def inner(i, k):
        return 0 if i == 1 else start[i - 1] + k % (6 * (i - 1))

    faces = []
    for i in range(1, rings + 1):
        for sector in range(6):
            for j in range(i):
                faces.append((outer(i, sector * i + j), outer(i, sector * i + j + 1),
                              inner(i, sector * (i - 1) + j)))
            for j in range(i - 1):
                faces.append((inner(i, sector * (i - 1) + j), outer(i, sector * i + j + 1),
                              inner(i, sector * (i - 1) + j + 1)))
    return np.array(faces, dtype=np.int64)


def _stencils(faces: np.ndarray):
    """Opposite vertex across each edge of each face (-1 on the plate's edge)."""
    across = -np.ones(faces.shape, dtype=np.int64)
    edges: dict[tuple[int, int], tuple[int, int]] = {}
    for f, face in enumerate(faces):
        for i in range(3):
            a, b = int(face[(i + 1) % 3]), int(face[(i + 2) % 3])
            key = (min(a, b), max(a, b))
            if key in edges:
                g, j = edges.pop(key)
                across[f, i], across[g, j] = faces[g, j], faces[f, i]
            else:
                edges[key] = (f, i)
    interior, boundary = [], []
    for face, opposite in zip(faces, across):
        open_edges = np.flatnonzero(opposite < 0)
        if open_edges.size == 0:
            interior.append(np.concatenate([face, opposite]))
            continue
        if open_edges.size > 1:
            raise ValueError("a face with two edges on the plate's edge")
        shift = int(open_edges[0])  # rotate so that the open edge is edge 0
        order = [(shift + k) % 3 for k in range(3)]
        boundary.append(np.concatenate([face[order], opposite[order][1:]]))
    return (np.array(interior, dtype=np.int64).reshape(-1, 6),
            np.array(boundary, dtype=np.int64).reshape(-1, 5))


def disk(rings: int, r_edge: float) -> DiskMesh:
    """The hexagonal-ring triangulation of the reference disk r <= r_edge."""
    if isinstance(rings, bool) or int(rings) != rings or rings < 2:
        raise ValueError(f"rings must be an integer >= 2, got {rings!r}")
    if not r_edge > 0:
        raise ValueError(f"r_edge must be > 0, got {r_edge!r}")
    rings = int(rings)
    r, phi, ring, start = [0.0], [0.0], [0], [0]
    for i in range(1, rings + 1):
        start.append(len(r))
        k = np.arange(6 * i)
        r += [i * r_edge / rings] * (6 * i)
        phi += list(2 * np.pi * k / (6 * i))
        ring += [i] * (6 * i)
    faces = _hexagonal_faces(rings, start)
    interior, boundary = _stencils(faces)
    return DiskMesh(rings, float(r_edge), np.array(r), np.array(phi),
                    np.array(ring, dtype=np.int64), faces, interior, boundary)
