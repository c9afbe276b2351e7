"""Before a scene runs: what it would cost, and what its observables need.

A run that would exceed the machine is refused with the estimate and the limit, not left to
fail in NumPy; a long one says how long it will take before it starts. The orientation's
camera and silhouette are checked over every Bonnet angle (the motion may reach any of
them), so a bad camera or a folding top view is refused before the integration, not after.
"""

from __future__ import annotations

import cmath
import dataclasses
import math
import time

from . import analysis, integrators, machine
from .integrators import stability
from .scene import Scene, SceneError

# Bytes held per output sample at the peak of a run, in float64 words: t, theta, omega and
# their copies through the integrator, the observables and the writers (measured with
# `bench --only memory`-style runs at 1e6 to 2.5e6 samples: 123 B/sample without
# observables, 164 with the orientation; these words round up).
WORDS_PER_SAMPLE = 16
WORDS_ORIENTATION = 6
WORDS_PER_EDGE_POINT = 3
WORDS_ENERGIES = 3
SNAPSHOT_BYTES = 17 * 49 * 3 * 8
# Writing and plotting cost per output sample (s), measured 5 to 25 us.
SECONDS_PER_SAMPLE = 2e-5
# A run is "long" when it is estimated above this; then the estimate is printed.
LONG_RUN_S = 10.0
# The prefix of the run that is integrated to measure the step rate (CALIBRATE_PREFIX
# periods of its fastest clock), when a run might be long (more than CALIBRATE_CYCLES).
CALIBRATE_CYCLES = 1e3
CALIBRATE_PREFIX = 100


def output_bytes(scene: Scene, samples: int) -> int:
    wanted = scene.observables
    words = (WORDS_PER_SAMPLE + WORDS_ORIENTATION * wanted["orientation"]
             + WORDS_PER_EDGE_POINT * len(wanted["edge_points"])
             + WORDS_ENERGIES * wanted["energies"])
    return int(8 * words * samples + SNAPSHOT_BYTES * len(wanted["snapshots"]))


def _fastest_frequency(scene: Scene) -> float:
    """Hz of the fastest clock of the scene: the sheet, the drive, the shaking."""
    clocks = [scene.sheet.natural_frequency]
    for effect in ("magnet", "shaking"):
        if effect in scene.effects:
            clocks.append(scene.effects[effect]["f"])
    if "damping" in scene.effects and scene.sheet.damping > 0 and not _implicit(scene):
        # an explicit method resolves the damping's decay; an implicit one steps over it
        clocks.append(1.0 / (2 * math.pi * scene.sheet.relaxation_time))
    return max(c for c in clocks if math.isfinite(c))


def _implicit(scene: Scene) -> bool:
    from . import engine

    method = scene.solver["method"]
    if method == "auto":
        return engine.is_stiff(scene)
    return integrators.canonical(method) in integrators.IMPLICIT


def _calibrate(scene: Scene):
    """(seconds, steps) per simulated second from integrating a short prefix."""
    from . import engine

    prefix = min(scene.time["duration"], CALIBRATE_PREFIX / _fastest_frequency(scene))
    short = dataclasses.replace(
        scene, time={**scene.time, "duration": prefix, "output_step": prefix,
                     "transient": 0.0},
        observables={**scene.observables, "orientation": False, "edge_points": (),
                     "snapshots": (), "energies": False})
    engine.simulate(short)  # compile or load the kernels first
    start = time.perf_counter()
    run = engine.simulate(short)
    seconds = time.perf_counter() - start
    steps = run.solution.nsteps if run.solution.nsteps >= 0 else run.solution.nfev
    return seconds / prefix, steps / prefix


def check(scene: Scene) -> list[str]:
    """Refuse (SceneError) what this machine cannot run or the observables cannot see;
    return notes (a time estimate for a long run)."""
    from . import engine

    src, duration = scene.source, scene.time["duration"]
    samples = engine.output_count(scene)
    need, limit = output_bytes(scene, samples), machine.memory_limit()
    if need > limit:
        raise SceneError(src, "time.output_step", f"{duration:g} s every "
                         f"{scene.time['output_step']:g} s is {samples:.3g} output samples, "
                         f"~{machine.gigabytes(need)} to hold, above the limit "
                         f"{machine.gigabytes(limit)} (half the memory available now): "
                         "lengthen time.output_step or shorten time.duration")
    _check_orientation(scene)
    notes = _check_fixed_step(scene)
    seconds = samples * SECONDS_PER_SAMPLE
    if duration * _fastest_frequency(scene) > CALIBRATE_CYCLES:
        per_second, steps_per_second = _calibrate(scene)
        seconds += per_second * duration
        steps = steps_per_second * duration
        if steps > scene.solver["max_steps"]:
            notes.append(f"estimated ~{steps:.2g} steps, more than solver.max_steps = "
                         f"{scene.solver['max_steps']}: the run will stop early (status -1)")
            seconds = min(seconds, per_second / steps_per_second * scene.solver["max_steps"]
                          + samples * SECONDS_PER_SAMPLE)
    if seconds > LONG_RUN_S:
        notes.insert(0, f"estimated {duration_text(seconds)} ({samples:.3g} output samples, "
                        f"~{machine.gigabytes(need)})")
    return notes


# A fixed step that takes fewer steps than this per period of the fastest linear motion
# is stable but coarse: the run says so (RK4's phase error is ~(omega h)^4/120 per step).
STEPS_PER_PERIOD = 20


def linear_rates(scene: Scene):
    """The eigenvalues lambda of the scene's motion linearized about theta = 0, with the
    drive's parametric stiffness at its largest (k (1 + eps gamma)): the rates a fixed
    step has to resolve."""
    sheet = scene.sheet
    k, inertia = sheet.stiffness, sheet.inertia
    beta = sheet.damping if "damping" in scene.effects else 0.0
    if "magnet" in scene.effects and k > 0:
        from . import engine

        k *= 1.0 + abs(engine.mathieu_coefficients(scene).eps_gamma)
    disc = cmath.sqrt(beta * beta - k * inertia)  # exactly imaginary when undamped
    return [(-beta + disc) / inertia, (-beta - disc) / inertia]


def _check_fixed_step(scene: Scene) -> list[str]:
    """Refuse a fixed step beyond the method's linear stability limit at the scene's rates
    (the run would grow without bound and report success); note a coarse one."""
    method = scene.solver["method"]
    if method == "auto" or integrators.canonical(method) not in integrators.FIXED:
        return []
    name = integrators.canonical(method)
    record, dt = integrators.TABLEAUS[name], scene.solver["dt"]
    rates = [z for z in linear_rates(scene) if z != 0]
    if not rates:
        return []
    if all(stability.stable(record, dt * z) for z in rates):
        fastest = max(abs(z) for z in rates)
        per_period = 2 * math.pi / (fastest * dt)
        if per_period < STEPS_PER_PERIOD:
            return [f"solver.dt: {dt:g} s is stable for {name} but resolves the fastest "
                    f"linear motion (|lambda| = {fastest:.3g} /s) with {per_period:.3g} steps "
                    f"a period only: expect a large phase error"]
        return []
    hi = dt
    lo = 0.0
    for _ in range(60):  # the largest stable step, by bisection on the step
        mid = 0.5 * (lo + hi)
        stable = all(stability.stable(record, mid * z) for z in rates)
        lo, hi = (mid, hi) if stable else (lo, mid)
    fastest = max(abs(z) for z in rates)
    raise SceneError(scene.source, "solver.dt", f"{dt:g} s is beyond {name}'s linear stability "
                     f"limit at this scene's fastest rate |lambda| = {fastest:.3g} /s "
                     f"(h |lambda| = {dt * fastest:.3g}; {name} is stable to "
                     f"{stability.imaginary_limit(record):.3g} on the imaginary axis): the run "
                     f"would grow without bound; take dt < {lo:.3g} s")


def duration_text(seconds: float) -> str:
    for unit, size in (("years", 3.15e7), ("days", 86400), ("hours", 3600), ("min", 60)):
        if seconds >= 2 * size:
            return f"~{seconds / size:.3g} {unit}"
    return f"~{seconds:.3g} s"


def _check_orientation(scene: Scene):
    wanted, sheet, src = scene.observables, scene.sheet, scene.source
    if not wanted["orientation"]:
        return
    try:
        analysis.orientation_of(sheet.c, sheet.R, sheet.r_edge, wanted["camera_height"],
                                sheet.order)
    except analysis.CameraBelowPlate as err:
        raise SceneError(src, "observables.camera_height", f"{err}: over its Bonnet motion "
                         "the plate rises to the camera or above it") from None
    except analysis.FoldedSilhouette:
        raise SceneError(src, "sheet.r_edge", f"{sheet.r_edge:g} m: at some Bonnet angle the "
                         "top view of the plate folds over itself, so the silhouette's "
                         "moments (observables.orientation) are not a simple projection: "
                         "use a smaller r_edge or orientation = false") from None
    except analysis.IsotropicSilhouette as err:
        raise SceneError(src, "observables.orientation", f"{err} (order {sheet.order})") \
            from None
