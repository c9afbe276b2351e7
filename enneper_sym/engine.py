"""From a scene to a trajectory: compose the requested effects, integrate, and compute only
the observables the scene asks for."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import analysis, equation, geometry, integrators
from .scene import Scene

# What "auto" picks: an adaptive high-order method with error control for every scene
# (except a stiff one, see STIFF_METHOD below); the symplectic integrator is chosen
# explicitly (it cannot take damping or a drive).
AUTO_METHOD = "dop853"

# When "auto" switches to an implicit method instead. Overdamped, the fast mode decays at
# about 2/t_relax (t_relax = I/beta) while the motion the scene is about creeps at
# k/(2 beta): an explicit method's step is held by stability to a few t_relax whatever the
# tolerance, i.e. ~duration/t_relax steps (measured: dop853 takes ~6e5 steps for a
# light sheet, density 1e-2 kg/m^3, over 3 s, and exhausts max_steps at 1e-4 kg/m^3).
# The criterion is the stiffness ratio (2 beta)^2/(k I) = 4/(omega0 t_relax)^2 above
# STIFF_RATIO *and* more than STIFF_RELAXATIONS relaxation times in the run; either alone
# is harmless (a fresh plate, delta -> 0 at finite t_relax, is stiff in the ratio but its
# fast mode is gone in a few steps; many relaxation times of an underdamped sheet are
# oscillations an explicit method must resolve anyway). No shipped scene meets it.
STIFF_METHOD = "sdirk4"
# The regime counts the crossings of theta over the top (odd multiples of pi) after the
# transient, located by the integrators on the solution (not read off the output samples).
REGIME_EVENT = "over_top"
STIFF_RATIO = 400.0
STIFF_RELAXATIONS = 1e4


@dataclass
class Run:
    """A scene's trajectory and the observables it asked for."""

    scene: Scene
    solution: integrators.Solution
    method: str
    notes: list[str]
    observables: dict = field(default_factory=dict)

    @property
    def t(self):
        return self.solution.t

    @property
    def theta(self):
        """Bonnet angle away from the preferred one (rad)."""
        return self.solution.y[0]

    def summary(self) -> dict:
        """What the run found. The regime counts the crossings over the top after the
        transient (REGIME_EVENT), the locking ratio is a least-squares slope of the samples
        after it. A failed run (negative status) reports its failure and no regime or
        locking ratio; too few samples after the transient give no locking ratio, with the
        reason in the notes."""
        s, t, theta, sol = self.scene, self.t, self.theta, self.solution
        magnet = s.effects.get("magnet")
        transient = s.time["transient"]
        notes = list(self.notes)
        out = {
            "scene": s.name,
            "source": s.source,
            "status": sol.status,
            "message": sol.message,
            "method": self.method,
            "nfev": sol.nfev,
            "effects": sorted(s.effects),
            "t_final": float(sol.t_final),
            "regime": None,
            "final_theta": float(theta[-1]) if theta.size else None,
            "max_abs_theta": float(np.max(np.abs(theta))) if theta.size else None,
            "locking_ratio": None,
            "notes": notes,
        }
        if not sol.success:
            notes.append(f"the run failed (status {sol.status}: {sol.message}) at t = "
                         f"{sol.t_final:g} s of {s.time['duration']:g} s: no regime or "
                         "locking ratio")
            return out
        crossings = sol.t_events[sol.events.index(REGIME_EVENT)]
        out["regime"] = analysis.regime_of_crossings(crossings, transient)
        out["crossings_after_transient"] = int(np.count_nonzero(crossings >= transient))
        if magnet is not None:
            try:
                ratio, frac = analysis.locking_ratio(t, theta, magnet["f"], transient)
                out["locking_ratio"] = float(ratio)
                out["locking_fraction"] = str(frac)
            except analysis.TooFewSamples as err:
                notes.append(f"no locking ratio: {err}")
        return out


def effects_of(scene: Scene, notes=None):
    """The effects tuple for the equation of motion: only what the scene calls for (a
    tabulated drive says how well it matches the exact one in ``notes``)."""
    sheet = scene.sheet
    called = scene.effects
    damping = (sheet.damping,) if "damping" in called else None
    drive = table = None
    if "magnet" in called:
        magnet = called["magnet"]
        drive = equation.drive_parameters(magnet["moment"], **drive_parameters(scene))
        if magnet["drive_model"] == "tabulated":
            built = tabulate(drive, magnet["drive_tolerance"])
            drive, table = None, built.array
            if notes is not None:
                notes.append(built.note())
    # shaking, gravity: derived not to act on theta (equation.DERIVED_ZERO); nothing to pass
    return equation.make_effects((sheet.inertia, sheet.stiffness), damping, drive, table)


def tabulate(drive, tolerance):
    """The drive_table of an exact drive's parameter array (equation.DRIVE_PARAMETERS)."""
    from . import drive_table

    moment = "normal" if drive[-1] == equation.MOMENTS["normal"] else "radial"
    return drive_table.build(drive[:-1], moment, tolerance)


def placement(scene: Scene):
    """The magnets of a driven scene (enneper_sym.drive conventions)."""
    from . import drive

    sheet, m = scene.sheet, scene.effects["magnet"]
    return drive.Placement(sheet.c, sheet.R, m["r_m"], m["phi_m"], sheet.preferred_angle,
                           m["d"], m["m1"], m["m2"], m["plane"])


def drive_parameters(scene: Scene):
    """The magnet's parameters in the order of the generated torque kernel: (f, placement)."""
    values = (scene.effects["magnet"]["f"],) + placement(scene).args()
    return dict(zip(equation.TORQUE_PARAMETERS, values))


def output_count(scene: Scene) -> int:
    """How many output times the scene asks for (at most: snapshots may coincide)."""
    duration, step = scene.time["duration"], scene.time["output_step"]
    return int(math.floor(duration / step * (1 + 1e-12))) + 2 + len(scene.observables["snapshots"])


def output_times(scene: Scene) -> np.ndarray:
    return times_of(scene.time["duration"], scene.time["output_step"],
                    scene.observables["snapshots"])


def times_of(duration: float, step: float, snapshots=()) -> np.ndarray:
    """The output times of a run: every ``step`` from 0, the snapshots, the end."""
    n = int(math.floor(duration / step * (1 + 1e-12)))
    times = np.arange(n + 1) * step
    # n step may round to just past the end, or to within roundoff of it: the end itself
    times = times[times < duration - 1e-12 * duration]
    extra = [t for t in snapshots if 0 <= t <= duration]
    return np.unique(np.concatenate([times, extra, [duration]]))


def stiffness_ratio(scene: Scene) -> float:
    """(2 beta)^2/(k I) of a damped scene (0 without damping; inf for k = 0)."""
    if "damping" not in scene.effects:
        return 0.0
    sheet = scene.sheet
    beta, k, inertia = sheet.damping, sheet.stiffness, sheet.inertia
    if beta == 0.0:
        return 0.0
    return math.inf if k == 0.0 else (2.0 * beta) ** 2 / (k * inertia)


def is_stiff(scene: Scene) -> bool:
    """The criterion of STIFF_METHOD (see STIFF_RATIO and STIFF_RELAXATIONS)."""
    if "damping" not in scene.effects or scene.sheet.damping == 0.0:
        return False
    relaxations = scene.time["duration"] / scene.sheet.relaxation_time
    return stiffness_ratio(scene) > STIFF_RATIO and relaxations > STIFF_RELAXATIONS


def method_of(scene: Scene, notes=None) -> str:
    """The integration method a scene runs with ("auto" resolved; why, in ``notes``)."""
    method = scene.solver["method"]
    if method == "auto":
        if is_stiff(scene):
            method = STIFF_METHOD
            relaxations = scene.time["duration"] / scene.sheet.relaxation_time
            why = (f"solver: auto switched to {STIFF_METHOD} (implicit, L-stable SDIRK 4(3), "
                   f"compiled): stiff, (2 beta)^2/(k I) = {stiffness_ratio(scene):.3g} > "
                   f"{STIFF_RATIO:g} over {relaxations:.3g} relaxation times I/beta "
                   f"(> {STIFF_RELAXATIONS:g}); {AUTO_METHOD} would be held to steps of "
                   f"~t_relax by stability")
        else:
            method = AUTO_METHOD
            why = f"solver: auto chose {AUTO_METHOD} (adaptive, error-controlled)"
        if notes is not None:
            notes.append(why)
    return integrators.canonical(method)


def simulate(scene: Scene, progress: bool = False) -> Run:
    """Integrate the scene's equation of motion (a progress bar on the terminal if asked)."""
    notes = []
    method = method_of(scene, notes)
    for name, claim in equation.DERIVED_ZERO.items():
        if name in scene.effects:
            notes.append(f"{name}: its generalized force on theta is derived to vanish "
                         f"(ledger {claim}); it changes nothing")
    solver = scene.solver
    control = None
    if method in integrators.ADAPTIVE:
        control = integrators.StepControl(rtol=solver["rtol"], atol=solver["atol"])
    solution = integrators.solve(
        method, (scene.state["theta"], scene.state["omega"]), (0.0, scene.time["duration"]),
        effects_of(scene, notes), save=integrators.SaveAt(output_times(scene)), control=control,
        dt=solver["dt"], events=(REGIME_EVENT,), max_steps=solver["max_steps"],
        progress=progress)
    run = Run(scene, solution, method, notes)
    drift = energy_drift(run)
    if drift is not None and drift > ENERGY_DRIFT:
        notes.append(f"solver: the energy of this conservative run drifts by {drift:.3g} "
                     f"(relative, largest over the run, > {ENERGY_DRIFT:g}): "
                     f"{method} at dt = {solver['dt']:g} s does not conserve it; shorten dt")
    run.observables = observables(run)
    return run


# A conservative run's energy should stay within this of its start (relative).
ENERGY_DRIFT = 1e-3


def energy_drift(run: Run):
    """max |E(t) - E(0)| / E(0) of a conservative (undamped, undriven) run; None otherwise."""
    scene = run.scene
    if "damping" in scene.effects or "magnet" in scene.effects or not run.t.size:
        return None
    sheet = scene.sheet
    total = equation.energy(run.solution.y, np.array([sheet.inertia, sheet.stiffness])).sum(0)
    scale = abs(total[0]) if total[0] != 0 else np.max(np.abs(total))
    return float(np.max(np.abs(total - total[0])) / scale) if scale > 0 else 0.0


def observables(run: Run) -> dict:
    """The observables the scene asks for, and nothing else."""
    s, sheet = run.scene, run.scene.sheet
    wanted = s.observables
    total = run.theta + sheet.preferred_angle  # the geometry takes the total Bonnet angle
    out = {}
    if wanted["orientation"]:
        angle, ecc = analysis.orientation_angle(total, sheet.c, sheet.R, sheet.r_edge,
                                                wanted["camera_height"], sheet.order)
        out["orientation"] = angle
        out["orientation_eccentricity"] = ecc
    for phi in wanted["edge_points"]:
        out[f"edge_{math.degrees(phi):g}deg"] = geometry.surface(
            sheet.r_edge, phi, total, sheet.c, sheet.R, order=sheet.order)
    if wanted["snapshots"]:
        r, phi = np.meshgrid(np.linspace(0, sheet.r_edge, 17), np.linspace(0, 2 * np.pi, 49),
                             indexing="ij")
        for t in wanted["snapshots"]:
            k = int(np.argmin(np.abs(run.t - t)))
            out[f"snapshot_{t:g}s"] = geometry.surface(r, phi, total[k], sheet.c, sheet.R,
                                                       order=sheet.order)
    if wanted["energies"]:
        kinetic, elastic = equation.energy(run.solution.y, np.array([sheet.inertia,
                                                                     sheet.stiffness]))
        out["kinetic_energy"], out["elastic_energy"] = kinetic, elastic
    return out


def quantities(scene: Scene) -> dict:
    """The derived model quantities of a scene (SI), and for a driven scene its Mathieu form."""
    sheet = scene.sheet
    out = {
        "inertia": sheet.inertia,
        "stiffness": sheet.stiffness,
        "damping": sheet.damping,
        "natural_frequency_hz": sheet.natural_frequency,
        "relaxation_time_s": sheet.relaxation_time,
        "damped_frequency_hz": sheet.damped_frequency,
        "total_curvature": sheet.total_curvature,
        "critical_aging": sheet.critical_aging,
    }
    if "magnet" in scene.effects:
        if sheet.stiffness > 0:
            out["mathieu"] = mathieu(scene)
        else:  # the Mathieu form is normalised by omega0
            out["mathieu"] = None
            out["notes"] = [f"no Mathieu form: the stiffness k is 0 (aging {sheet.aging:g}: "
                            "no preferred Bonnet angle, f0 = 0), so there is no natural "
                            "frequency to drive at twice"]
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in out.items()}


# The instability regions `quantities` lists besides the principal 2:1 tongue: the next
# resonances (1:1, 2:3, 1:2), and the one the scene's own drive frequency lies in.
REPORTED_ORDERS = (1, 2, 3, 4)
MAX_DRIVE_ORDER = 40


def mathieu_coefficients(scene: Scene):
    """The driven scene's forced Mathieu coefficients (enneper_sym.drive)."""
    from . import drive

    sheet = scene.sheet
    return drive.coefficients(placement(scene), I=sheet.inertia, beta=sheet.damping,
                              k=sheet.stiffness, f=scene.effects["magnet"]["f"])


def mathieu(scene: Scene) -> dict:
    """The small-angle forced Mathieu form of a driven scene, its principal 2:1 tongue (by
    multiple scales and by Floquet numerics) and its other instability regions (Hz)."""
    from . import drive, floquet

    coef = mathieu_coefficients(scene)
    ms = drive.tongue_multiple_scales(coef)
    notes = [f"multiple scales: {ms.note}"] if ms.note else []
    try:
        order = 0
        if coef.w >= 2.0 / MAX_DRIVE_ORDER:
            order = floquet.tongue_order(coef.eps_mu, coef.eps_gamma, coef.w)
        else:
            notes.append(f"the drive's w = {coef.w:.3g} lies below the resonances examined "
                         f"(orders up to {MAX_DRIVE_ORDER}, w >= {2 / MAX_DRIVE_ORDER:.3g})")
        if order > MAX_DRIVE_ORDER:
            notes.append(f"the drive's w = {coef.w:.3g} lies in the tongue of order {order}, "
                         f"beyond the {MAX_DRIVE_ORDER} examined")
            order = 0
        regions = drive.regions_floquet(coef, sorted({*REPORTED_ORDERS, order} - {0}))
    except ValueError as err:  # a drive too strong to resolve its tongues
        regions = []
        notes.append(f"Floquet: {err}")
    principal = [r for r in regions if r.order == 1]
    fl = max(principal, key=lambda r: r.peak) if principal else None
    if fl is None and not any(n.startswith("Floquet: ") for n in notes):
        notes.append("Floquet: no principal tongue (below threshold)")
    inside = [r for r in regions if r.w_minus <= coef.w <= r.w_plus]
    for r in regions:
        if r.note:
            notes.append(f"Floquet {r.label}: {r.note}")

    def finite(v):
        return float(v) if math.isfinite(v) else None

    return {
        "notes": notes,
        "epsilon": coef.eps, "mu": coef.mu, "gamma": coef.gamma, "F": coef.F,
        "eps_mu": coef.eps_mu, "eps_gamma": coef.eps_gamma,
        "phase_gamma": coef.phase_g, "phase_F": coef.phase_F, "w": finite(coef.w),
        "f0_hz": coef.f0, "gamma_threshold": ms.gamma_c,
        "tongue_hz": [finite(ms.f_minus), finite(ms.f_plus)],
        "floquet_tongue_hz": ([fl.w_minus * coef.f0, fl.w_plus * coef.f0] if fl
                              else [None, None]),
        "instability_regions": [
            {"label": r.label, "order": r.order, "w": [r.w_minus, r.w_plus],
             "hz": [r.w_minus * coef.f0, r.w_plus * coef.f0]}
            for r in regions if r is not fl],
        "drive_region": inside[0].label if inside else None,
    }
