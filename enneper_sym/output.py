"""Writing results: every file goes to a temporary folder first, so that an interrupted or
failed run leaves nothing half-written in the output folder."""

from __future__ import annotations

import csv
import json
import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np


@contextmanager
def staged(directory: Path):
    """Yield a temporary folder; on success move its files into ``directory``."""
    directory = Path(directory)
    parent = directory.resolve().parent
    parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=parent, prefix=f".{directory.name}."))
    try:
        yield tmp
        directory.mkdir(exist_ok=True)
        for path in sorted(tmp.iterdir()):
            os.replace(path, directory / path.name)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def _matplotlib():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def write_run(run, directory: Path) -> list[str]:
    """timeseries.csv (time series), timeseries.npz (all arrays), theta.png, summary.json."""
    columns = {"t": run.t, "theta": run.theta, "omega": run.solution.y[1]}
    arrays = dict(columns)
    for name, value in run.observables.items():
        value = np.asarray(value)
        arrays[name] = value
        if value.ndim == 1 and value.shape == run.t.shape:
            columns[name] = value
        elif value.ndim == 2 and value.shape == (run.t.size, 3):
            columns.update({f"{name}_{axis}": value[:, i] for i, axis in enumerate("xyz")})
    with staged(directory) as tmp:
        with open(tmp / "timeseries.csv", "w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(columns)
            writer.writerows(zip(*(np.asarray(v).tolist() for v in columns.values())))
        np.savez_compressed(tmp / "timeseries.npz", **arrays)
        (tmp / "summary.json").write_text(json.dumps(run.summary(), indent=2) + "\n")
        plot_run(run, tmp / "theta.png")
        names = sorted(p.name for p in tmp.iterdir())
    return names


def plot_run(run, path: Path):
    plt = _matplotlib()
    rows = 2 if "orientation" in run.observables else 1
    fig, axes = plt.subplots(rows, 1, figsize=(7, 2.6 * rows), sharex=True, squeeze=False)
    axes[0, 0].plot(run.t, run.theta, lw=1)
    axes[0, 0].set_ylabel("Bonnet angle theta (rad)")
    if rows == 2:
        orient = run.observables["orientation"]
        axes[1, 0].plot(run.t, orient - orient[0], lw=1, color="C1")
        axes[1, 0].set_ylabel("orientation - initial (rad)")
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(f"{run.scene.name}: {run.summary()['regime']}")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_sweep(rows: list[dict], keys: list[str], directory: Path, title: str) -> list[str]:
    """sweep.csv (one row a point) and phase_diagram.png (the first two swept keys)."""
    with staged(directory) as tmp:
        with open(tmp / "sweep.csv", "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        plot_phase_diagram(rows, keys, tmp / "phase_diagram.png", title)
        names = sorted(p.name for p in tmp.iterdir())
    return names


def plot_phase_diagram(rows, keys, path, title):
    plt = _matplotlib()
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    x_key = keys[0]
    y_key = keys[1] if len(keys) > 1 else None
    styles = {"spinning": dict(marker="o", color="tab:blue", label="spinning"),
              "bounded": dict(marker="s", color="tab:green", label="bounded oscillation"),
              "failed": dict(marker="x", color="tab:red", label="solver failed")}
    for regime, style in styles.items():
        pts = [r for r in rows if r["regime"] == regime]
        if not pts:
            continue
        xs = [r[x_key] for r in pts]
        ys = [r[y_key] for r in pts] if y_key else [0.0] * len(pts)
        ax.scatter(xs, ys, s=14, linestyle="None", **style)
    ax.set_xlabel(x_key)
    ax.set_ylabel(y_key or "")
    ax.set_title(title)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_modes(spectrum, summary: dict, directory: Path) -> list[str]:
    """modes.csv (the frequency table), modes.json (table and run facts), modes.npz (the
    equilibrium, its state with the director angles, the mode shapes and their director
    angles), mode-K.png per mode."""
    from .plots import mode_shape

    table = spectrum.table()
    with staged(directory) as tmp:
        with open(tmp / "modes.csv", "w", newline="") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(table[0]))
            writer.writeheader()
            writer.writerows(table)
        (tmp / "modes.json").write_text(json.dumps({**summary, "modes": table}, indent=2) + "\n")
        np.savez_compressed(tmp / "modes.npz", equilibrium=spectrum.statics.x,
                            state=spectrum.statics.q,
                            shapes=np.stack([m.shape for m in spectrum.modes]),
                            directors=np.stack([m.directors for m in spectrum.modes]),
                            edges=spectrum.shell.mesh.edges,
                            frequencies=np.array([m.frequency for m in spectrum.modes]),
                            r=spectrum.shell.mesh.r, phi=spectrum.shell.mesh.phi,
                            faces=spectrum.shell.mesh.faces)
        for k in range(len(spectrum.modes)):
            mode_shape(spectrum, k, tmp / f"mode-{k + 1:02d}.png")
        names = sorted(p.name for p in tmp.iterdir())
    return names
