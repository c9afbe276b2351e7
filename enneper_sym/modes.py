"""Normal modes of the discrete shell about its equilibrium, and what they are.

The generalized eigenproblem ``K u = omega^2 M u`` (Hessian at the Newton equilibrium,
lumped mass, clamped mount) is solved with ``scipy.sparse.linalg.eigsh`` in shift-invert
mode about ``sigma`` (slightly below zero: ``K - sigma M`` is positive definite at a stable
equilibrium, and the near-zero Bonnet mode of the non-Euclidean plate is found first).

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
import scipy.sparse.linalg as spla

from . import geometry
from .mesh import disk
from .shell import CLAMP_RADIUS, KINDS, Shell, Statics
from .sheet import Sheet

BONNET_OVERLAP = 0.9
RIGID_OVERLAP = 0.9
IN_PHASE = 0.7  # |cos| of the phase between a mode's lobe harmonic and the lobes'
AXES_FIXED = 0.05  # |axis rate| relative to the Bonnet motion's
HARMONICS = 7  # m = 0..6 on the edge ring


@dataclass(frozen=True)
class Mode:
    frequency: float  # Hz (negative: an unstable direction, -sqrt(|omega^2|)/2pi)
    shape: np.ndarray  # (n_vertices, 3), mass-normalized, zero at the clamp
    label: str
    harmonic: int  # dominant m of the edge's normal displacement
    lobe_phase: float  # |cos| of its lobe harmonic's phase against the lobes'
    bonnet_overlap: float
    normal_fraction: float  # share of the kinetic energy in normal motion
    axis_rate: float  # principal-axis turn per unit mode, the mode scaled to |dX/dtheta|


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
                 "axis_rate": m.axis_rate}
                for i, m in enumerate(self.modes)]


def bonnet_field(shell: Shell) -> np.ndarray:
    """dX/dtheta of the constrained Bonnet motion at the preferred angle, (n_vertices, 3)."""
    s = shell.sheet
    return geometry.bonnet_velocity(shell.mesh.r, shell.mesh.phi, s.preferred_angle, s.c, s.R,
                                    order=s.order)


def overlap(shell: Shell, u: np.ndarray, v: np.ndarray) -> float:
    """Mass-weighted |<u, v>| / (|u| |v|) on the free dofs."""
    m = np.repeat(shell.vertex_mass, 3)[shell.free]
    a, b = u.reshape(-1)[shell.free], v.reshape(-1)[shell.free]
    return float(abs(a @ (m * b)) / np.sqrt((a @ (m * a)) * (b @ (m * b))))


def rotation_overlap(shell: Shell, u: np.ndarray, x: np.ndarray, axes) -> float:
    """Norm of the mass-weighted projection of ``u`` on the rigid rotations of ``x`` about
    ``axes`` (unit 3-vectors), relative to |u|."""
    m = np.repeat(shell.vertex_mass, 3)[shell.free]
    basis = []
    for axis in axes:
        v = np.cross(axis, x).reshape(-1)[shell.free]
        for b in basis:  # Gram-Schmidt in the mass inner product
            v = v - (b @ (m * v)) * b
        basis.append(v / np.sqrt(v @ (m * v)))
    a = u.reshape(-1)[shell.free]
    a = a / np.sqrt(a @ (m * a))
    return float(np.sqrt(sum((b @ (m * a)) ** 2 for b in basis)))


def _symmetric(components):
    a11, a12, a22 = components.T
    return np.stack([np.stack([a11, a12], -1), np.stack([a12, a22], -1)], -2)


def principal_angles(shell: Shell, x: np.ndarray):
    """(angle, radius) per face: the maximum principal direction of the discrete shape
    operator a^-1 II, as an angle (mod pi) from the reference phi = 0 axis (the convention of
    :func:`geometry.principal_direction_angle`), and the face's reference centroid radius."""
    uv = shell.mesh.uv
    angles, radii = [], []
    for kind in KINDS:
        stencil = shell.stencils[kind]
        forms = shell.forms(x, kind)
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


def axis_rate(shell: Shell, x: np.ndarray, u: np.ndarray, *, step: float = 1e-6) -> float:
    """Rate at which displacing ``x`` along ``u`` turns the principal directions (rad per
    unit of ``u``), averaged over the faces of the annulus r_edge/4 < r < 3 r_edge/4."""
    scale = step * shell.mesh.r_edge / np.abs(u).max()
    minus, radii = principal_angles(shell, x - scale * u)
    plus, _ = principal_angles(shell, x + scale * u)
    middle = (radii > shell.mesh.r_edge / 4) & (radii < 3 * shell.mesh.r_edge / 4)
    return float(_turn(minus, plus)[middle].mean() / (2 * scale))


def _edge_harmonics(shell: Shell, values: np.ndarray) -> np.ndarray:
    """Complex Fourier coefficients m = 0..HARMONICS-1 of a field on the edge ring."""
    on_edge = shell.mesh.ring == shell.mesh.rings
    phi = shell.mesh.phi[on_edge]
    m = np.arange(HARMONICS)
    return (values[on_edge][:, None] * np.exp(-1j * m[None, :] * phi[:, None])).mean(0)


def _mass_norm(shell: Shell, u: np.ndarray) -> float:
    m = np.repeat(shell.vertex_mass, 3)
    return float(np.sqrt((m * u.reshape(-1) ** 2).sum()))


def classify(shell: Shell, x: np.ndarray, shape: np.ndarray, bonnet: np.ndarray,
             bonnet_rate: float):
    s = shell.sheet
    normal = geometry.unit_normal(shell.mesh.r, shell.mesh.phi, s.preferred_angle, s.c, s.R,
                                  order=s.order)
    w = (shape * normal).sum(1)
    mass = shell.vertex_mass
    normal_fraction = float((mass * w**2).sum() / (mass * (shape**2).sum(1)).sum())
    coefficients = np.abs(_edge_harmonics(shell, w))
    harmonic = int(np.argmax(coefficients))
    lobes = s.order + 1
    mine = _edge_harmonics(shell, w)[lobes]
    theirs = _edge_harmonics(shell, x[:, 2])[lobes]
    phase = float(abs((mine * np.conj(theirs)).real) / (abs(mine) * abs(theirs) + 1e-300))
    bonnet_overlap = overlap(shell, shape, bonnet)
    m = np.repeat(shell.vertex_mass, 3)
    sign = 1.0 if shape.reshape(-1) @ (m * bonnet.reshape(-1)) >= 0 else -1.0
    rate = axis_rate(shell, x, sign * shape * _mass_norm(shell, bonnet) / _mass_norm(shell, shape))
    frame = np.eye(3)
    if bonnet_overlap >= BONNET_OVERLAP:
        label = "Bonnet"
    elif rotation_overlap(shell, shape, x, frame[2:]) >= RIGID_OVERLAP:
        label = "twist about the mount"
    elif rotation_overlap(shell, shape, x, frame[:2]) >= RIGID_OVERLAP:
        label = "tilt about the mount"
    elif (harmonic == lobes and phase >= IN_PHASE and normal_fraction >= 0.5
          and abs(rate) <= AXES_FIXED * abs(bonnet_rate)):
        label = "flapping"
    else:
        label = f"m={harmonic} " + ("bending" if normal_fraction >= 0.5 else "in-plane")
    return label, harmonic, phase, bonnet_overlap, normal_fraction, rate


def spectrum(shell: Shell, count: int = 8, *, statics: Statics | None = None,
             sigma: float = -1.0) -> Spectrum:
    """The ``count`` lowest modes about the equilibrium (found if not given)."""
    if count < 1 or count >= int(shell.free.sum()):
        raise ValueError(f"count must be in [1, {int(shell.free.sum())}), got {count}")
    statics = statics or shell.equilibrium()
    k = shell.stiffness(statics.x)
    values, vectors = spla.eigsh(k, k=count, M=shell.mass, sigma=sigma, which="LM")
    order = np.argsort(values)
    bonnet = bonnet_field(shell)
    bonnet_rate = axis_rate(shell, statics.x, bonnet)
    modes = []
    for i in order:
        shape = np.zeros(shell.n_dofs)
        shape[shell.free] = vectors[:, i]
        shape = shape.reshape(-1, 3)
        frequency = float(np.sign(values[i]) * np.sqrt(abs(values[i])) / (2 * np.pi))
        modes.append(Mode(frequency, shape,
                          *classify(shell, statics.x, shape, bonnet, bonnet_rate)))
    # Only the lowest mode of a kind carries its name; a second "flapping" is an overtone.
    seen = set()
    for i, mode in enumerate(modes):
        if mode.label in ("Bonnet", "flapping") and mode.label in seen:
            modes[i] = dataclasses.replace(mode, label=f"{mode.label} overtone")
        seen.add(mode.label)
    return Spectrum(shell, statics, modes)


def of_sheet(sheet: Sheet, rings: int, count: int = 8, *,
             clamp_radius: float = CLAMP_RADIUS) -> Spectrum:
    return spectrum(Shell(sheet, disk(rings, sheet.r_edge), clamp_radius=clamp_radius), count)


def convergence(sheet: Sheet, rings_list, count: int = 8, *,
                clamp_radius: float = CLAMP_RADIUS) -> list[dict]:
    """Bonnet and flapping frequencies under mesh refinement, against the reduced model."""
    rows = []
    for rings in rings_list:
        result = of_sheet(sheet, rings, count, clamp_radius=clamp_radius)
        bonnet, flapping = result.find("Bonnet"), result.find("flapping")
        rows.append({
            "rings": rings, "dofs": int(result.shell.free.sum()), "spacing_m": result.shell.mesh.spacing,
            "bonnet_hz": bonnet.frequency if bonnet else None,
            "bonnet_overlap": bonnet.bonnet_overlap if bonnet else max(
                m.bonnet_overlap for m in result.modes),
            "flapping_hz": flapping.frequency if flapping else None,
            "reduced_f0_hz": sheet.natural_frequency,
            "newton_iterations": result.statics.iterations,
        })
    return rows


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
