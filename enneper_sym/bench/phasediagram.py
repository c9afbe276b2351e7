"""What accuracy costs at the level a user reads it: the labels of the phase diagram.

The d-f grid of ``paper-phase-diagram`` (N x N over its d and f ranges) swept by the sweep
engine (in this process, its compiled loop on every core; compile excluded) at rtol 1e-4 ..
1e-10 by decades and 3e-8 (the half decade where 99 % of the labels are first right; atol =
rtol / 100, the scene's ratio), with the exact and the tabulated drive (at the scene's
drive_tolerance), each with every point run until its label is decided by its crossings
(settle 0) and with the points that settle on a periodic orbit stopped there
(``sweep.settle``, 1e-6 and 1e-3 rad): the fraction of points whose regime label differs
from a tight reference (rtol 1e-11, exact drive, settle 0), against wall time. The cheapest
setting with 99 % right is ranked by its evaluations a point times its drive's median
seconds an evaluation over the grid's rows: the wall time of one sweep swings by tens of
percent on a shared machine, its evaluations not at all. Locking ratios (their n/m,
denominator <= 8) the same way, on every other point of the grid in each direction (they
need the whole run; a label stops at its second crossing).

Chaotic points are counted apart: those where the tight references disagree. Two kinds:
the reference against rtol 1e-12 ("tolerance"), and against the reference started 1e-10
rad either side of the preferred configuration ("perturbation": a label that a nanoradian
of initial angle changes is not a property of the parameters). Both counts are reported;
agreement is measured on the points that are chaotic by neither.
"""

from __future__ import annotations

import time
from fractions import Fraction

import numpy as np

from enneper_sym import analysis, locking, scene, sweep
from enneper_sym.sweep_kernel import SETTLED

SCENE = "paper-phase-diagram"
RTOLS = (1e-4, 1e-5, 1e-6, 1e-7, 3e-8, 1e-8, 1e-9, 1e-10)
QUICK_RTOLS = (1e-6, 3e-8)
MODELS = ("exact", "tabulated")
SETTLES = (0.0, 1e-6, 1e-3)  # rad (sweep.settle): off, tight, and the one shipped
QUICK_SETTLES = (1e-3,)
#: What a user needs: this share of the non-chaotic labels right, within this wall time.
AGREEMENT, SECONDS = 0.99, 10.0


def _over(n: int, step: int = 1) -> list[str]:
    """The scene's own d and f ranges at n points each (every ``step``-th)."""
    out = []
    for spec in scene.load(SCENE).sweep["over"]:
        key, values = sweep.parse_over(spec)
        grid = np.linspace(values[0], values[-1], n)[::step]
        out.append(f"{key}={float(grid[0])!r}:{float(grid[-1])!r}:{grid.size}")
    return out


def _settings(rtol, model="exact", with_locking=False, settle=0.0):
    sets = [*locking.tolerance_settings(rtol), f'effects.magnet.drive_model="{model}"',
            f"sweep.settle={settle!r}"]
    return sets + (["sweep.locking=true"] if with_locking else [])


def measure(over, sets) -> dict:
    """One sweep in this process: its results and wall time (the compiled loop and the
    drive tables loaded or built by a first, untimed point)."""
    plan = sweep.plan(SCENE, over, sets)
    sweep.integrate(plan, np.arange(1))
    start = time.perf_counter()
    plan = sweep.plan(SCENE, over, sets)
    result = sweep.run(plan, progress=False)
    return dict(result=result, seconds=time.perf_counter() - start)


def _fractions(result) -> np.ndarray:
    """The locking n/m of every point (0 for a failed point or none)."""
    return np.array([analysis.locking_fraction(r) if np.isfinite(r) else Fraction(0)
                     for r in result.locking_ratio], dtype=object)


def run(quick=False, log=print, n=None, rtols=None) -> dict:
    n = n or (12 if quick else 100)
    rtols = rtols or (QUICK_RTOLS if quick else RTOLS)
    settles = QUICK_SETTLES if quick else SETTLES
    labels, locks = _over(n), _over(n, 2)
    log(f"  phase diagram {n}x{n}: references ...")
    references = {name: sets + ['effects.magnet.drive_model="exact"', "sweep.settle=0.0"]
                  for name, sets in locking.reference_settings().items()}
    refs = {name: measure(labels, sets) for name, sets in references.items()}
    lock_refs = {name: measure(locks, sets + ["sweep.locking=true"])
                 for name, sets in references.items()}
    ref = refs["reference"]["result"].regime
    by_tolerance = refs["second"]["result"].regime != ref
    by_perturbation = ((refs["plus"]["result"].regime != ref)
                       | (refs["minus"]["result"].regime != ref))
    chaotic = by_tolerance | by_perturbation
    lock_ref = _fractions(lock_refs["reference"]["result"])
    lock_chaotic = np.zeros(lock_ref.size, bool)
    for name in ("second", "plus", "minus"):
        lock_chaotic |= _fractions(lock_refs[name]["result"]) != lock_ref
    rows = []
    for model in MODELS:
        for rtol in rtols:
            log(f"  {model} rtol {rtol:g} ...")
            lock = measure(locks, _settings(rtol, model, with_locking=True))
            lock_differs = _fractions(lock["result"]) != lock_ref
            for settle in settles:
                got = measure(labels, _settings(rtol, model, settle=settle))
                regime = got["result"].regime
                rows.append(dict(
                    model=model, rtol=rtol, settle=settle, seconds=got["seconds"],
                    points=regime.size, nfev=float(np.mean(got["result"].nfev)),
                    settled=int(np.count_nonzero(got["result"].status == SETTLED)),
                    differ=int(np.count_nonzero((regime != ref) & ~chaotic)),
                    differ_share=float(np.mean((regime != ref)[~chaotic])),
                    differ_strict_share=float(np.mean((regime != ref)[~by_tolerance])),
                    failed=got["result"].failed,
                    locking_seconds=lock["seconds"], locking_points=lock_ref.size,
                    locking_differ_share=float(np.mean(lock_differs[~lock_chaotic]))))
    scene_ = scene.load(SCENE)
    shipped = dict(rtol=scene_.solver["rtol"], atol=scene_.solver["atol"],
                   model=scene_.effects["magnet"]["drive_model"],
                   drive_tolerance=scene_.effects["magnet"]["drive_tolerance"],
                   settle=scene_.sweep["settle"])
    for model in MODELS:
        mine = [r for r in rows if r["model"] == model]
        per_evaluation = float(np.median([r["seconds"] / (r["nfev"] * r["points"])
                                          for r in mine]))
        for r in mine:
            r["cost_s"] = r["nfev"] * r["points"] * per_evaluation
    ok = [r for r in rows if 1 - r["differ_share"] >= AGREEMENT]
    choice = min(ok, key=lambda r: r["cost_s"]) if ok else None
    return dict(grid=f"{n}x{n}", locking_grid=f"{lock_ref.size} points", rows=rows,
                points=ref.size, chaotic=int(np.count_nonzero(chaotic)),
                chaotic_tolerance=int(np.count_nonzero(by_tolerance)),
                chaotic_perturbation=int(np.count_nonzero(by_perturbation)),
                locking_chaotic=int(np.count_nonzero(lock_chaotic)),
                reference_seconds=refs["reference"]["seconds"],
                spinning=int(np.count_nonzero(ref == 2)), choice=choice, shipped=shipped)


def plot(res, out) -> str:
    from enneper_sym.output import figure

    fig = figure(figsize=(10, 4.2))
    axes = fig.subplots(1, 2)
    for (model, settle), style in zip([(m, s) for m in MODELS for s in SETTLES],
                                      ("o-", "o:", "o--", "s-", "s:", "s--")):
        sel = [r for r in res["rows"] if r["model"] == model and r["settle"] == settle]
        label = f"{model} drive" + (f", settle {settle:g}" if settle else "")
        axes[0].semilogy([r["seconds"] for r in sel],
                         [max(100 * r["differ_share"], 1e-2) for r in sel], style, label=label)
        if sel and settle == min(r["settle"] for r in res["rows"]):  # locking runs through
            axes[1].semilogy([r["locking_seconds"] for r in sel],
                             [max(100 * r["locking_differ_share"], 1e-2) for r in sel], style,
                             label=f"{model} drive")
        for r in sel:
            axes[0].annotate(f"{r['rtol']:.0e}", (r["seconds"], max(100 * r["differ_share"],
                                                                    1e-2)),
                             fontsize=6, textcoords="offset points", xytext=(3, 3))
    axes[0].axhline(100 * (1 - AGREEMENT), color="k", ls=":", lw=0.8)
    axes[0].axvline(SECONDS, color="k", ls=":", lw=0.8)
    axes[0].set(xlabel=f"wall time of the {res['grid']} sweep (s, compile excluded)",
                ylabel="labels differing from the reference (% of non-chaotic points)",
                title="regime labels")
    axes[1].set(xlabel=f"wall time, locking ratios on {res['locking_grid']} (s)",
                ylabel="n/m differing from the reference (%)", title="locking ratios")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"{SCENE}: what accuracy costs (reference rtol {locking.REFERENCE_RTOL:g}, exact "
                 "drive)", fontsize=10)
    fig.tight_layout()
    name = "phasediagram.png"
    fig.savefig(out / name, dpi=110)
    return name
