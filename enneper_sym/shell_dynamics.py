"""The discrete shell in time: forces, the stepper's callbacks, and what to read off a run.

The shell of :mod:`enneper_sym.shell` (energy, gradient, sparse Hessian, Kelvin–Voigt
dissipation) plus, optionally, the magnetic drive of :mod:`enneper_sym.drive` as a force on
the vertices of the face that carries the sheet magnet (the generated ``dipole_face``: the
magnet at its material point, moment along the face's normal), integrated by the
energy-consistent midpoint of :mod:`enneper_sym.integrators.midpoint`:

* state: the free dofs of the shell (moving vertex positions, then free director angles);
* mass: the shell's lumped ``rho h Abar/3`` on positions; the director angles have no
  mass and no rotary inertia: their rows are the static balance, solved with the positions
  in every step (quasi-static condensation at the step's midpoint);
* the Rayleigh function of the forms' rates (tau = the sheet's viscosity) at the midpoint.

Observables of a configuration ``x``:

* the **Bonnet angle**: the theta minimizing the mass-weighted distance sum m |x - X(theta)|^2
  to the constrained associate family sampled at the vertices (away from the preferred
  angle, like the pendulum's), and the rms distance at the optimum, the non-isometric part;
* the **flapping amplitude**: the mass-weighted projection of that residual on modes.py's
  flapping mode, scaled so that the mode's largest vertex displacement is 1 (metres).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import minimize_scalar

from . import drive
from .generated import magnet as magnet_kernels
from .generated import shell as kernels
from .integrators.midpoint import SecondOrderSystem, solve_midpoint
from .shell import Shell, factorize

DRIVE_DOFS = 9  # the magnet's face: three vertices


def _face_of(shell: Shell, r_m, phi_m):
    """(vertices, barycentric weights) of the face of the reference disk holding (r_m, phi_m);
    a point on the edge circle outside the polygonal mesh goes to the nearest face's edge."""
    point = r_m * np.array([np.cos(phi_m), np.sin(phi_m)])
    faces = np.concatenate([stencil[:, :3] for stencil in shell.stencils.values()])
    uv = shell.mesh.uv[faces]  # (n, 3, 2)
    a, b, c = uv[:, 0], uv[:, 1], uv[:, 2]
    det = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]
    rel = point - a
    w1 = (rel[:, 0] * (c - a)[:, 1] - rel[:, 1] * (c - a)[:, 0]) / det
    w2 = ((b - a)[:, 0] * rel[:, 1] - (b - a)[:, 1] * rel[:, 0]) / det
    weights = np.stack([1 - w1 - w2, w1, w2], 1)
    e = int(np.argmax(weights.min(1)))
    if weights[e].min() < -0.5:
        raise ValueError(f"the magnet's point r_m = {r_m:g} m is not on the plate's mesh")
    w = np.clip(weights[e], 0.0, None)
    return faces[e], w / w.sum()


class Magnet:
    """The point-dipole drive on the shell: the sheet magnet on the face holding (r_m, phi_m)."""

    def __init__(self, shell: Shell, placement: drive.Placement, f: float):
        self.f, self.placement = float(f), placement
        self.vertices, self.weights = _face_of(shell, placement.r_m, placement.phi_m)
        pose = magnet_kernels.magnet_pose(0.0, *placement.args()[:6])
        x = shell.positions(shell.q_rest)[self.vertices]
        face = np.cross(x[1] - x[0], x[2] - x[0])
        # the moment is along N_rigid (derive/magnet.py); the face's sense may be opposite
        self.sign = float(np.sign(face @ np.asarray(pose[3:6])))
        self.centre, self.horizontal = np.asarray(pose[6:9]), np.asarray(pose[9:12])
        self.dofs = (3 * self.vertices[:, None] + np.arange(3)).ravel()

    def jet(self, x, t):
        """(U, gradient (9,), Hessian (9, 9)) of the dipole energy at positions x, time t."""
        p = self.placement
        values = kernels.dipole_face(*x[self.vertices].ravel(), *self.weights, *self.centre,
                                     *self.horizontal, t, self.f, self.sign * p.m1, p.m2,
                                     p.mu0, *drive.rotor_plane(p.plane))
        grad = np.array(values[1:1 + DRIVE_DOFS])
        hess = np.zeros((DRIVE_DOFS, DRIVE_DOFS))
        hess[np.triu_indices(DRIVE_DOFS)] = values[1 + DRIVE_DOFS:]
        hess = hess + np.triu(hess, 1).T
        return values[0], grad, hess


@dataclass
class Run:
    """A shell run: times, states (free dofs) and the energy balance's terms."""

    t: np.ndarray
    q: np.ndarray  # (n_times, n_dofs) full states
    solution: object  # integrators.Solution
    kinetic: np.ndarray
    elastic: np.ndarray
    dissipated: np.ndarray
    work: np.ndarray  # of the drive on the sheet


class ShellDynamics:
    """The stepper's callbacks for a shell (and a drive), on its free dofs."""

    def __init__(self, shell: Shell, magnet: Magnet | None = None, *, damped: bool = True):
        self.shell, self.magnet, self.damped = shell, magnet, damped
        nv = shell.mesh.n_vertices
        self.free = np.flatnonzero(shell.free)
        self.mass = np.concatenate([np.repeat(shell.vertex_mass, 3),
                                    np.zeros(shell.n_edges)])[self.free]
        self.base = shell.q_rest.copy()
        self._drive_rows = self._drive_positions = None
        if magnet is not None:
            where = np.full(3 * nv, -1)
            where[self.free[self.free < 3 * nv]] = np.arange(int((self.free < 3 * nv).sum()))
            self._drive_rows = where[magnet.dofs]
            self._drive_positions = shell.pair_positions(magnet.dofs)

    def full(self, qf):
        q = self.base.copy()
        q[self.free] = qf
        return q

    def elastic(self, qf):
        return self.shell.energy(self.full(qf))

    def drive_energy(self, qf, t):
        if self.magnet is None:
            return 0.0
        return self.magnet.jet(self.shell.positions(self.full(qf)), t)[0]

    def force(self, qf, uf, t):
        """(grad V, C u) on the free dofs (C u None: undamped)."""
        q = self.full(qf)
        u = np.zeros(self.shell.n_dofs)
        u[self.free] = uf
        gradient, viscous = self.shell.forces(q, u, None if self.damped else 0.0)
        if self.magnet is not None:
            _, du, _ = self.magnet.jet(self.shell.positions(q), t)
            moving = self._drive_rows >= 0  # the face's vertices not held by the clamp
            gradient[self._drive_rows[moving]] += du[moving]
        return gradient, viscous if self.damped else None

    def _hessian(self, qf, t):
        q = self.full(qf)
        _, _, k = self.shell.assemble(q, "free")
        if self.magnet is not None:
            _, _, ddu = self.magnet.jet(self.shell.positions(q), t)
            kept = self._drive_positions < k.data.size
            k.data[self._drive_positions[kept]] += ddu.ravel()[kept]
        return k

    def jacobian(self, qf, t):
        """(Hessian of V, C) on the free dofs (C None: undamped); C does not depend on the
        rate."""
        c = None
        if self.damped:
            c = self.shell.dissipation(self.full(qf), np.zeros(self.shell.n_dofs), "free")[2]
        return self._hessian(qf, t), c

    def energy(self, qf, t):
        return self.elastic(qf) + self.drive_energy(qf, t)

    def system(self) -> SecondOrderSystem:
        return SecondOrderSystem(self.mass, self.force, self.jacobian, self.energy, factorize)

    def condense(self, qf, t=0.0, iterations=20):
        """The director angles in static balance at fixed positions (Newton on the massless
        rows): a consistent start for the stepper."""
        qf = np.array(qf, dtype=float)
        angles = self.mass == 0
        for _ in range(iterations):
            g, _ = self.force(qf, np.zeros_like(qf), t)
            k = self._hessian(qf, t)
            step = factorize(k[angles][:, angles]).solve(-g[angles])
            qf[angles] += step
            if np.abs(step).max() < 1e-13:
                break
        return qf

    def run(self, q0, v0, t_end, *, dt, t_eval, rtol=None, progress=None) -> Run:
        """Integrate from the full state q0 (rates v0, full) to t_end; saves at t_eval."""
        qf = self.condense(q0[self.free])
        sol = solve_midpoint(self.system(), qf, v0[self.free], (0.0, t_end), dt=dt,
                             t_eval=t_eval, rtol=rtol, progress=progress)
        n = self.free.size
        states = np.array([self.full(y) for y in sol.y[:n].T])
        elastic = np.array([self.shell.energy(q) for q in states])
        b = sol.balance
        # path = sum of V(q1, t_m) - V(q0, t_m) = elastic change - (work of the drive)
        work = (elastic - elastic[0]) - b["potential_path"]
        return Run(sol.t, states, sol, b["kinetic"], elastic, b["dissipated"], work)


SCAN = 72  # members on the circle scanned when the nearest is not within the span


def bonnet_angle(shell: Shell, x, guess=0.0, span=0.6):
    """(theta, residual): the angle away from the preferred one whose family member is
    nearest x in the mass-weighted distance, and the rms distance there (m). Searched
    within ``span`` of ``guess``; a minimum on the window's end is no minimum: then the
    nearest of SCAN members around the circle, refined within a scan spacing."""
    m = shell.vertex_mass
    theta_bar = shell.sheet.preferred_angle

    def distance(theta):
        return float((m * ((x - shell.rest(theta_bar + theta)) ** 2).sum(1)).sum())

    def nearest(centre, half):
        return minimize_scalar(distance, bounds=(centre - half, centre + half),
                               method="bounded", options={"xatol": 1e-10})

    best = nearest(guess, span)
    if abs(abs(best.x - guess) - span) < 1e-6:
        circle = guess + 2 * np.pi * np.arange(SCAN) / SCAN
        start = circle[np.argmin([distance(theta) for theta in circle])]
        best = nearest(start, 2 * np.pi / SCAN)
        best.x = (best.x - guess + np.pi) % (2 * np.pi) - np.pi + guess  # nearest the guess
    return float(best.x), float(np.sqrt(best.fun / m.sum()))


def flapping_amplitude(shell: Shell, x, theta, mode) -> float:
    """Projection (m) of x - X(theta) on the flapping mode's shape (largest vertex
    displacement 1), in the mass inner product."""
    shape = mode.shape / np.linalg.norm(mode.shape, axis=1).max()
    m = shell.vertex_mass[:, None]
    residual = x - shell.rest(shell.sheet.preferred_angle + theta)
    return float((m * residual * shape).sum() / (m * shape * shape).sum())


def released(shell: Shell, theta0, statics=None):
    """The free release's start: the equilibrium (or the preferred member) moved along the
    family by theta0 (positions and director angles), at rest."""
    base = shell.q_rest if statics is None else statics.q
    theta_bar = shell.sheet.preferred_angle
    q = base + (shell.rest_state(theta_bar + theta0) - shell.rest_state(theta_bar))
    q[~shell.free] = base[~shell.free]
    return q


def free_release(sheet, rings, theta0, duration, dt, *, samples=None, progress=None) -> dict:
    """Release the shell of ``rings`` rings (clamped at CLAMP_RADIUS) from its equilibrium
    moved by ``theta0`` along the family, and fit the damped pendulum (fit.py's least
    squares, started from the pendulum's f0 and t_relax) to its Bonnet angle."""
    from . import fit
    from .mesh import disk
    from .shell import CLAMP_RADIUS

    shell = Shell(sheet, disk(rings, sheet.r_edge, CLAMP_RADIUS))
    statics = shell.equilibrium()
    q0 = released(shell, theta0, statics)
    t_eval = np.linspace(0.0, duration, samples or int(round(duration / dt / 2)) + 1)
    run = ShellDynamics(shell).run(q0, np.zeros_like(q0), duration, dt=dt, t_eval=t_eval,
                                   progress=progress)
    sol = run.solution
    if not sol.success:  # a fit to the part before the stop would pass for the release's
        raise RuntimeError(f"free release ({rings} rings, theta0 {theta0:g} rad, dt {dt:g} s): "
                           f"{sol.message} (stopped at t = {sol.t_final:.4g} s of "
                           f"{duration:g} s)")
    angles, residuals, guess = [], [], theta0
    for q in run.q:
        guess, residual = bonnet_angle(shell, shell.positions(q), guess)
        angles.append(guess), residuals.append(residual)
    angles = np.array(angles)
    start = {"theta0": theta0, "f0": sheet.natural_frequency,
             "t_relax": sheet.relaxation_time, "phase": 0.0, "offset": float(angles[-1])}
    fitted = fit.least_squares_fit(run.t, angles, start)
    total = run.kinetic + run.elastic + run.dissipated
    return {"rings": rings, "dt": dt, "theta0": theta0, "dofs": int(shell.free.sum()),
            "f0": fitted.values["f0"], "t_relax": fitted.values["t_relax"],
            "f0_error": fitted.errors["f0"], "t_relax_error": fitted.errors["t_relax"],
            "fit_rms": fitted.residual_rms, "pendulum_f0": sheet.natural_frequency,
            "pendulum_t_relax": sheet.relaxation_time,
            "residual_max": float(max(residuals)), "steps": sol.nsteps,
            "balance": float(np.abs(total - total[0]).max() / total[0]),
            "t": run.t, "theta": angles, "residual": np.array(residuals)}


def modal_relaxation(spectrum, mode) -> float:
    """t_relax = I/beta of a normal mode u (positions and director angles) under the shell's
    Kelvin–Voigt damping: T = u.M.u/2, D = u.C.u/2 per unit amplitude rate, so I = u.M.u,
    beta = u.C.u/2 (light damping: the undamped shape)."""
    shell = spectrum.shell
    u = shell.state(mode.shape, mode.directors)
    _, cu, _ = shell.dissipation(spectrum.statics.q, u)
    inertia = float((np.repeat(shell.vertex_mass, 3) * mode.shape.reshape(-1) ** 2).sum())
    return 2 * inertia / float(u @ cu)
