"""The discrete non-Euclidean shell of a sheet: energy, gradient, sparse Hessian, mass, statics.

The plate energy of the reduction (ESK, see :mod:`enneper_sym.derive.energy`) on the
triangulated reference disk or annulus of :mod:`enneper_sym.mesh`, with the element
energies, gradients and Hessians of :mod:`enneper_sym.derive.shell`:

* the state ``q`` is the vertices' positions (x, y, z per vertex, first) and one director
  angle per edge (then): the edge directors carry the slope across each edge, they have no
  mass;
* reference first form of each face from its edge lengths in the reference metric
  ``Omega(r)^2 (du^2 + dv^2)`` (8-point Gauss–Legendre along the straight reference edge:
  every member of the associate family is sampled alike, none is stress-free by fiat);
* reference second form ``bbar = delta * II(X(theta_bar))``, the discrete second form of
  the preferred surface with its unit normals at the edge midpoints as directors (so the
  shell, delta = 1, is exactly stress-free there);
* lumped mass ``rho h Abar / 3`` per face corner (Kirchhoff–Love, leading order in h);
* the mount: the plate is clamped on the circle ``r = clamp_radius`` (the mesh's inner
  circle, a ring of the mesh): its vertices are held at the preferred surface and the
  directors of its edges at the surface's normals, so the clamp holds position and slope.
  The sample sits on a post, held by a screw through a 2 mm hole (Methods); the clamped
  radius is not given, :data:`CLAMP_RADIUS` = 3 mm (screw head and washer, on the reference
  disk: a geodesic radius of 2.1 mm in the material) is our estimate. A clamp of finite
  radius is needed: the torsional and tilting stiffness of a clamp of radius a goes to zero
  with a (membrane shear around it ~ Y h a^2).

A :class:`FlatPlate` (flat reference metric, bbar = 0) is the classical Kirchhoff plate the
tests compare with Bessel-function frequencies; ``clamp="edge"`` clamps the outer circle.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

import numba
import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla

from . import geometry
from .generated import shell as kernels
from .mesh import KINDS, DiskMesh
from .sheet import Sheet

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(8)
CLAMP_RADIUS = 3e-3  # m; our estimate, see the module docstring


@dataclass(frozen=True)
class FlatPlate:
    """A flat, stress-free plate of radius r_edge on the reference disk (SI units)."""

    r_edge: float = 0.06
    thickness: float = 1e-3
    density: float = 1.1e3
    young: float = 1e6
    poisson: float = 0.3
    aging: float = 0.0
    preferred_angle: float = 0.0
    viscosity: float = 0.0

    def conformal(self, r):
        return np.ones_like(r)

    def surface(self, r, phi, theta):
        return np.stack([r * np.cos(phi), r * np.sin(phi), np.zeros_like(r)], -1)

    def normal(self, r, phi, theta):
        return np.broadcast_to([0.0, 0.0, 1.0], np.shape(r) + (3,)).copy()

    def curvature(self, r):
        return np.zeros_like(r)


class _Enneper:
    """The geometry kernels of an Enneper sheet, in the form the shell asks for."""

    def __init__(self, sheet: Sheet):
        self.sheet = sheet
        self.args = (sheet.c, sheet.R)

    def conformal(self, r):
        s = self.sheet
        return np.sqrt(geometry.metric(r, 0.0, 0.0, *self.args, order=s.order)[..., 0, 0])

    def surface(self, r, phi, theta):
        return geometry.surface(r, phi, theta, *self.args, order=self.sheet.order)

    def normal(self, r, phi, theta):
        return geometry.unit_normal(r, phi, theta, *self.args, order=self.sheet.order)

    def curvature(self, r):
        """Principal curvature (1/m) at radius r: sqrt(-K) (a minimal surface)."""
        s = self.sheet
        return np.sqrt(-geometry.gaussian_curvature(r, 0.0, s.preferred_angle, *self.args,
                                                    order=s.order))


def geometry_of(sheet):
    return _Enneper(sheet) if isinstance(sheet, Sheet) else sheet


def factorize(matrix):
    """Sparse LU of a symmetric matrix (SuperLU with diagonal pivots and the minimum degree
    ordering of A + A^T: on the shell's Jacobians at 20 rings 4.3 M entries in L + U against
    6.0 M with COLAMD and 10 M with its default pivoting, half the time of COLAMD's)."""
    return spla.splu(sps.csc_matrix(matrix), permc_spec="MMD_AT_PLUS_A",
                     diag_pivot_thresh=0.0, options={"SymmetricMode": True})


@numba.njit(cache=True)
def _csr_positions(dofs, indptr, indices):
    """Index into the CSR data of every (i, j) dof pair of every element (row-major); a pair
    with a dropped dof (index n, past the matrix) goes to the slot past the data."""
    n = dofs.shape[1]
    size, dropped = indptr.size - 1, indices.size
    out = np.empty((dofs.shape[0], n * n), dtype=np.int64)
    for e in range(dofs.shape[0]):
        for i in range(n):
            row = dofs[e, i]
            for j in range(n):
                col = dofs[e, j]
                if row == size or col == size:
                    out[e, i * n + j] = dropped
                    continue
                lo, hi = indptr[row], indptr[row + 1]
                while lo < hi:  # binary search in the sorted column indices of the row
                    mid = (lo + hi) // 2
                    if indices[mid] < col:
                        lo = mid + 1
                    else:
                        hi = mid
                out[e, i * n + j] = lo
    return out


@numba.njit(cache=True)
def _scatter(values, dofs, signs, positions, gradient, data):
    """Add element gradients and upper-triangle Hessians into the global arrays (a local
    director angle is its edge's times the sign of the face's sense)."""
    n = dofs.shape[1]
    for e in range(values.shape[0]):
        for i in range(n):
            gradient[dofs[e, i]] += signs[e, i] * values[e, 1 + i]
        k = 1 + n
        for i in range(n):
            for j in range(i, n):
                v = signs[e, i] * signs[e, j] * values[e, k]
                k += 1
                data[positions[e, i * n + j]] += v
                if j != i:
                    data[positions[e, j * n + i]] += v


@numba.njit(cache=True)
def _scatter_forces(values, dofs, signs, gradient, viscous):
    """Add the element rows of ``force_{kind}`` (gradient, then C u) into the global
    vectors."""
    n = dofs.shape[1]
    for e in range(values.shape[0]):
        for i in range(n):
            gradient[dofs[e, i]] += signs[e, i] * values[e, i]
            viscous[dofs[e, i]] += signs[e, i] * values[e, n + i]


@numba.njit(cache=True)
def _gather(x, phi, stencil, edges, sense, out):
    """The element kernels' columns: the corners' (x, y, z) in slot order, then the edges'
    director angles in the face's sense."""
    slots = stencil.shape[1]
    for e in range(stencil.shape[0]):
        for v in range(slots):
            for a in range(3):
                out[3 * v + a, e] = x[stencil[e, v], a]
        for i in range(3):
            out[3 * slots + i, e] = sense[e, i] * phi[edges[e, i]]


@dataclass(frozen=True)
class _Pattern:
    """Where the element rows go: ``where`` maps a dof to its row (``size``: dropped, a slot
    past the vector); the CSR structure of the kept pairs and, per element kind, the dofs'
    rows and the positions of their pairs in the CSR data."""

    size: int
    where: np.ndarray
    indptr: np.ndarray
    indices: np.ndarray
    dofs: dict
    positions: dict


@dataclass(frozen=True)
class Statics:
    """An equilibrium from Newton's method."""

    q: np.ndarray  # the state: positions, then director angles
    x: np.ndarray  # (n_vertices, 3) positions
    energy: float
    iterations: int
    residual: float  # max |generalized force| on free dofs (N, N m)
    decrement: float  # last Newton decrement -g.d/2, J
    history: list = field(default_factory=list)
    converged: bool = True  # the decrement reached the tolerance (not the iteration cap)


class Shell:
    """A sheet (:class:`Sheet` or :class:`FlatPlate`) discretized on a mesh (:class:`DiskMesh`),
    clamped on its inner circle (``clamp="inner"``, the mount) or its outer one (``"edge"``), or
    held nowhere (``"free"``: rates of the whole family, e.g. its dissipation)."""

    def __init__(self, sheet, mesh: DiskMesh, *, clamp: str = "inner"):
        if abs(mesh.r_edge - sheet.r_edge) > 1e-12 * sheet.r_edge:
            raise ValueError("the mesh's r_edge is not the sheet's")
        if clamp not in ("inner", "edge", "free"):
            raise ValueError(f"clamp must be 'inner', 'edge' or 'free', got {clamp!r}")
        if clamp == "inner" and mesh.r_inner == 0:
            raise ValueError("clamp='inner' needs an annulus (a mesh with r_inner > 0)")
        self.sheet, self.mesh, self.clamp = sheet, mesh, clamp
        self.geometry = geometry_of(sheet)
        # a ring of the mesh (none: a free plate, held nowhere)
        self.clamp_radius = {"inner": mesh.r_inner, "edge": mesh.r_edge, "free": np.nan}[clamp]
        self.stencils = mesh.stencils
        nv, self.n_edges = mesh.n_vertices, mesh.n_edges
        self.n_dofs = 3 * nv + self.n_edges
        self.dofs, self.signs = {}, {}
        for kind, stencil in self.stencils.items():
            coords = (3 * stencil[:, :, None] + np.arange(3)).reshape(len(stencil), -1)
            self.dofs[kind] = np.concatenate([coords, 3 * nv + mesh.element_edges[kind]], 1)
            self.signs[kind] = np.concatenate(
                [np.ones(coords.shape), mesh.element_sense[kind]], 1).astype(np.float64)
        clamped_ring = {"inner": 0, "edge": mesh.levels, "free": -1}[clamp]
        held_vertex = mesh.ring == clamped_ring
        held_edge = held_vertex[mesh.edges].all(1)  # the edges on the clamped circle
        self.free = ~np.concatenate([np.repeat(held_vertex, 3), held_edge])
        self.clamped = {"edge": mesh.boundary_on_edge, "inner": ~mesh.boundary_on_edge,
                        "free": np.zeros_like(mesh.boundary_on_edge)}[clamp]  # on the clamp
        self._reference()

    # the dof split -----------------------------------------------------------------------
    @property
    def moving(self) -> np.ndarray:
        """Free vertex coordinates (bool over the 3 n_vertices position dofs): they have mass."""
        return self.free[:3 * self.mesh.n_vertices]

    @property
    def probe_ring(self) -> int:
        """The ring whose displacement names a mode's harmonic: the free edge, else the
        middle ring."""
        return self.mesh.levels if self.clamp == "inner" else self.mesh.levels // 2

    def state(self, x, phi) -> np.ndarray:
        return np.concatenate([np.asarray(x, dtype=float).reshape(-1), phi])

    def positions(self, q) -> np.ndarray:
        return q[:3 * self.mesh.n_vertices].reshape(-1, 3)

    # reference state ------------------------------------------------------------------
    def reference_length(self, a, b):
        """Length of the straight reference segment a -> b in the reference metric."""
        uv = self.mesh.uv
        t = (_NODES + 1) / 2
        points = uv[a][:, None, :] * (1 - t)[None, :, None] + uv[b][:, None, :] * t[None, :, None]
        conformal = self.geometry.conformal(np.hypot(points[..., 0], points[..., 1]))
        return np.linalg.norm(uv[b] - uv[a], axis=1) * (conformal * _WEIGHTS / 2).sum(1)

    def rest(self, theta=None) -> np.ndarray:
        """Vertices on the constrained family member at total Bonnet angle ``theta``
        (default the preferred one)."""
        theta = self.sheet.preferred_angle if theta is None else theta
        return self.geometry.surface(self.mesh.r, self.mesh.phi, theta)

    def rest_normals(self, theta=None) -> np.ndarray:
        theta = self.sheet.preferred_angle if theta is None else theta
        return self.geometry.normal(self.mesh.r, self.mesh.phi, theta)

    def _edge_normals(self, x, theta):
        """Unit normals of the smooth member at the reference midpoints of the edges, oriented
        like the faces of ``x`` and projected orthogonal to its edges."""
        middle = self.mesh.uv[self.mesh.edges].mean(1)
        normal = self.geometry.normal(np.hypot(*middle.T), np.arctan2(middle[:, 1], middle[:, 0]),
                                      theta)
        facing = np.zeros(self.n_edges)
        for kind, stencil in self.stencils.items():
            face = np.cross(x[stencil[:, 1]] - x[stencil[:, 0]], x[stencil[:, 2]] - x[stencil[:, 0]])
            for i in range(3):
                edges = self.mesh.element_edges[kind][:, i]
                facing[edges] = (normal[edges] * face).sum(1)
        if (facing < 0).all():
            normal = -normal
        elif not (facing > 0).all():
            raise ValueError("the surface's normal is not oriented alike over the mesh")
        edge = x[self.mesh.edges[:, 1]] - x[self.mesh.edges[:, 0]]
        edge /= np.linalg.norm(edge, axis=1)[:, None]
        normal = normal - (normal * edge).sum(1)[:, None] * edge
        return normal / np.linalg.norm(normal, axis=1)[:, None]

    def rest_state(self, theta=None) -> np.ndarray:
        """The state on the family member at ``theta``: its vertices, and director angles that
        point every director along the member's normal at the edge's midpoint."""
        theta = self.sheet.preferred_angle if theta is None else theta
        x = self.rest(theta)
        normals = self._edge_normals(x, theta)
        phi = np.full(self.n_edges, np.nan)
        for kind, stencil in self.stencils.items():
            edges, sense = self.mesh.element_edges[kind], self.mesh.element_sense[kind]
            for i in range(3):
                if kind == "boundary" and i == 0:
                    corners = [stencil[:, 0], stencil[:, 1], stencil[:, 2]]
                    kernel = kernels.director_angle_boundary_array
                else:
                    slot = (i, (i + 1) % 3, (i + 2) % 3, {"interior": 3 + i, "boundary": 2 + i}[kind])
                    corners = [stencil[:, s] for s in slot]
                    kernel = kernels.director_angle_interior_array
                columns = [np.ascontiguousarray(x[c][:, a]) for c in corners for a in range(3)]
                n = normals[edges[:, i]]
                out = np.empty(len(stencil))
                kernel(*columns, *(np.ascontiguousarray(n[:, a]) for a in range(3)), out)
                phi[edges[:, i]] = sense[:, i] * out
        return self.state(x, phi)

    def forms(self, q, kind):
        """Discrete (a, II) of each element of ``kind``: (n_e, 6)."""
        out = np.empty((len(self.stencils[kind]), 6))
        getattr(kernels, f"forms_{kind}_array")(*self._columns(kind, q), *self._clamp[kind], out)
        return out

    def _reference(self):
        s = self.sheet
        q_bar = self.rest_state()
        x_bar = self.positions(q_bar)
        # Clamped boundary edges: director fixed at the preferred surface's normal, i.e. the
        # director of the rest state (edge 0 of the boundary element).
        normals = self._edge_normals(x_bar, s.preferred_angle)
        b = self.mesh.element_edges["boundary"][:, 0]
        self._clamp = {"interior": [], "boundary": [
            np.ascontiguousarray(normals[b, a]) for a in range(3)] + [
            np.where(self.clamped, 0.0, 1.0)]}
        self.parameters, area = {}, np.zeros(self.mesh.n_vertices)
        for kind, stencil in self.stencils.items():
            v0, v1, v2 = stencil[:, 0], stencil[:, 1], stencil[:, 2]
            lengths = [self.reference_length(v1, v2), self.reference_length(v0, v2),
                       self.reference_length(v0, v1)]
            face = np.empty((len(stencil), 4))
            kernels.reference_face_array(*lengths, face)
            bbar = s.aging * self.forms(q_bar, kind)[:, 3:]
            n = len(stencil)
            material = [np.full(n, v) for v in (s.thickness, s.young, s.poisson)]
            self.parameters[kind] = [np.ascontiguousarray(face[:, k]) for k in range(3)] + [
                np.ascontiguousarray(bbar[:, k]) for k in range(3)] + material + self._clamp[kind]
            for corner in range(3):
                np.add.at(area, stencil[:, corner], face[:, 3] / 3)
        self.vertex_mass = s.density * s.thickness * area
        self.q_rest = q_bar

    @cached_property
    def mass(self) -> sps.csr_matrix:
        """Lumped mass matrix on the moving (free vertex) dofs (kg)."""
        return sps.diags(np.repeat(self.vertex_mass, 3)[self.moving]).tocsr()

    def _pattern_of(self, kept) -> _Pattern:
        """The assembly onto the dofs ``kept`` (bool over n_dofs), in their order."""
        size = int(kept.sum())
        where = np.full(self.n_dofs, size)
        where[kept] = np.arange(size)
        dofs = {k: where[d] for k, d in self.dofs.items()}
        rows = np.concatenate([np.repeat(d, d.shape[1], axis=1).ravel() for d in dofs.values()])
        cols = np.concatenate([np.tile(d, (1, d.shape[1])).ravel() for d in dofs.values()])
        inside = (rows < size) & (cols < size)
        pattern = sps.csr_matrix((np.ones(inside.sum()), (rows[inside], cols[inside])),
                                 shape=(size, size))
        pattern.sum_duplicates()
        pattern.sort_indices()
        positions = {k: _csr_positions(d, pattern.indptr, pattern.indices)
                     for k, d in dofs.items()}
        return _Pattern(size, where, pattern.indptr, pattern.indices, dofs, positions)

    @cached_property
    def _patterns(self) -> dict:
        """The assemblies onto all dofs and onto the free ones (held dofs dropped)."""
        return {"all": self._pattern_of(np.ones(self.n_dofs, dtype=bool)),
                "free": self._pattern_of(self.free)}

    def pair_positions(self, dofs) -> np.ndarray:
        """Where the (i, j) pairs of the dofs ``dofs`` (full indices, row-major) sit in the data
        of the free-dof matrices (``dofs="free"``); a pair with a held dof: past its end."""
        pattern = self._patterns["free"]
        rows = pattern.where[np.asarray(dofs)]
        return _csr_positions(rows[None, :], pattern.indptr, pattern.indices)[0]

    def _columns(self, kind, q):
        n = self.mesh.n_vertices
        stencil = self.stencils[kind]
        out = np.empty((3 * stencil.shape[1] + 3, len(stencil)))
        _gather(q[:3 * n].reshape(-1, 3), q[3 * n:], stencil, self.mesh.element_edges[kind],
                self.mesh.element_sense[kind], out)
        return list(out)

    # energy, gradient, Hessian ----------------------------------------------------------
    def energy(self, q) -> float:
        """Total elastic energy (J) of the state ``q`` (positions, then director angles)."""
        total = 0.0
        for kind in KINDS:
            out = np.empty(len(self.stencils[kind]))
            getattr(kernels, f"energy_{kind}_array")(*self._columns(kind, q),
                                                    *self.parameters[kind], out)
            total += out.sum()
        return total

    def assemble(self, q, dofs="all"):
        """(energy, gradient, Hessian (CSR)) at the state ``q``, on all dofs or, ``dofs =
        "free"``, on the free ones (in their order)."""
        return self._summed("element", lambda kind: (*self._columns(kind, q),
                                                     *self.parameters[kind]), dofs)

    def dissipation(self, q, u, dofs="all"):
        """(D, C u, C (CSR)) of the Kelvin–Voigt Rayleigh function D = u.C(q).u/2 (W) at the
        state ``q`` and the rate ``u`` (positions, then director angles), tau the sheet's
        viscosity: the element kernels of derive/shell.py (``dissipation_of_rates``). On all
        dofs or the free ones (``dofs = "free"``)."""
        return self._summed("dissipation", lambda kind: (
            *self._columns(kind, q), *self._columns(kind, u), *self.parameters[kind],
            np.full(len(self.stencils[kind]), self.sheet.viscosity)), dofs)

    def forces(self, q, u, viscosity=None):
        """(elastic gradient, viscous force C u) on the free dofs at the state ``q`` and the
        rate ``u`` (full states), without the matrices (``force_{kind}``); ``viscosity``:
        tau (default the sheet's)."""
        pattern = self._patterns["free"]
        tau = self.sheet.viscosity if viscosity is None else viscosity
        gradient, viscous = np.zeros(pattern.size + 1), np.zeros(pattern.size + 1)
        for kind in KINDS:
            n = self.dofs[kind].shape[1]
            values = np.empty((len(self.stencils[kind]), 2 * n))
            getattr(kernels, f"force_{kind}_array")(
                *self._columns(kind, q), *self._columns(kind, u), *self.parameters[kind],
                np.full(len(self.stencils[kind]), tau), values)
            _scatter_forces(values, pattern.dofs[kind], self.signs[kind], gradient, viscous)
        return gradient[:-1], viscous[:-1]

    def _summed(self, name, arguments, dofs="all"):
        """(value, gradient, upper-triangle matrix as CSR) of the element kernels
        ``{name}_{kind}`` summed over the elements: each row is a value, its gradient and the
        upper triangle of its matrix, scattered with the element's dof signs."""
        pattern = self._patterns[dofs]
        data = np.zeros(pattern.indices.size + 1)  # the last slot takes the dropped pairs
        vector = np.zeros(pattern.size + 1)
        total = 0.0
        for kind in KINDS:
            n = self.dofs[kind].shape[1]
            values = np.empty((len(self.stencils[kind]), 1 + n + n * (n + 1) // 2))
            getattr(kernels, f"{name}_{kind}_array")(*arguments(kind), values)
            total += values[:, 0].sum()
            _scatter(values, pattern.dofs[kind], self.signs[kind], pattern.positions[kind],
                     vector, data)
        return total, vector[:-1], sps.csr_matrix(
            (data[:-1], pattern.indices, pattern.indptr), shape=(pattern.size, pattern.size))

    def stiffness(self, q) -> sps.csr_matrix:
        """The Hessian on the free dofs (moving positions, then free director angles)."""
        return self.assemble(q, "free")[2]

    @cached_property
    def _regularizer(self) -> sps.csr_matrix:
        """Mass on the positions and a rotary weight (vertex mass x spacing^2) on the
        director angles, on the free dofs: the metric of the Newton regularization."""
        weight = np.concatenate([np.repeat(self.vertex_mass, 3),
                                 np.full(self.n_edges, self.vertex_mass.mean()
                                         * self.mesh.spacing**2)])
        return sps.diags(weight[self.free]).tocsr()

    # statics ---------------------------------------------------------------------------
    def equilibrium(self, q=None, *, max_iterations: int = 400, progress=None) -> Statics:
        """Newton's method with a backtracking (Armijo) line search, from the state ``q``
        (default the preferred surface, :meth:`rest_state`). A direction that is not a descent
        direction (indefinite Hessian) is regularized with a multiple of the mass metric
        until it is. It stops when the Newton decrement -g.d/2 is below 1e-15 Y h^3, tried
        first with the last factorization (which saves the one that would only confirm it),
        or at ``max_iterations`` (``converged`` False: a 10 um sheet on 10 rings takes ~200,
        its line search halving the steps for most of them; the paper's sheet a few).
        ``progress(iteration, residual)`` is called after every step."""
        s = self.sheet
        q = (self.rest_state() if q is None else np.array(q, dtype=float)).copy()
        scale = s.young * s.thickness**3  # energy unit of the bending problem
        metric = self._regularizer
        history = []
        decrement = np.inf
        lu = None
        tolerance = 1e-15 * scale
        for iteration in range(1, max_iterations + 1):
            energy, g, k = self.assemble(q, "free")
            if lu is not None:  # converged? the last factorization tells, without a new one
                chord = -g @ lu.solve(-g) / 2
                if 0 <= chord <= tolerance:
                    decrement = chord
                    history.append((energy, float(np.abs(g).max()), decrement, 0.0))
                    break
            lu = None  # one factorization in memory at a time
            shift = 0.0
            while True:
                try:
                    lu = factorize(k + shift * metric)
                    step = lu.solve(-g)
                    slope = g @ step
                except RuntimeError:  # an exactly singular pivot: not a descent direction
                    slope = np.inf
                if slope < 0:
                    break
                shift = max(10 * shift, 1.0)
            decrement = -slope / 2
            history.append((energy, float(np.abs(g).max()), decrement, shift))
            if progress is not None:
                progress(iteration, float(np.abs(g).max()))
            if decrement <= tolerance:
                break
            full = np.zeros(self.n_dofs)
            full[self.free] = step
            alpha = 1.0
            while alpha > 1e-8:
                trial = q + alpha * full
                if self.energy(trial) <= energy - 1e-4 * alpha * 2 * decrement:
                    break
                alpha /= 2
            else:  # no decrease to roundoff: the energy is flat at this scale
                break
            q = trial
        energy, gradient, _ = self.assemble(q, "free")
        return Statics(q, self.positions(q).copy(), energy, iteration,
                       float(np.abs(gradient).max()), float(decrement), history,
                       bool(decrement <= tolerance))
