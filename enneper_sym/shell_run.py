"""`enneper-sym run` of a scene with ``model = "shell"``: the discrete shell in time.

The sheet of the scene on the annulus of ``[mesh]`` (``rings``, ``clamp_radius``), its
equilibrium moved along the family to the scene's ``state.theta`` (at the rate
``state.omega`` of the Bonnet motion), stepped by the energy-consistent midpoint at
``mesh.dt`` (:mod:`enneper_sym.shell_dynamics`); only the effects the scene calls for
enter (damping: the Kelvin–Voigt dissipation; magnet: the dipole on its face). Written:
``timeseries.csv`` (t, the Bonnet angle, the non-isometric residual, the flapping
amplitude, the energy balance's terms), ``summary.json``.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from . import machine
from . import modes as normal_modes
from . import shell_dynamics as sd
from .engine import placement
from .mesh import disk
from .output import staged
from .scene import Scene, SceneError
from .shell import Shell

# Wall time per free dof and step, measured with 5 and 10 rings (2 Newton factorizations
# and ~7 assemblies per step) on the loaded 2-core machine: an upper estimate.
SECONDS_PER_DOF_STEP = 2.5e-4
COLUMNS = ("t", "theta", "residual", "flapping", "kinetic", "elastic", "dissipated", "work")


def resources(sc: Scene) -> dict:
    """Free dofs, peak memory (bytes) and wall time (s) of the run, before building it."""
    m = sc.mesh
    need = normal_modes.resources(sc.sheet.r_edge, m["rings"], m["clamp_radius"], count=1)
    steps = math.ceil(sc.time["duration"] / m["dt"])
    return {"dofs": need["dofs"], "steps": steps, "memory_bytes": need["memory_bytes"],
            "seconds": SECONDS_PER_DOF_STEP * need["dofs"] * steps + need["seconds"]}


def check(sc: Scene) -> list[str]:
    """Refuse a run beyond the machine's memory; the estimate as a note."""
    need = resources(sc)
    limit = machine.memory_limit()
    if need["memory_bytes"] > limit:
        raise SceneError(sc.source, "mesh.rings", f"{sc.mesh['rings']} rings need about "
                         f"{machine.gigabytes(need['memory_bytes'])}, more than the "
                         f"{machine.gigabytes(limit)} this machine can give a run")
    return [f"shell run: {need['dofs']} dofs, {need['steps']} steps, about "
            f"{machine.gigabytes(need['memory_bytes'])} and {need['seconds']:.3g} s"]


def simulate(sc: Scene, progress: bool = True) -> dict:
    sheet, m = sc.sheet, sc.mesh
    shell = Shell(sheet, disk(m["rings"], sheet.r_edge, m["clamp_radius"]))
    statics = shell.equilibrium()
    magnet = (sd.Magnet(shell, placement(sc), sc.effects["magnet"]["f"])
              if "magnet" in sc.effects else None)
    dynamics = sd.ShellDynamics(shell, magnet, damped="damping" in sc.effects)
    theta0, omega0 = sc.state["theta"], sc.state["omega"]
    q0 = sd.released(shell, theta0, statics)
    step = 1e-6
    v0 = omega0 * (sd.released(shell, theta0 + step, statics)
                   - sd.released(shell, theta0 - step, statics)) / (2 * step)
    duration = sc.time["duration"]
    t_eval = np.arange(0.0, duration + 0.5 * sc.time["output_step"], sc.time["output_step"])
    t_eval = t_eval[t_eval <= duration]
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=duration, disable=None, unit="s", desc="shell",
                   bar_format="{l_bar}{bar}| {n:.3g}/{total:.3g} s [{elapsed}<{remaining}]")
    done = [0.0]

    def advance(t):
        if bar is not None:
            bar.update(t - done[0])
        done[0] = t

    run = dynamics.run(q0, v0, duration, dt=m["dt"], t_eval=t_eval, progress=advance)
    if bar is not None:
        bar.close()
    flapping = normal_modes.spectrum(shell, 8, statics=statics, until="flapping").find(
        "flapping")
    theta, residual, amplitude, guess = [], [], [], theta0
    for q in run.q:
        x = shell.positions(q)
        guess, r = sd.bonnet_angle(shell, x, guess)
        theta.append(guess), residual.append(r)
        amplitude.append(sd.flapping_amplitude(shell, x, guess, flapping)
                         if flapping is not None else math.nan)
    series = dict(t=run.t, theta=np.array(theta), residual=np.array(residual),
                  flapping=np.array(amplitude), kinetic=run.kinetic, elastic=run.elastic,
                  dissipated=run.dissipated, work=run.work)
    total = run.kinetic + run.elastic + run.dissipated - run.work
    sol = run.solution
    summary = {"scene": sc.name, "model": "shell", "rings": m["rings"],
               "dofs": int(shell.free.sum()), "dt": m["dt"], "status": sol.status,
               "message": sol.message, "method": sol.method, "nsteps": sol.nsteps,
               "nlu": sol.nlu, "final_theta": float(theta[-1]),
               "max_abs_theta": float(np.abs(theta).max()),
               "max_residual_m": float(max(residual)),
               "max_abs_flapping_m": float(np.nanmax(np.abs(amplitude)))
               if flapping is not None else None,
               "flapping_hz": flapping.frequency if flapping is not None else None,
               "energy_balance": float(np.abs(total - total[0]).max()
                                       / max(abs(total[0]), 1e-300))}
    return {"series": series, "summary": summary, "success": sol.success}


def write(result: dict, directory: Path) -> list[str]:
    with staged(Path(directory)) as tmp:
        with open(tmp / "timeseries.csv", "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(COLUMNS)
            series = result["series"]
            for row in zip(*(series[c] for c in COLUMNS)):
                writer.writerow([f"{v:.12g}" for v in row])
        (tmp / "summary.json").write_text(json.dumps(result["summary"], indent=2) + "\n")
        names = sorted(p.name for p in tmp.iterdir())
    return names
