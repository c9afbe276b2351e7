"""The reduction tested under the drive (issue 14, studies (2) and (3)): a driven scene run
as the discrete shell and as the pendulum it reduces to, and what each says.

A case is a shipped scene with overrides (``effects.magnet.f=...``, ``time.duration=...``),
run twice: ``model = "pendulum"`` (:mod:`enneper_sym.engine`) and ``model = "shell"`` at
``rings`` and step ``dt`` (:mod:`enneper_sym.shell_run`). Both are classified alike, from
their Bonnet angles after the scene's transient (analysis.regime on the samples, the
locking ratio's least-squares slope); the shell also gives the flapping amplitude (the
projection on its own flapping mode) and the non-isometric residual.

``python -m enneper_sym.shell_study CASE [CASE ...]`` runs named cases (:data:`CASES`) and
appends their rows to ``benchmarks/shell-study.csv``, with the shell's series (every
SERIES_STEP) in ``benchmarks/shell-study-series.csv`` for the notebook.
"""

from __future__ import annotations

import csv
import functools
import math
import sys
import time
import tomllib
from pathlib import Path

import numpy as np

from . import analysis, engine, scene, shell_run

BENCHMARKS = Path(__file__).resolve().parent.parent / "benchmarks"
TABLE, SERIES = BENCHMARKS / "shell-study.csv", BENCHMARKS / "shell-study-series.csv"
SERIES_STEP = 0.01  # s between the notebook's samples of a shell series
FIELDS = ("case", "scene", "rings", "dt", "f_hz", "d_m", "duration_s", "transient_s",
          "pendulum_regime", "pendulum_ratio", "pendulum_max_abs_theta", "shell_regime",
          "shell_ratio", "shell_max_abs_theta", "shell_flapping_hz", "shell_max_flapping_m",
          "shell_late_flapping_m", "shell_max_residual_m", "shell_energy_balance",
          "shell_status", "wall_s")


def load(name: str, overrides=(), model="pendulum") -> scene.Scene:
    """A scene (shipped name or path) with overrides, as the given model."""
    source, text = scene.locate(name)
    raw = scene.apply_overrides(tomllib.loads(text), list(overrides))
    raw["model"] = model
    return scene.validate(raw, source)


def _classified(t, theta, sc):
    transient = sc.time["transient"]
    f = sc.effects["magnet"]["f"]
    ratio, _ = analysis.locking_ratio(t, theta, f, transient)
    return analysis.regime(t, theta, transient), ratio


def pendulum(name, overrides=()) -> dict:
    """Regime, locking ratio and max |theta| of the pendulum's run of the case."""
    sc = load(name, overrides)
    run = engine.simulate(sc)
    summary = run.summary()
    return {"pendulum_regime": summary["regime"], "pendulum_ratio": summary["locking_ratio"],
            "pendulum_max_abs_theta": float(np.abs(run.theta).max()), "t": run.t,
            "theta": run.theta}


def shell(name, rings, dt, overrides=()) -> dict:
    """The shell's run of the case at ``rings`` and step ``dt``, classified like the
    pendulum's, with its flapping amplitude (largest, and largest over the last fifth)."""
    sc = load(name, [*overrides, f"mesh.rings={rings}", f"mesh.dt={dt!r}"], model="shell")
    result = shell_run.simulate(sc, progress=False)
    s, summary = result["series"], result["summary"]
    regime, ratio = _classified(s["t"], s["theta"], sc)
    late = s["t"] >= 0.8 * s["t"][-1]
    return {"shell_regime": regime, "shell_ratio": ratio,
            "shell_max_abs_theta": summary["max_abs_theta"],
            "shell_flapping_hz": summary["flapping_hz"],
            "shell_max_flapping_m": summary["max_abs_flapping_m"],
            "shell_late_flapping_m": float(np.abs(s["flapping"][late]).max()),
            "shell_max_residual_m": summary["max_residual_m"],
            "shell_energy_balance": summary["energy_balance"],
            "shell_status": summary["status"], "series": s}


def case(label, name, rings, dt, overrides=()) -> tuple[dict, dict]:
    """One case's row (both models) and the shell's series."""
    sc = load(name, overrides)
    magnet = sc.effects["magnet"]
    start = time.perf_counter()
    row = {"case": label, "scene": name, "rings": rings, "dt": dt, "f_hz": magnet["f"],
           "d_m": magnet["d"], "duration_s": sc.time["duration"],
           "transient_s": sc.time["transient"]}
    ref = pendulum(name, overrides)
    got = shell(name, rings, dt, overrides)
    row.update({k: v for k, v in ref.items() if k in FIELDS})
    row.update({k: v for k, v in got.items() if k in FIELDS})
    row["wall_s"] = time.perf_counter() - start
    return row, got["series"]


def _drive(f, d=None, duration=None, transient=None):
    sets = [f"effects.magnet.f={f!r}"]
    if d is not None:
        sets.append(f"effects.magnet.d={d!r}")
    if duration is not None:
        sets.append(f"time.duration={duration!r}")
    if transient is not None:
        sets.append(f"time.transient={transient!r}")
    return sets


CASES = {
    # (2) the paper's driven scenes as they ship.
    # 3 s after the scene's transient decide the regime (no crossing) at half the cost
    "bounded-5": lambda: ("paper-bounded", 5, 2e-3, ["time.duration=6.0"]),
    "spinning-5": lambda: ("paper-spinning", 5, 2e-3, ()),
    "bounded-10": lambda: ("paper-bounded", 10, 2e-3, ["time.duration=6.0"]),
    "spinning-10": lambda: ("paper-spinning", 10, 2e-3, ["time.duration=6.0"]),
    # (3) the drive at the 5-ring shell's flapping frequency and its subharmonics (and the
    # parametric 2 f_flap), d = 5 cm, a step that resolves the mode (0.5 ms: ~36 per period).
    **{f"flap-{label}-5": (lambda k=k: ("paper-spinning", 5, 5e-4,
                                        _drive(k * flapping_frequency(5), duration=1.5,
                                               transient=0.5)))
       for label, k in (("x1", 1.0), ("x1/2", 0.5), ("x1/3", 1 / 3), ("x2", 2.0))},
    # the same at 10 rings, where the mode has converged (55.2 Hz against 55.1 Hz at 40),
    # with 1 ms steps (18 per period: the midpoint's 1 % phase error is far inside the
    # mode's width, Q ~ 0.8); the subharmonics likewise, the parametric 2 f_flap at 0.5 ms
    **{f"flap-{label}-10": (lambda k=k, dt=dt: ("paper-spinning", 10, dt,
                                                _drive(k * flapping_frequency(10), duration=1.0,
                                                       transient=0.3)))
       for label, k, dt in (("x1", 1.0, 1e-3), ("x1/2", 0.5, 1e-3), ("x1/3", 1 / 3, 1e-3),
                            ("x2", 2.0, 5e-4))},
    # (3) the paper's 1-6 Hz at a small rotor distance (d = 4 cm); at 10 rings the one the
    # 5-ring shell came nearest to spinning at (6 Hz, |theta| to 0.99 rad)
    **{f"low-{f}hz-d4-{rings}": (lambda f=f, rings=rings: (
        "paper-spinning", rings, 2e-3, _drive(float(f), d=0.04, duration=6.0, transient=2.0)))
       for f, rings in ((1, 5), (2, 5), (4, 5), (6, 5), (6, 10))},
}


@functools.lru_cache(maxsize=4)
def _spectrum(rings):
    from . import modes
    from .mesh import disk
    from .shell import CLAMP_RADIUS, Shell
    from .sheet import Sheet

    sheet = Sheet()
    return modes.spectrum(Shell(sheet, disk(rings, sheet.r_edge, CLAMP_RADIUS)), 8,
                          until="flapping")


def flapping_frequency(rings) -> float:
    """The flapping mode's frequency (Hz) of the shell of the default sheet at ``rings``
    (the studies drive the mesh's own mode; the fine-mesh value, ~55 Hz, is the ledger's
    shell.flapping_frequency)."""
    return _spectrum(rings).find("flapping").frequency


def quality(rings, label="flapping") -> dict:
    """A mode's frequency, its Kelvin–Voigt t_relax (shell_dynamics.modal_relaxation) and
    quality factor Q = pi f t_relax (amplitude ~ exp(-t/t_relax)): a drive at resonance
    amplifies the static response by ~Q, and Q < 1/2 is overdamped."""
    from .shell_dynamics import modal_relaxation

    spectrum = _spectrum(rings)
    mode = spectrum.find(label)
    t_relax = modal_relaxation(spectrum, mode)
    return {"rings": rings, "mode": label, "f_hz": mode.frequency, "t_relax_s": t_relax,
            "Q": math.pi * mode.frequency * t_relax}


SERIES_FIELDS = ("case", "t", "theta", "flapping_envelope_m", "residual_max_m")


def decimated(series, step=SERIES_STEP):
    """Rows (t, theta, max |flapping|, max residual) every ``step``: the angle sampled, the
    fast flapping and residual as their envelopes over each window (no aliasing)."""
    t = series["t"]
    every = max(1, int(round(step / (t[1] - t[0]))))
    for i in range(0, t.size, every):
        window = slice(i, i + every)
        yield (float(t[i]), float(series["theta"][i]),
               float(np.abs(series["flapping"][window]).max()),
               float(series["residual"][window].max()))


def _append(path, fields, rows):
    new = not path.exists()
    with open(path, "a", newline="") as handle:
        out = csv.DictWriter(handle, fields)
        if new:
            out.writeheader()
        out.writerows(rows)


def _format(v):
    return f"{v:.6g}" if isinstance(v, float) and math.isfinite(v) else v


def main(labels) -> None:
    for label in labels:
        name, rings, dt, sets = CASES[label]()
        print(f"{time.strftime('%H:%M:%S')} {label}: {name} {rings} rings dt {dt} {sets}",
              flush=True)
        row, series = case(label, name, rings, dt, sets)
        _append(TABLE, FIELDS, [{k: _format(row.get(k)) for k in FIELDS}])
        _append(SERIES, SERIES_FIELDS, [dict(zip(SERIES_FIELDS, (label, *map(_format, r))))
                                        for r in decimated(series)])
        print(f"{time.strftime('%H:%M:%S')} {label}: " + ", ".join(
            f"{k} {_format(row[k])}" for k in FIELDS[8:]), flush=True)


if __name__ == "__main__":
    main(sys.argv[1:])
