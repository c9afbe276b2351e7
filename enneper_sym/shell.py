"""The discrete non-Euclidean shell of a sheet: energy, gradient, sparse Hessian, mass, statics.

The plate energy of the reduction (ESK, see :mod:`enneper_sym.derive.energy`) on the
triangulated reference disk of :mod:`enneper_sym.mesh`, with the element energies,
gradients and Hessians of :mod:`enneper_sym.derive.shell`:

* reference first form of each face from its edge lengths in the reference metric
  ``Omega(r)^2 (du^2 + dv^2)`` (8-point Gauss–Legendre along the straight reference edge:
  every member of the associate family is sampled alike, none is stress-free by fiat);
* reference second form ``bbar = delta * II(X(theta_bar))``, the discrete second form of
  the preferred surface (so the shell, delta = 1, is exactly stress-free there);
* lumped mass ``rho h Abar / 3`` per face corner (Kirchhoff–Love, leading order in h);
* the mount: every vertex within ``clamp_radius`` of the centre is held. The sample sits on
  a post, held by a screw through a 2 mm hole (Methods); the clamped radius is not given,
  :data:`CLAMP_RADIUS` = 3 mm (screw head and washer) is our estimate. A clamp of finite
  radius is needed: the torsional and tilting stiffness of a clamp of radius a goes to zero
  with a (membrane shear around it ~ Y h a^2), so a one-vertex pin leaves three rigid
  rotations free and a one-ring clamp makes them mesh-dependent.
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
from .mesh import DiskMesh
from .sheet import Sheet

_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(8)
KINDS = ("interior", "boundary")
CLAMP_RADIUS = 3e-3  # m; our estimate, see the module docstring


@numba.njit(cache=True)
def _csr_positions(dofs, indptr, indices):
    """Index into the CSR data of every (i, j) dof pair of every element (row-major)."""
    n = dofs.shape[1]
    out = np.empty((dofs.shape[0], n * n), dtype=np.int64)
    for e in range(dofs.shape[0]):
        for i in range(n):
            row = dofs[e, i]
            for j in range(n):
                col = dofs[e, j]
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
def _scatter(values, dofs, positions, gradient, data):
    """Add element gradients and upper-triangle Hessians into the global arrays."""
    n = dofs.shape[1]
    for e in range(values.shape[0]):
        for i in range(n):
            gradient[dofs[e, i]] += values[e, 1 + i]
        k = 1 + n
        for i in range(n):
            for j in range(i, n):
                v = values[e, k]
                k += 1
                data[positions[e, i * n + j]] += v
                if j != i:
                    data[positions[e, j * n + i]] += v


@dataclass(frozen=True)
class Statics:
    """An equilibrium from Newton's method."""

    x: np.ndarray  # (n_vertices, 3)
    energy: float
    iterations: int
    residual: float  # max |force| on free dofs, N
    decrement: float  # last Newton decrement -g.d/2, J
    history: list = field(default_factory=list)


class Shell:
    """A sheet (:class:`Sheet`) discretized on a disk mesh (:class:`DiskMesh`)."""

    def __init__(self, sheet: Sheet, mesh: DiskMesh, *, clamp_radius: float = CLAMP_RADIUS):
        if abs(mesh.r_edge - sheet.r_edge) > 1e-12 * sheet.r_edge:
            raise ValueError("the mesh's r_edge is not the sheet's")
        clamp_rings = int(np.floor(clamp_radius / mesh.spacing * (1 + 1e-9)))
        if not 1 <= clamp_rings < mesh.rings:
            raise ValueError(
                f"clamp_radius {clamp_radius:g} m on a mesh of spacing {mesh.spacing:g} m "
                f"holds {clamp_rings} rings: need 1 <= rings held < {mesh.rings} (refine the "
                f"mesh to rings >= {int(np.ceil(mesh.r_edge / clamp_radius))})")
        self.sheet, self.mesh, self.clamp_radius = sheet, mesh, clamp_radius
        self.held_radius = clamp_rings * mesh.spacing  # whole rings within clamp_radius
        self.stencils = {"interior": mesh.interior, "boundary": mesh.boundary}
        self.dofs = {k: (3 * s[:, :, None] + np.arange(3)).reshape(len(s), -1)
                     for k, s in self.stencils.items()}
        self.n_dofs = 3 * mesh.n_vertices
        held = np.repeat(mesh.ring <= clamp_rings, 3)  # hexagon of the lattice
        self.free = ~held
        self._reference()

    # reference state ------------------------------------------------------------------
    def reference_length(self, a, b):
        """Length of the straight reference segment a -> b in the reference metric."""
        s = self.sheet
        uv = self.mesh.uv
        t = (_NODES + 1) / 2
        points = uv[a][:, None, :] * (1 - t)[None, :, None] + uv[b][:, None, :] * t[None, :, None]
        r = np.hypot(points[..., 0], points[..., 1])
        conformal = np.sqrt(geometry.metric(r, 0.0, 0.0, s.c, s.R, order=s.order)[..., 0, 0])
        return np.linalg.norm(uv[b] - uv[a], axis=1) * (conformal * _WEIGHTS / 2).sum(1)

    def rest(self, theta=None) -> np.ndarray:
        """Vertices on the constrained family member at total Bonnet angle ``theta``
        (default the preferred one)."""
        s = self.sheet
        theta = s.preferred_angle if theta is None else theta
        return geometry.surface(self.mesh.r, self.mesh.phi, theta, s.c, s.R, order=s.order)

    def _columns(self, kind, x):
        corners = x[self.stencils[kind]]  # (n_e, slots, 3)
        return [np.ascontiguousarray(corners[:, v, a]) for v in range(corners.shape[1])
                for a in range(3)]

    def forms(self, x, kind):
        """Discrete (a, II) of each element of ``kind``: (n_e, 6)."""
        columns = self._columns(kind, x)
        out = np.empty((len(self.stencils[kind]), 6))
        getattr(kernels, f"forms_{kind}_array")(*columns, out)
        return out

    def _reference(self):
        s = self.sheet
        x_bar = self.rest()
        self.parameters, area = {}, np.zeros(self.mesh.n_vertices)
        for kind, stencil in self.stencils.items():
            v0, v1, v2 = stencil[:, 0], stencil[:, 1], stencil[:, 2]
            lengths = [self.reference_length(v1, v2), self.reference_length(v0, v2),
                       self.reference_length(v0, v1)]
            face = np.empty((len(stencil), 4))
            kernels.reference_face_array(*lengths, face)
            bbar = s.aging * self.forms(x_bar, kind)[:, 3:]
            n = len(stencil)
            material = [np.full(n, v) for v in (s.thickness, s.young, s.poisson)]
            self.parameters[kind] = [np.ascontiguousarray(face[:, k]) for k in range(3)] + [
                np.ascontiguousarray(bbar[:, k]) for k in range(3)] + material
            for corner in range(3):
                np.add.at(area, stencil[:, corner], face[:, 3] / 3)
        self.vertex_mass = s.density * s.thickness * area

    @cached_property
    def mass(self) -> sps.csr_matrix:
        """Lumped mass matrix on the free dofs (kg)."""
        return sps.diags(np.repeat(self.vertex_mass, 3)[self.free]).tocsr()

    @cached_property
    def _pattern(self):
        rows = np.concatenate([np.repeat(d, d.shape[1], axis=1).ravel() for d in self.dofs.values()])
        cols = np.concatenate([np.tile(d, (1, d.shape[1])).ravel() for d in self.dofs.values()])
        pattern = sps.csr_matrix((np.ones(rows.size), (rows, cols)),
                                 shape=(self.n_dofs, self.n_dofs))
        pattern.sum_duplicates()
        pattern.sort_indices()
        positions = {k: _csr_positions(d, pattern.indptr, pattern.indices)
                     for k, d in self.dofs.items()}
        return pattern.indptr, pattern.indices, positions

    # energy, gradient, Hessian ----------------------------------------------------------
    def energy(self, x) -> float:
        """Total elastic energy (J) of the vertex positions ``x`` (n_vertices, 3)."""
        total = 0.0
        for kind in KINDS:
            out = np.empty(len(self.stencils[kind]))
            getattr(kernels, f"energy_{kind}_array")(*self._columns(kind, x),
                                                    *self.parameters[kind], out)
            total += out.sum()
        return total

    def assemble(self, x):
        """(energy, gradient (n_dofs,), Hessian (CSR, n_dofs x n_dofs)) at ``x``."""
        indptr, indices, positions = self._pattern
        data = np.zeros(indices.size)
        gradient = np.zeros(self.n_dofs)
        total = 0.0
        for kind in KINDS:
            n = self.dofs[kind].shape[1]
            values = np.empty((len(self.stencils[kind]), 1 + n + n * (n + 1) // 2))
            getattr(kernels, f"element_{kind}_array")(*self._columns(kind, x),
                                                     *self.parameters[kind], values)
            total += values[:, 0].sum()
            _scatter(values, self.dofs[kind], positions[kind], gradient, data)
        hessian = sps.csr_matrix((data, indices, indptr), shape=(self.n_dofs, self.n_dofs))
        return total, gradient, hessian

    def stiffness(self, x) -> sps.csr_matrix:
        """The Hessian on the free dofs (N/m)."""
        _, _, hessian = self.assemble(x)
        return hessian[self.free][:, self.free]

    # statics ---------------------------------------------------------------------------
    def equilibrium(self, x=None, *, max_iterations: int = 60) -> Statics:
        """Newton's method with a backtracking (Armijo) line search, from ``x`` (default the
        preferred surface). A direction that is not a descent direction (indefinite Hessian)
        is regularized with a multiple of the mass matrix until it is."""
        s = self.sheet
        x = (self.rest() if x is None else np.array(x, dtype=float)).copy()
        scale = s.young * s.thickness**3  # energy unit of the bending problem
        mass = self.mass
        history = []
        decrement = np.inf
        for iteration in range(1, max_iterations + 1):
            energy, gradient, hessian = self.assemble(x)
            g = gradient[self.free]
            k = hessian[self.free][:, self.free]
            shift = 0.0
            while True:
                step = spla.spsolve((k + shift * mass).tocsc(), -g)
                slope = g @ step
                if slope < 0:
                    break
                shift = max(10 * shift, 1.0)
            decrement = -slope / 2
            history.append((energy, float(np.abs(g).max()), decrement, shift))
            if decrement <= 1e-15 * scale:
                break
            full = np.zeros(self.n_dofs)
            full[self.free] = step
            alpha = 1.0
            while alpha > 1e-8:
                trial = x + alpha * full.reshape(-1, 3)
                if self.energy(trial) <= energy - 1e-4 * alpha * 2 * decrement:
                    break
                alpha /= 2
            else:  # no decrease to roundoff: the energy is flat at this scale
                break
            x = trial
        energy, gradient, _ = self.assemble(x)
        return Statics(x, energy, iteration, float(np.abs(gradient[self.free]).max()),
                       float(decrement), history)
