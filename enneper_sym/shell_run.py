"""`enneper-sym run` of a scene with ``model = "shell"``: the discrete shell in time.

The sheet of the scene on the annulus of ``[mesh]`` (``rings``, ``clamp_radius``), its
equilibrium moved along the family to the scene's ``state.theta`` (at the rate
``state.omega`` of the Bonnet motion), stepped by the energy-consistent midpoint at
``mesh.dt`` (:mod:`enneper_sym.shell_dynamics`); only the effects the scene calls for
enter (damping: the Kelvin–Voigt dissipation; magnet: the dipole on its face). Written:
``timeseries.csv`` (t, the Bonnet angle, the non-isometric residual, the flapping
amplitude, the energy balance's terms, and with ``observables.orientation`` the camera's
orientation angle of the vertices' silhouette), ``summary.json``, and ``shell.npz`` (t, the
vertex positions as float32, the faces with the clamp's hole capped, the edge vertex at
phi = 0) for ``enneper-sym render``.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path

import numpy as np

from . import analysis, machine
from . import modes as normal_modes
from . import shell_dynamics as sd
from .engine import placement
from .mesh import capped, disk
from .output import staged
from .scene import Scene, SceneError
from .shell import Shell

# Wall time per free dof and step of the release from pi/2 (`enneper-sym bench --only shell`,
# 5 to 20 rings, 1 to 8 ms, load ~3 on the 2-core machine: 1.5e-5 to 4.3e-5): an upper
# estimate.
SECONDS_PER_DOF_STEP = 5e-5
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
    positions = np.array([shell.positions(q) for q in run.q])
    for x in positions:
        guess, r = sd.bonnet_angle(shell, x, guess)
        theta.append(guess), residual.append(r)
        amplitude.append(sd.flapping_amplitude(shell, x, guess, flapping)
                         if flapping is not None else math.nan)
    faces = capped(shell.mesh)
    seen = silhouette_points(shell.mesh, positions)
    columns, orientation, notes = COLUMNS, None, []
    height = sc.observables["camera_height"]
    if sc.observables["orientation"]:
        start = analysis.orientation_angle(sheet.preferred_angle + theta[0], sheet.c, sheet.R,
                                           sheet.r_edge, height, sheet.order)[0]
        try:
            orientation = analysis.surface_orientation(seen, faces, height, start)
            columns = COLUMNS + ("orientation",)
        except (analysis.FoldedSilhouette, analysis.CameraBelowPlate) as err:
            notes.append(f"no orientation angle: {err}")  # the run itself stands
    series = dict(t=run.t, theta=np.array(theta), residual=np.array(residual),
                  flapping=np.array(amplitude), kinetic=run.kinetic, elastic=run.elastic,
                  dissipated=run.dissipated, work=run.work, orientation=orientation)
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
               "notes": notes,
               "energy_balance": float(np.abs(total - total[0]).max()
                                       / max(abs(total[0]), 1e-300))}
    marker = int(np.flatnonzero((shell.mesh.ring == shell.mesh.levels)
                                & (shell.mesh.phi == 0))[0])
    return {"series": series, "columns": columns, "summary": summary,
            "success": sol.success, "positions": seen, "faces": faces, "marker": marker,
            "camera_height": height}


def silhouette_points(mesh, positions):
    """Vertex positions (..., N, 3) with the clamp's centre appended on an annulus (the
    mean of its inner circle, the apex of :func:`mesh.capped`'s fan)."""
    if mesh.r_inner == 0:
        return positions
    centre = positions[..., mesh.ring == 0, :].mean(-2, keepdims=True)
    return np.concatenate([positions, centre], -2)


def write(result: dict, directory: Path) -> list[str]:
    with staged(Path(directory)) as tmp:
        with open(tmp / "timeseries.csv", "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(result["columns"])
            series = result["series"]
            for row in zip(*(series[c] for c in result["columns"])):
                writer.writerow([f"{v:.12g}" for v in row])
        np.savez_compressed(tmp / "shell.npz", t=series["t"], theta=series["theta"],
                            positions=result["positions"].astype(np.float32),
                            faces=result["faces"], marker=result["marker"],
                            scene=result["summary"]["scene"],
                            camera_height=np.nan if result["camera_height"] is None
                            else result["camera_height"])
        (tmp / "summary.json").write_text(json.dumps(result["summary"], indent=2) + "\n")
        names = sorted(p.name for p in tmp.iterdir())
    return names
