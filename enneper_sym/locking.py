"""The phase locking of a driven run as a property of its parameters, or chaos.

A driven run's n/m (``analysis.locking_ratio``) is a measurement only when it does not
depend on the integration: the run is repeated at the tight references the phase-diagram
bench uses (rtol 1e-11 against 1e-12, and 1e-11 started 1e-10 rad either side of the
preferred configuration, atol = rtol / 100 as in the shipped scenes), and the point is
chaotic when their fractions differ. Long driven runs near the spinning boundary can be
chaotic: there the n/m of any single run reflects roundoff, not the physics.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from . import analysis, engine, scene

REFERENCE_RTOL, SECOND_RTOL = 1e-11, 1e-12
PERTURBATION = 1e-10  # rad, of the initial angle
REFERENCES = ("reference", "second", "plus", "minus")


def tolerance_settings(rtol: float) -> list[str]:
    return [f"solver.rtol={rtol!r}", f"solver.atol={rtol / 100!r}"]


def reference_settings() -> dict[str, list[str]]:
    """Settings of the four tight references, by name."""
    start = lambda theta: [f"state.theta={theta!r}"]  # noqa: E731
    return {"reference": tolerance_settings(REFERENCE_RTOL),
            "second": tolerance_settings(SECOND_RTOL),
            "plus": tolerance_settings(REFERENCE_RTOL) + start(PERTURBATION),
            "minus": tolerance_settings(REFERENCE_RTOL) + start(-PERTURBATION)}


@dataclass(frozen=True)
class Locking:
    """|n/m| of the Bonnet angle and of the camera's orientation angle at the reference,
    with the spread over the four references; chaotic when their fractions differ."""

    ratio: float
    fraction: Fraction
    orientation_ratio: float
    orientation_fraction: Fraction
    ratios: tuple[float, ...]  # of the Bonnet angle, in REFERENCES order
    chaotic: bool


def of_scene(name: str, sets: list[str] = ()) -> Locking:
    """Run the scene at the four references (``sets`` applied first) and compare."""
    found = []
    for extra in reference_settings().values():
        run = engine.simulate(scene.load(name, [*sets, *extra]))
        transient, f = run.scene.time["transient"], run.scene.effects["magnet"]["f"]
        found.append([analysis.locking_ratio(run.t, series, f, transient) for series in
                      (run.theta, run.observables["orientation"])])
    (ratio, frac), (psi, psi_frac) = found[0]
    chaotic = any((abs(b[1]), abs(o[1])) != (abs(frac), abs(psi_frac)) for b, o in found)
    return Locking(abs(ratio), abs(frac), abs(psi), abs(psi_frac),
                   tuple(abs(b[0]) for b, _ in found), chaotic)
