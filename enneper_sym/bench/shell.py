"""The shell in time: the wall time of 1 s of paper-free-aged at 20 rings, and what the step
and the mesh cost in accuracy.

Timing: the scene's release (theta0 = pi/2 from the shell's equilibrium, Kelvin–Voigt
damping), 20 rings, stepped by the midpoint at the benchmark's step ``DT`` for 1 s (--quick:
its first ``QUICK_STEPS`` steps, the 1 s extrapolated linearly and said so); wall time of
``ShellDynamics.run`` in a process whose kernels are loaded (the statics, once per shell, and
the observables apart). Accuracy: ``shell_dynamics.free_release`` from the same theta0 over
0.6 s, the damped pendulum fitted to the Bonnet angle: its f0 and t_relax against the step
(at 10 rings; 5, at 8 and 4 ms, with --quick), with the limit dt -> 0 by Richardson at
order 2 from the two finest steps (an assumption: the orders say whether it holds) and the
observed order from three consecutive steps (no limit assumed), and against the mesh (5, 10, 20
rings; 5 alone with --quick) at ``DT``, beside the Bonnet mode's values extrapolated in the
mesh (derive/shell.py ``RELEASE_EXTRAPOLATED``); and the release from the small angle
``SMALL_THETA0`` at the finest step (not with --quick), beside the Bonnet mode of the same
mesh: the amplitude's effect. The energy balance's largest drift (kinetic + elastic +
dissipated, relative to the start's).
"""

from __future__ import annotations

import math
import time

import numpy as np

from enneper_sym import scene
from enneper_sym import shell_dynamics as sd
from enneper_sym.derive.shell import RELEASE_EXTRAPOLATED, RELEASE_F_HZ, RELEASE_RINGS
from enneper_sym.derive.shell import RELEASE_T_RELAX_S
from enneper_sym.mesh import disk
from enneper_sym.shell import CLAMP_RADIUS, Shell

RINGS = 20
DT = 4e-3  # s, the target's step; what it costs in accuracy: the step table
DURATION = 1.0  # s of simulated time, the target's
TARGET_S = 60.0
QUICK_STEPS = 4
STEPS = (8e-3, 4e-3, 2e-3, 1e-3)  # s, the step study (--quick: 8 and 4 ms)
RELEASE = (math.pi / 2, 0.6)  # theta0 (rad, the scene's) and duration (s), accuracy runs
SMALL_THETA0 = 0.3  # rad, the small-angle release


def timing(quick=False, log=print) -> dict:
    """Wall time of the 20-ring release of paper-free-aged over 1 s (--quick: extrapolated)."""
    sc = scene.load("paper-free-aged")
    sheet = sc.sheet
    begun = time.perf_counter()
    shell = Shell(sheet, disk(RINGS, sheet.r_edge, CLAMP_RADIUS))
    statics = shell.equilibrium()
    statics_s = time.perf_counter() - begun
    dynamics = sd.ShellDynamics(shell)
    q0 = sd.released(shell, sc.state["theta"], statics)
    v0 = np.zeros_like(q0)
    dynamics.run(q0, v0, DT, dt=DT, t_eval=[DT])  # kernels loaded, nothing timed
    steps = QUICK_STEPS if quick else round(DURATION / DT)
    log(f"  shell: {RINGS} rings, {dynamics.free.size} dofs, {steps} steps of {DT * 1e3:g} ms")
    begun = time.perf_counter()
    run = dynamics.run(q0, v0, steps * DT, dt=DT, t_eval=[0.0, steps * DT])
    seconds = time.perf_counter() - begun
    sol = run.solution
    total = run.kinetic + run.elastic + run.dissipated
    per_second = seconds * DURATION / (steps * DT)
    log(f"  shell: {seconds:.1f} s for {steps * DT:g} s simulated ({sol.nfev / sol.nsteps:.1f} "
        f"iterations, {sol.nlu / sol.nsteps:.2f} factorizations a step)")
    return {"rings": RINGS, "dofs": int(dynamics.free.size), "dt": DT, "steps": sol.nsteps,
            "simulated_s": steps * DT, "seconds": seconds, "per_simulated_s": per_second,
            "extrapolated": steps * DT < DURATION, "statics_s": statics_s,
            "newton_per_step": sol.nfev / sol.nsteps, "lu_per_step": sol.nlu / sol.nsteps,
            "status": sol.message, "balance": float(np.abs(total - total[0]).max() / total[0]),
            "target_s": TARGET_S, "met": per_second <= TARGET_S}


def _release(sheet, rings, dt, log, theta0=RELEASE[0]) -> dict:
    begun = time.perf_counter()
    out = sd.free_release(sheet, rings, theta0, RELEASE[1], dt)
    log(f"  shell: {rings} rings, theta0 {theta0:.4g}, dt {dt * 1e3:g} ms: f0 {out['f0']:.6f} "
        f"Hz, t_relax {out['t_relax']:.6f} s, balance {out['balance']:.1e}, "
        f"{time.perf_counter() - begun:.0f} s")
    return {"rings": rings, "theta0": theta0, "dt": dt, "dofs": out["dofs"], "f0": out["f0"],
            "t_relax": out["t_relax"], "balance": out["balance"], "steps": out["steps"],
            "fit_rms": out["fit_rms"], "seconds": time.perf_counter() - begun}


def accuracy(quick=False, log=print) -> dict:
    """The release's fitted f0 and t_relax against the step and the mesh."""
    sheet = scene.load("paper-free-aged").sheet
    rings = 5 if quick else 10
    by_step = []
    for dt in STEPS[:2] if quick else STEPS:
        by_step.append(_release(sheet, rings, dt, log))
    fine, finer = by_step[-2], by_step[-1]
    ratio = fine["dt"] / finer["dt"]
    limit = {k: finer[k] + (finer[k] - fine[k]) / (ratio**2 - 1) for k in ("f0", "t_relax")}
    for row in by_step:
        for k in ("f0", "t_relax"):
            row[f"{k}_step_error"] = row[k] / limit[k] - 1
    # observed orders from three consecutive steps (no limit assumed), on the finest of them
    for a, b, c in zip(by_step, by_step[1:], by_step[2:]):
        for k in ("f0", "t_relax"):
            coarse, fine_ = abs(a[k] - b[k]), abs(b[k] - c[k])
            c[f"{k}_order"] = (math.log(coarse / fine_) / math.log(a["dt"] / b["dt"])
                               if coarse > 0 and fine_ > 0 else math.nan)
    by_mesh = []
    for n in (5,) if quick else (5, 10, RINGS):
        row = next((r for r in by_step if r["rings"] == n and r["dt"] == DT), None)
        if row is None:
            row = _release(sheet, n, DT, log)
        row = dict(row)
        row["f0_mesh_error"] = row["f0"] / RELEASE_EXTRAPOLATED[0] - 1
        row["t_relax_mesh_error"] = row["t_relax"] / RELEASE_EXTRAPOLATED[1] - 1
        by_mesh.append(row)
    by_amplitude = [dict(finer)] + ([] if quick else
                                    [_release(sheet, rings, finer["dt"], log, SMALL_THETA0)])
    mode = dict(zip(RELEASE_RINGS, zip(RELEASE_F_HZ, RELEASE_T_RELAX_S)))[rings]
    for row in by_amplitude:
        row["f0_mode_error"], row["t_relax_mode_error"] = (row["f0"] / mode[0] - 1,
                                                           row["t_relax"] / mode[1] - 1)
    return {"by_step": by_step, "by_mesh": by_mesh, "by_amplitude": by_amplitude,
            "limit": limit, "rings": rings, "mode": mode, "extrapolated": RELEASE_EXTRAPOLATED}


def run(quick=False, log=print) -> dict:
    return {"timing": timing(quick, log), "accuracy": accuracy(quick, log)}


def plot(res, out) -> str:
    from enneper_sym.output import figure

    acc = res["accuracy"]
    fig = figure(figsize=(10, 4))
    left, right = fig.subplots(1, 2)
    rows = acc["by_step"]
    for k, label in (("f0", "f0"), ("t_relax", "t_relax")):
        left.loglog([r["dt"] * 1e3 for r in rows],
                    [max(abs(r[f"{k}_step_error"]), 1e-12) for r in rows], "o-", label=label)
        right.loglog([r["rings"] for r in acc["by_mesh"]],
                     [max(abs(r[f"{k}_mesh_error"]), 1e-12) for r in acc["by_mesh"]], "o-",
                     label=label)
    left.axvline(DT * 1e3, color="0.6", ls=":", label=f"benchmark dt {DT * 1e3:g} ms")
    left.set_xlabel("dt (ms)")
    left.set_ylabel("relative error against dt -> 0")
    left.set_title(f"the step ({acc['rings']} rings)")
    right.set_xlabel("rings")
    right.set_ylabel("relative difference from the mode's mesh limit")
    right.set_title(f"the mesh (dt {DT * 1e3:g} ms)")
    for ax in (left, right):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("free release of paper-free-aged (theta0 = pi/2): fitted f0 and t_relax",
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(out / "shell.png", dpi=110)
    return "shell.png"
