"""Normal modes of the discrete shell about its equilibrium, and what they are.

The generalized eigenproblem ``K u = omega^2 M u`` (Hessian at the Newton equilibrium,
lumped mass, clamped mount) is solved with ``scipy.sparse.linalg.eigsh`` in shift-invert
mode about ``sigma`` (slightly below zero: ``K - sigma M`` is positive definite at a stable
equilibrium, and the near-zero Bonnet mode of the non-Euclidean plate is found first). The
director angles have no mass: they are condensed out statically, ``S = K_xx - K_xd
K_dd^-1 K_dx`` on the positions, by one sparse factorization of the whole shifted
Hessian (``(S - sigma M)^-1 b`` is the position part of its solve with ``(b, 0)``).

A mode is named by what it does to the plate:

* **Bonnet**: mass-weighted overlap with the Bonnet tangent field dX/dtheta of the
  constrained motion (the geometry kernels) of at least ``BONNET_OVERLAP``;
* **flapping**: the normal displacement at the plate's edge is dominated by the lobes' own
  angular harmonic (m = order + 1) *in phase* with the lobes, and the principal axes do not
  turn (:func:`axis_rate` below ``AXES_FIXED`` of the Bonnet motion's): the lobes grow and
  shrink (the Bonnet motion is the same harmonic in quadrature: the lobes turn);
* **twist / tilt about the mount**: overlap of at least ``RIGID_OVERLAP`` with the rigid
  rotations about the centre normal / about the in-plane axes, which only the clamp resists
  (their frequencies depend on the clamp's radius, unlike the others);
* otherwise by the dominant harmonic m of the edge's normal displacement, "bending" or
  "in-plane" by where the kinetic energy is.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sps
import scipy.sparse.linalg as spla

from . import geometry
from .generated import shell as kernels
from .mesh import KINDS, disk
from .mesh import ring_plan as mesh_rings
from .shell import CLAMP_RADIUS, Shell, Statics, factorize
from .sheet import Sheet

BONNET_OVERLAP = 0.9
RIGID_OVERLAP = 0.9
IN_PHASE = 0.7  # |cos| of the phase between a mode's lobe harmonic and the lobes'
AXES_FIXED = 0.05  # |axis rate| relative to the Bonnet motion's
HARMONICS = 7  # m = 0..6 on the probe ring
SEARCH_LIMIT = 64  # modes searched at most for a mode asked for by name (``until``)


@dataclass(frozen=True)
class Mode:
    frequency: float  # Hz (negative: an unstable direction, -sqrt(|omega^2|)/2pi)
    shape: np.ndarray  # (n_vertices, 3), mass-normalized, zero at the clamp
    directors: np.ndarray  # (n_edges,) the director angles' part (rad per unit mode)
    label: str
    harmonic: int  # dominant m of the probe ring's normal displacement
    lobe_phase: float  # |cos| of its lobe harmonic's phase against the lobes'
    bonnet_overlap: float
    normal_fraction: float  # share of the kinetic energy in normal motion
    axis_rate: float  # principal-axis turn per unit mode, the mode scaled to |dX/dtheta|
    membrane_share: float  # share of u.K.u in stretching (see :func:`membrane_share`)


@dataclass(frozen=True)
class Spectrum:
    shell: Shell
    statics: Statics
    modes: list[Mode]

    def find(self, label: str) -> Mode | None:
        return next((m for m in self.modes if m.label == label), None)

    def table(self) -> list[dict]:
        return [{"rank": i + 1, "frequency_hz": m.frequency, "label": m.label,
                 "harmonic": m.harmonic, "lobe_phase": m.lobe_phase,
                 "bonnet_overlap": m.bonnet_overlap, "normal_fraction": m.normal_fraction,
                 "axis_rate": m.axis_rate, "membrane_share": m.membrane_share}
                for i, m in enumerate(self.modes)]


def bonnet_field(shell: Shell):
    """dX/dtheta of the constrained Bonnet motion at the preferred angle, (n_vertices, 3), and
    its director angles' rate (n_edges,); None for a plate without the family."""
    s = shell.sheet
    if not isinstance(s, Sheet):
        return None
    x = geometry.bonnet_velocity(shell.mesh.r, shell.mesh.phi, s.preferred_angle, s.c, s.R,
                                 order=s.order)
    step = 1e-6
    rate = (shell.rest_state(s.preferred_angle + step)
            - shell.rest_state(s.preferred_angle - step))[3 * shell.mesh.n_vertices:] / (2 * step)
    return x, rate


def _weights(shell: Shell):
    return np.repeat(shell.vertex_mass, 3)[shell.moving]


def overlap(shell: Shell, u: np.ndarray, v: np.ndarray) -> float:
    """Mass-weighted |<u, v>| / (|u| |v|) on the moving dofs."""
    m = _weights(shell)
    a, b = u.reshape(-1)[shell.moving], v.reshape(-1)[shell.moving]
    return float(abs(a @ (m * b)) / np.sqrt((a @ (m * a)) * (b @ (m * b))))


def rotation_overlap(shell: Shell, u: np.ndarray, x: np.ndarray, axes) -> float:
    """Norm of the mass-weighted projection of ``u`` on the rigid rotations of ``x`` about
    ``axes`` (unit 3-vectors), relative to |u|."""
    m = _weights(shell)
    basis = []
    for axis in axes:
        v = np.cross(axis, x).reshape(-1)[shell.moving]
        for b in basis:  # Gram-Schmidt in the mass inner product
            v = v - (b @ (m * v)) * b
        basis.append(v / np.sqrt(v @ (m * v)))
    a = u.reshape(-1)[shell.moving]
    a = a / np.sqrt(a @ (m * a))
    return float(np.sqrt(sum((b @ (m * a)) ** 2 for b in basis)))


def _symmetric(components):
    a11, a12, a22 = components.T
    return np.stack([np.stack([a11, a12], -1), np.stack([a12, a22], -1)], -2)


def principal_angles(shell: Shell, q: np.ndarray):
    """(angle, radius) per face of the state ``q``: the maximum principal direction of the
    discrete shape operator a^-1 II, as an angle (mod pi) from the reference phi = 0 axis
    (the convention of :func:`geometry.principal_direction_angle`), and the face's reference
    centroid radius."""
    uv = shell.mesh.uv
    angles, radii = [], []
    for kind in KINDS:
        stencil = shell.stencils[kind]
        forms = shell.forms(q, kind)
        # Forms in the edge basis (e1, e2) -> reference (u, v): E^-T F E^-1.
        inverse = np.linalg.inv(np.stack([uv[stencil[:, 1]] - uv[stencil[:, 0]],
                                          uv[stencil[:, 2]] - uv[stencil[:, 0]]], -1))
        first, second = (np.swapaxes(inverse, -1, -2) @ _symmetric(f) @ inverse
                         for f in (forms[:, :3], forms[:, 3:]))
        lower = np.linalg.inv(np.linalg.cholesky(first))
        _, vectors = np.linalg.eigh(lower @ second @ np.swapaxes(lower, -1, -2))
        direction = np.einsum("nji,nj->ni", lower, vectors[:, :, 1])  # L^-T y
        angles.append(np.arctan2(direction[:, 1], direction[:, 0]))
        radii.append(np.hypot(*uv[stencil[:, :3]].mean(1).T))
    return np.concatenate(angles), np.concatenate(radii)


def _turn(a, b):
    """b - a for directions mod pi, in (-pi/2, pi/2]."""
    return (b - a + np.pi / 2) % np.pi - np.pi / 2


def axis_rate(shell: Shell, q: np.ndarray, dq: np.ndarray, *, step: float = 1e-6) -> float:
    """Rate at which moving the state ``q`` along ``dq`` (positions and director angles)
    turns the principal directions (rad per unit of ``dq``), averaged over the faces of the
    annulus r_edge/4 < r < 3 r_edge/4."""
    n = 3 * shell.mesh.n_vertices
    scale = step * shell.mesh.r_edge / np.abs(dq[:n]).max()
    minus, radii = principal_angles(shell, q - scale * dq)
    plus, _ = principal_angles(shell, q + scale * dq)
    middle = (radii > shell.mesh.r_edge / 4) & (radii < 3 * shell.mesh.r_edge / 4)
    return float(_turn(minus, plus)[middle].mean() / (2 * scale))


def _ring_harmonics(shell: Shell, values: np.ndarray) -> np.ndarray:
    """Complex Fourier coefficients m = 0..HARMONICS-1 of a field on the probe ring."""
    on_ring = shell.mesh.ring == shell.probe_ring
    phi = shell.mesh.phi[on_ring]
    m = np.arange(HARMONICS)
    return (values[on_ring][:, None] * np.exp(-1j * m[None, :] * phi[:, None])).mean(0)


def _mass_norm(shell: Shell, u: np.ndarray) -> float:
    m = np.repeat(shell.vertex_mass, 3)
    return float(np.sqrt((m * u.reshape(-1) ** 2).sum()))


def membrane_share(shell: Shell, x: np.ndarray, shape: np.ndarray, omega2: float) -> float:
    """Stretching part of a mass-normalized mode's stiffness u.K.u = omega^2 (without the
    prestress term), as a share of it: about 0 for a bending mode the mesh resolves (the
    Bonnet motion is isometric), large where flat facets lock it."""
    total = 0.0
    for kind in KINDS:
        corners = shell.stencils[kind][:, :3]
        columns = [np.ascontiguousarray(a[corners][:, v, k]) for a in (x, shape)
                   for v in range(3) for k in range(3)]
        out = np.empty(len(corners))
        kernels.membrane_stiffness_array(*columns[:9], *columns[9:],
                                         *shell.parameters[kind][:3],
                                         *shell.parameters[kind][6:9], out)
        total += out.sum()
    return float(total / omega2) if omega2 > 0 else float("nan")


def classify(shell: Shell, q: np.ndarray, shape: np.ndarray, directors: np.ndarray,
             bonnet, bonnet_rate: float):
    """(label, harmonic, lobe phase, Bonnet overlap, normal fraction, axis rate)."""
    s = shell.sheet
    x = shell.positions(q)
    w = (shape * shell.rest_normals()).sum(1)
    mass = shell.vertex_mass
    normal_fraction = float((mass * w**2).sum() / (mass * (shape**2).sum(1)).sum())
    harmonics = _ring_harmonics(shell, w)
    harmonic = int(np.argmax(np.abs(harmonics)))
    frame = np.eye(3)
    rigid = ("twist about the mount" if rotation_overlap(shell, shape, x, frame[2:]) >= RIGID_OVERLAP
             else "tilt about the mount" if rotation_overlap(shell, shape, x, frame[:2])
             >= RIGID_OVERLAP else None) if shell.clamp == "inner" else None
    plain = f"m={harmonic} " + ("bending" if normal_fraction >= 0.5 else "in-plane")
    if bonnet is None:  # a plate without the associate family
        return rigid or plain, harmonic, float("nan"), 0.0, normal_fraction, float("nan")
    field, field_directors = bonnet
    lobes = s.order + 1
    mine = harmonics[lobes]
    theirs = _ring_harmonics(shell, x[:, 2])[lobes]
    phase = float(abs((mine * np.conj(theirs)).real) / (abs(mine) * abs(theirs) + 1e-300))
    bonnet_overlap = overlap(shell, shape, field)
    m = np.repeat(shell.vertex_mass, 3)
    sign = 1.0 if shape.reshape(-1) @ (m * field.reshape(-1)) >= 0 else -1.0
    scale = sign * _mass_norm(shell, field) / _mass_norm(shell, shape)
    rate = axis_rate(shell, q, scale * shell.state(shape, directors))
    if bonnet_overlap >= BONNET_OVERLAP:
        label = "Bonnet"
    elif rigid:
        label = rigid
    elif (harmonic == lobes and phase >= IN_PHASE and normal_fraction >= 0.5
          and abs(rate) <= AXES_FIXED * abs(bonnet_rate)):
        label = "flapping"
    else:
        label = plain
    return label, harmonic, phase, bonnet_overlap, normal_fraction, rate


class Condensed:
    """The shifted stiffness on the positions with the director angles condensed out, as the
    operators ``eigsh`` asks for in shift-invert mode."""

    def __init__(self, shell: Shell, k: sps.csr_matrix, sigma: float):
        self.n = n = int(shell.moving.sum())
        self.k, self.sigma = k, sigma
        self.lu = factorize(k - sigma * sps.block_diag([shell.mass, sps.csr_matrix(
            (k.shape[0] - n, k.shape[0] - n))]))
        self._directors = None

    def solve(self, b):
        """The whole solution (positions, directors) of the shifted system with (b, 0)."""
        return self.lu.solve(np.concatenate([b, np.zeros(self.k.shape[0] - self.n)]))

    def stiffness(self, v):
        """S v = K_xx v - K_xd K_dd^-1 K_dx v (the condensed stiffness)."""
        n, k = self.n, self.k
        if self._directors is None:
            self._directors = factorize(k[n:, n:])
        return k[:n, :n] @ v - k[:n, n:] @ self._directors.solve(k[n:, :n] @ v)

    def operators(self):
        shape = (self.n, self.n)
        return (spla.LinearOperator(shape, matvec=self.stiffness, dtype=float),
                spla.LinearOperator(shape, matvec=lambda b: self.solve(b)[:self.n], dtype=float))


def spectrum(shell: Shell, count: int = 8, *, statics: Statics | None = None,
             sigma: float = -1.0, until: str | None = None, progress=None) -> Spectrum:
    """The ``count`` lowest modes about the equilibrium (found if not given). With ``until``
    (a label, e.g. "flapping"), more modes are computed (doubling, at most SEARCH_LIMIT)
    until one carries it. ``progress(stage)`` is called at each stage."""
    n = int(shell.moving.sum())
    if count < 1 or count >= n:
        raise ValueError(f"count must be in [1, {n}), got {count}")
    report = progress or (lambda stage: None)
    statics = statics or shell.equilibrium(
        progress=lambda i, residual: report(f"Newton {i}: residual {residual:.1e}"))
    report("assemble")
    k = shell.stiffness(statics.q)
    report("factorize")
    condensed = Condensed(shell, k, sigma)
    stiffness, inverse = condensed.operators()
    bonnet = bonnet_field(shell)
    bonnet_rate = (axis_rate(shell, statics.q, shell.state(*bonnet)) if bonnet is not None
                   else float("nan"))
    nv = shell.mesh.n_vertices
    while True:
        report(f"eigsh ({count} modes)")
        values, vectors = spla.eigsh(stiffness, k=count, M=shell.mass, sigma=sigma,
                                     which="LM", OPinv=inverse)
        report("classify")
        modes = []
        for i in np.argsort(values):
            whole = condensed.solve((values[i] - sigma) * (shell.mass @ vectors[:, i]))
            full = np.zeros(shell.n_dofs)
            full[shell.free] = whole
            shape, directors = full[:3 * nv].reshape(-1, 3), full[3 * nv:]
            frequency = float(np.sign(values[i]) * np.sqrt(abs(values[i])) / (2 * np.pi))
            label, *facts = classify(shell, statics.q, shape, directors, bonnet, bonnet_rate)
            modes.append(Mode(frequency, shape, directors, label, *facts,
                              membrane_share(shell, statics.x, shape, float(values[i]))))
        found = until is None or any(m.label == until for m in modes)
        if found or count >= min(SEARCH_LIMIT, n - 1):
            break
        count = min(2 * count, SEARCH_LIMIT, n - 1)
    # Only the lowest mode of a kind carries its name; a second "flapping" is an overtone.
    seen = set()
    for i, mode in enumerate(modes):
        if mode.label in ("Bonnet", "flapping") and mode.label in seen:
            modes[i] = dataclasses.replace(mode, label=f"{mode.label} overtone")
        seen.add(mode.label)
    return Spectrum(shell, statics, modes)


def of_sheet(sheet, rings: int, count: int = 8, *, clamp_radius: float = CLAMP_RADIUS,
             until: str | None = None, progress=None) -> Spectrum:
    """Modes of ``sheet`` on the annulus of ``rings`` rings clamped at ``clamp_radius``."""
    shell = Shell(sheet, disk(rings, sheet.r_edge, clamp_radius))
    return spectrum(shell, count, until=until, progress=progress)


LISTED = ("Bonnet", "tilt about the mount", "twist about the mount", "m=0 bending", "flapping")


def convergence(sheet: Sheet, rings_list, count: int = 12, *,
                clamp_radius: float = CLAMP_RADIUS, labels=LISTED) -> list[dict]:
    """The lowest mode of each label in ``labels`` under mesh refinement (frequencies in Hz,
    None where a mesh has none), against the reduced model."""
    rows = []
    for rings in rings_list:
        result = of_sheet(sheet, rings, count, clamp_radius=clamp_radius, until="flapping")
        row = {"rings": rings, "dofs": int(result.shell.free.sum()),
               "spacing_m": result.shell.mesh.spacing,
               "newton_iterations": result.statics.iterations,
               "reduced_f0_hz": sheet.natural_frequency}
        for label in labels:
            mode = result.find(label)
            row[label] = mode.frequency if mode else None
        bonnet = result.find("Bonnet")
        row["bonnet_overlap"] = bonnet.bonnet_overlap if bonnet else None
        rows.append(row)
    return rows


def observed_order(coarse: float, middle: float, fine: float, ratio: float = 2.0) -> float:
    """Order p of a quantity converging as spacing**p, from three meshes refined by ``ratio``."""
    return float(np.log(abs((coarse - middle) / (middle - fine))) / np.log(ratio))


def richardson(coarse: float, fine: float, ratio: float, order: float) -> float:
    """Extrapolation of a quantity converging as spacing**order (ratio = coarse/fine spacing)."""
    return fine + (fine - coarse) / (ratio**order - 1)


def aging_scan(sheet: Sheet, agings, rings: int, count: int = 16, *,
               clamp_radius: float = CLAMP_RADIUS) -> list[dict]:
    """Bonnet and flapping frequencies against the aging delta (one mesh)."""
    rows = []
    for aging in agings:
        s = sheet.replace(aging=float(aging))
        result = of_sheet(s, rings, count, clamp_radius=clamp_radius)
        bonnet, flapping = result.find("Bonnet"), result.find("flapping")
        rows.append({"aging": float(aging),
                     "bonnet_hz": bonnet.frequency if bonnet else None,
                     "bonnet_overlap": bonnet.bonnet_overlap if bonnet else None,
                     "flapping_hz": flapping.frequency if flapping else None,
                     "reduced_f0_hz": s.natural_frequency})
    return rows


# The derived ratio bounds the stretching of facets that follow the isometric motion; the
# discrete Bonnet mode escapes most of it. Measured on the paper's sheet (annulus graded to a
# 3 mm clamp), Bonnet frequency over the reduced f0 against the ratio: 1.07 at 91 (h = 10 um,
# 20 rings; 40 rings: 1.07, the clamp's share), 1.17 at 283 (15 rings), 7.6 at 1382 (10
# rings); h = 1 um, 40 rings (585): the Bonnet mode is not among the 8 lowest.
LOCKING_ONSET = 100.0


def resolution(shell: Shell) -> dict:
    """Whether the mesh resolves the bending of the curved plate (``derive/shell.py``,
    ``locking_ratio``): facets that follow an isometric bending motion store the membrane
    strain s^2 kappa dk/12, s^4 kappa^2/(12 h^2 delta) of the Bonnet motion's bending energy
    (largest over the edges of the rest surface: length s, curvature kappa at the edge's
    midpoint). It grows as (s / l)^4 with the bending length l = sqrt(h / kappa), the width of
    a shell's bending boundary layers; the Bonnet mode locks above :data:`LOCKING_ONSET`."""
    s = shell.sheet
    x = shell.rest()
    edges = shell.mesh.edges
    length = np.linalg.norm(x[edges[:, 1]] - x[edges[:, 0]], axis=1)
    middle = shell.mesh.uv[edges].mean(1)
    kappa = shell.geometry.curvature(np.hypot(*middle.T))
    ratio = np.empty(length.shape)
    kernels.locking_ratio_array(length, np.full(length.shape, s.thickness), kappa,
                                np.full(length.shape, s.aging), ratio)
    worst = int(np.argmax(ratio))
    resolving = (length[worst] * (LOCKING_ONSET / ratio[worst]) ** 0.25 if ratio[worst] > 0
                 else float("inf"))
    return {"locking_ratio": float(ratio[worst]), "edge_m": float(length[worst]),
            "curvature_per_m": float(kappa[worst]),
            "bending_length_m": float(np.sqrt(s.thickness / kappa.max())) if kappa.max() > 0
            else float("inf"), "resolving_edge_m": float(resolving)}


def warnings(spectrum: Spectrum) -> list[str]:
    """What the reader must know before trusting the table."""
    out = []
    statics = spectrum.statics
    if not statics.converged:
        out.append(f"the equilibrium did not converge: Newton stopped after "
                   f"{statics.iterations} iterations at a decrement of {statics.decrement:.2g} J "
                   f"(residual {statics.residual:.2g}); the modes are about a state that is not "
                   f"an equilibrium (allow more iterations)")
    facts = resolution(spectrum.shell)
    if facts["locking_ratio"] > LOCKING_ONSET:
        out.append(f"the mesh does not resolve the bending length sqrt(h/kappa) = "
                   f"{1e3 * facts['bending_length_m']:.3g} mm: edges of "
                   f"{1e3 * facts['edge_m']:.3g} mm give a locking ratio "
                   f"{facts['locking_ratio']:.3g} > {LOCKING_ONSET:g}, the Bonnet mode is "
                   f"membrane-locked (too stiff); edges below "
                   f"{1e3 * facts['resolving_edge_m']:.3g} mm resolve it (more rings)")
    if isinstance(spectrum.shell.sheet, Sheet):
        if spectrum.find("Bonnet") is None:
            out.append(f"no mode among the {len(spectrum.modes)} lowest overlaps the Bonnet "
                       f"motion (>= {BONNET_OVERLAP}): ask for more modes, or refine the mesh")
        if spectrum.find("flapping") is None:
            out.append(f"no flapping mode among the {len(spectrum.modes)} lowest")
    return out


# Measured on 2 shared, loaded cores (paper-free-aged, 3 mm clamp, modes until flapping):
# 40 rings, 42912 free dofs: 0.79 GB peak, 52 s; 80 rings, 171072 dofs: 3.40 GB, 708 s. Peak
# memory ~ 0.2 GB + 0.59 GB (n / 42912)^1.25 (the sparse LU's fill), time ~ 50 s
# (n / 42912)^1.8, n the free dofs.
MEMORY_BASE, MEMORY_SCALE, MEMORY_POWER = 0.2e9, 0.59e9, 1.25
TIME_REFERENCE, TIME_DOFS, TIME_POWER = 50.0, 42912, 1.8


def resources(r_edge: float, rings: int, clamp_radius: float = CLAMP_RADIUS,
              count: int = 8) -> dict:
    """Estimated free dofs, peak memory (bytes) and time (s) of a modes run, before building
    anything: from the ring plan of the mesh (its vertex count V: 3 V positions and about
    3 V edges)."""
    vertices = sum(count for _, count, _ in mesh_rings(rings, r_edge, clamp_radius))
    dofs = 6 * vertices
    memory = (MEMORY_BASE + MEMORY_SCALE * (dofs / TIME_DOFS) ** MEMORY_POWER
              + 8.0 * dofs * (2 * count + 2))  # and the Lanczos vectors
    return {"dofs": dofs, "memory_bytes": float(memory),
            "seconds": float(TIME_REFERENCE * (dofs / TIME_DOFS) ** TIME_POWER)}
