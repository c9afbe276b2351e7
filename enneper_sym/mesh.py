"""Triangulated reference disk or annulus and the element stencils of the discrete shell.

The disk r <= r_edge of the paper's reference coordinates (r, phi) is cut into ``rings``
concentric rings of the hexagonal lattice: ring i has 6 i vertices equally spaced in phi at
r = i r_edge / rings (ring 0 is the centre), so every triangle is close to equilateral and
the spacing is r_edge / rings.

The annulus r_inner <= r <= r_edge around a clamp keeps the disk's rings from i = m0 on and
puts a ring on the clamp's circle. A small clamp is where the modes that feel it vary fastest
(the membrane shear of a twist falls off as (r_inner/r)^2), so the mesh is graded towards it:
between r_inner and r_t = m0 r_edge / rings, m0 = ceil(GRADING * rings), rings of a constant
6 m0 vertices (staggered by half a spacing) at geometrically growing radii, the radial step
close to the tangential one. The whole mesh refines with ``rings``: at multiples of 5
(GRADING rings whole, m0 even) doubling ``rings`` halves every step, graded or not. A clamp
at or beyond r_t needs no grading: the disk's rings from i = round(r_inner / spacing) are
spread evenly over [r_inner, r_edge].

Consecutive rings are joined by one zipper rule (advance along the ring whose next vertex
comes first in angle, compared exactly as fractions of a turn, the inner one on ties), which
gives the hexagonal pattern between 6(i - 1) and 6 i vertices. Faces are counter-clockwise
in (u, v) = (r cos phi, r sin phi); the mesh is six-fold symmetric.

An element is a face with the three vertices across its edges (edge i is opposite vertex i
and runs v(i+1) -> v(i+2)), the stencil of :mod:`enneper_sym.derive.shell`, and its three
edges, each with the sign of the face's sense against the edge's own (from its lower to its
higher vertex index): the director angle of an edge is one number shared by its faces. A
face with an edge on the boundary is rotated so that this edge is edge 0 (no face of these
meshes has two).
"""

from __future__ import annotations

import math
from fractions import Fraction as _Turn
from dataclasses import dataclass

import numpy as np

KINDS = ("interior", "boundary")
GRADING = 0.4  # the graded rings reach r_t ~ GRADING r_edge


@dataclass(frozen=True)
class DiskMesh:
    """Reference vertices (polar), faces, edges, element stencils."""

    rings: int  # the resolution: the disk's rings, spacing r_edge / rings away from a clamp
    r_edge: float
    r_inner: float  # 0 for the disk
    r: np.ndarray  # (n_vertices,)
    phi: np.ndarray
    ring: np.ndarray  # ring of each vertex, 0 (centre or clamp circle) .. levels (edge)
    faces: np.ndarray  # (n_faces, 3), counter-clockwise
    edges: np.ndarray  # (n_edges, 2), lower vertex index first
    interior: np.ndarray  # (n_interior, 6) stencils
    boundary: np.ndarray  # (n_boundary, 5) stencils: face (edge 0 on the boundary), v4, v5
    element_edges: dict  # kind -> (n_elements, 3) edge of local edge i
    element_sense: dict  # kind -> (n_elements, 3) +-1: local sense against the edge's

    @property
    def uv(self) -> np.ndarray:
        return np.stack([self.r * np.cos(self.phi), self.r * np.sin(self.phi)], -1)

    @property
    def spacing(self) -> float:
        """The radial step of the outer rings (m)."""
        return float(self.r[-1] - self.r[self.ring == self.levels - 1][0])

    @property
    def levels(self) -> int:
        """The index of the edge's ring."""
        return int(self.ring[-1])

    @property
    def n_vertices(self) -> int:
        return self.r.size

    @property
    def n_edges(self) -> int:
        return len(self.edges)

    @property
    def stencils(self) -> dict:
        return {"interior": self.interior, "boundary": self.boundary}

    @property
    def boundary_on_edge(self) -> np.ndarray:
        """Per boundary element: True if its edge 0 is on the plate's edge (else on the inner
        circle)."""
        return self.ring[self.boundary[:, 1]] == self.levels


def _zip(inner: list, outer: list) -> list:
    """Faces between two rings, each a list of (vertex, angle as an exact fraction of a turn)
    in angle order from the same sector boundary; the centre (one vertex) is a fan."""
    if len(inner) == 1:
        centre = inner[0][0]
        return [(outer[k][0], outer[(k + 1) % len(outer)][0], centre) for k in range(len(outer))]
    faces, i, o = [], 0, 0
    n_in, n_out = len(inner), len(outer)
    while i < n_in or o < n_out:
        next_in = inner[(i + 1) % n_in][1] + (i + 1) // n_in
        next_out = outer[(o + 1) % n_out][1] + (o + 1) // n_out
        if o < n_out and (i == n_in or next_out < next_in):
            faces.append((outer[o % n_out][0], outer[(o + 1) % n_out][0], inner[i % n_in][0]))
            o += 1
        else:
            faces.append((inner[i % n_in][0], outer[o % n_out][0], inner[(i + 1) % n_in][0]))
            i += 1
    return faces


def _stencils(faces: np.ndarray):
    """Element stencils, edges and senses. Across each edge of each face the opposite vertex
    (-1 on the boundary); boundary faces rotated so that the open edge is edge 0."""
    across = -np.ones(faces.shape, dtype=np.int64)
    pending: dict[tuple[int, int], tuple[int, int]] = {}
    for f, face in enumerate(faces):
        for i in range(3):
            a, b = int(face[(i + 1) % 3]), int(face[(i + 2) % 3])
            key = (min(a, b), max(a, b))
            if key in pending:
                g, j = pending.pop(key)
                across[f, i], across[g, j] = faces[g, j], faces[f, i]
            else:
                pending[key] = (f, i)
    groups = {"interior": [], "boundary": []}
    for face, opposite in zip(faces, across):
        open_edges = np.flatnonzero(opposite < 0)
        if open_edges.size > 1:
            raise ValueError("a face with two edges on the boundary")
        shift = int(open_edges[0]) if open_edges.size else 0  # the open edge becomes edge 0
        order = [(shift + k) % 3 for k in range(3)]
        stencil = np.concatenate([face[order], opposite[order]])
        groups["boundary" if open_edges.size else "interior"].append(stencil)
    groups = {k: np.array(v, dtype=np.int64).reshape(-1, 6) for k, v in groups.items()}
    local = [(groups[k][:, (i + 1) % 3], groups[k][:, (i + 2) % 3]) for k in KINDS for i in range(3)]
    keys = np.unique(np.concatenate([np.stack([np.minimum(a, b), np.maximum(a, b)], 1)
                                     for a, b in local]), axis=0)
    n = faces.max() + 1
    code = keys[:, 0] * n + keys[:, 1]
    element_edges, element_sense = {}, {}
    for kind in KINDS:
        ends = [(groups[kind][:, (i + 1) % 3], groups[kind][:, (i + 2) % 3]) for i in range(3)]
        element_edges[kind] = np.stack(
            [np.searchsorted(code, np.minimum(a, b) * n + np.maximum(a, b)) for a, b in ends], 1)
        element_sense[kind] = np.stack([np.where(a < b, 1, -1) for a, b in ends], 1)
    boundary = groups["boundary"][:, [0, 1, 2, 4, 5]]
    return groups["interior"], boundary, keys, element_edges, element_sense


def ring_plan(rings: int, r_edge: float, r_inner: float = 0.0):
    """(radius, vertices per ring, stagger 0 or 1) of every ring, from the inside out."""
    spacing = r_edge / rings
    if r_inner == 0:
        return [(i * spacing, max(1, 6 * i), 0) for i in range(rings + 1)]
    m0 = max(1, math.ceil(GRADING * rings))
    outer = m0 * spacing
    # m0 k graded rings, k the half-integer nearest ln(r_t / r_inner): radial steps within
    # 20 % of the tangential ones, and a refinement that doubles m0 doubles them exactly.
    k = max(0.5, round(2 * math.log(outer / r_inner)) / 2) if r_inner < outer else 0.0
    graded = round(m0 * k)
    if graded < 1:  # a large clamp: the disk's rings from the clamp on, spread evenly
        first = max(1, round(r_inner / spacing))
        if first >= rings:
            raise ValueError(f"rings = {rings} leave no ring between r_inner and r_edge")
        step = (r_edge - r_inner) / (rings - first)
        return [(r_inner + (i - first) * step, 6 * i, 0) for i in range(first, rings + 1)]
    inner = [(r_inner * (outer / r_inner) ** (j / graded), 6 * m0, (graded - j) % 2)
             for j in range(graded)]
    return inner + [(i * spacing, 6 * i, 0) for i in range(m0, rings + 1)]


def disk(rings: int, r_edge: float, r_inner: float = 0.0) -> DiskMesh:
    """The triangulation of the reference disk r <= r_edge, or of the annulus
    r_inner <= r <= r_edge graded towards its inner circle."""
    if isinstance(rings, bool) or int(rings) != rings or rings < 2:
        raise ValueError(f"rings must be an integer >= 2, got {rings!r}")
    if not r_edge > 0:
        raise ValueError(f"r_edge must be > 0, got {r_edge!r}")
    if not 0 <= r_inner < r_edge:
        raise ValueError(f"r_inner must be in [0, r_edge), got {r_inner!r}")
    rings = int(rings)
    r, phi, ring, previous, faces = [], [], [], None, []
    for level, (radius, count, stagger) in enumerate(ring_plan(rings, float(r_edge), r_inner)):
        # angle of vertex k: (2 k + stagger) / (2 count) of a turn, kept exact for the zipper
        current = [(len(r) + k, _Turn(2 * k + stagger, 2 * count)) for k in range(count)]
        r += [radius] * count
        phi += [2 * np.pi * (2 * k + stagger) / (2 * count) for k in range(count)]
        ring += [level] * count
        if previous is not None:
            faces += _zip(previous, current)
        previous = current
    faces = np.array(faces, dtype=np.int64)
    interior, boundary, edges, element_edges, element_sense = _stencils(faces)
    return DiskMesh(rings, float(r_edge), float(r_inner), np.array(r), np.array(phi),
                    np.array(ring, dtype=np.int64), faces, edges, interior, boundary,
                    element_edges, element_sense)


def capped(mesh: DiskMesh) -> np.ndarray:
    """The faces of the whole plate's top view: the mesh's faces and, on an annulus, a fan
    over the clamp's hole from its inner circle to one more vertex (index n_vertices, the
    hole's centre, placed by the caller). The silhouette of a surface that does not fold
    in projection is bounded by its edge alone, so how the hole is filled does not matter."""
    if mesh.r_inner == 0:
        return mesh.faces
    circle = np.flatnonzero(mesh.ring == 0)  # in increasing angle
    fan = np.stack([circle, np.roll(circle, -1), np.full(circle.size, mesh.n_vertices)], 1)
    return np.concatenate([mesh.faces, fan])
