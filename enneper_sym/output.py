"""Writing results: every set of files is written to a temporary folder beside its
destination and then swapped in whole, so that an interrupted or failed run leaves nothing
half-written and no file of an older set behind. A folder is replaced whole only if it is
empty or an earlier set (it holds MARK): never a folder of the user's own files, nor the
current folder."""

from __future__ import annotations

import csv
import ctypes
import json
import os
import shutil
import tempfile
from contextlib import contextmanager
from pathlib import Path

import numpy as np

from .scene import SceneError

# Rows of timeseries.csv converted to text at a time (the memory of the conversion).
CSV_BLOCK = 16384
# In every folder staged() writes: the next set written there may replace it whole.
MARK = ".enneper-sym-output"


def _nearest_existing(path: Path) -> Path:
    while not path.exists() and path != path.parent:
        path = path.parent
    return path


def _probe(folder: Path) -> str | None:
    """Why nothing can be written in ``folder``, or None (made and removed, not assumed
    from permission bits: they say nothing for root, a read-only mount says no to all)."""
    try:
        os.rmdir(tempfile.mkdtemp(dir=folder, prefix=".enneper-sym-probe-"))
        return None
    except OSError as err:
        return err.strerror or str(err)


def check_folder(directory: Path, flag: str = "--out", whole: bool = True) -> Path:
    """Refuse (SceneError naming the flag) an output folder that cannot be written, before
    anything is computed: an existing file, a folder that is not writable, a parent where
    the staging folder cannot go (it is made beside the destination), and for a set that
    replaces its folder ``whole`` (:func:`staged`), a folder it may not replace."""
    directory = Path(directory)
    if directory.exists() and not directory.is_dir():
        raise SceneError(flag, str(directory), "is a file, not a folder")
    if directory.is_dir() and (why := _probe(directory)):
        raise SceneError(flag, str(directory), f"the folder is not writable ({why})")
    if whole and (why := _not_replaceable(directory)):
        raise SceneError(flag, str(directory), why)
    parent = _nearest_existing(directory.absolute().parent)
    if not parent.is_dir():
        raise SceneError(flag, str(directory), f"{parent} is a file, not a folder")
    if why := _probe(parent):
        raise SceneError(flag, str(directory), f"cannot write in {parent}, where the output "
                         f"is staged before it is moved in ({why})")
    return directory


def _not_replaceable(directory: Path) -> str | None:
    """Why an existing folder may not be replaced whole by an output set, or None."""
    if not directory.is_dir():
        return None
    here = Path.cwd().resolve()
    if directory.resolve() in (here, *here.parents):
        return ("is the current folder or holds it: an output set replaces its folder "
                "whole; give it a folder of its own (e.g. --out out)")
    if (directory / MARK).exists():
        return None
    foreign = sorted(p.name for p in directory.iterdir())
    if not foreign:
        return None
    shown = ", ".join(foreign[:3]) + (f" and {len(foreign) - 3} more" if len(foreign) > 3 else "")
    return (f"is not empty and not an earlier output (no {MARK}; it holds {shown}): an "
            "output set replaces its folder whole, so give a new or empty folder")


def mark(directory: Path):
    """Mark a folder as an output of enneper-sym's (staged() may replace it whole)."""
    (Path(directory) / MARK).write_text("Written by enneper-sym; the next output written here "
                                        "replaces this folder whole.\n")


def check_figure(path: Path, flag: str = "--out") -> Path:
    """A figure's path: refused if it is a folder, its format is not one matplotlib writes,
    or its folder cannot be written."""
    from matplotlib.figure import Figure

    path = Path(path)
    if path.is_dir():
        raise SceneError(flag, str(path), "is a folder: give the file's path")
    formats = Figure().canvas.get_supported_filetypes()
    if path.suffix.lstrip(".").lower() not in formats:
        raise SceneError(flag, str(path), f"the suffix {path.suffix or '(none)'!r} is not a "
                         f"figure format matplotlib writes ({', '.join(sorted(formats))})")
    folder = _nearest_existing(path.absolute().parent)
    if not folder.is_dir():
        raise SceneError(flag, str(path), f"{folder} is a file, not a folder")
    if why := _probe(folder):
        raise SceneError(flag, str(path), f"cannot write in {folder} ({why})")
    return path


@contextmanager
def staged_file(path: Path):
    """Yield a temporary path beside ``path`` (same suffix, so writers infer the same
    format); on success it replaces ``path`` in one step."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.stem}.", suffix=path.suffix)
    os.close(handle)
    try:
        yield Path(name)
        os.chmod(name, 0o666 & ~_umask())  # as an ordinary new file, not mkstemp's 0600
        os.replace(name, path)
    finally:
        Path(name).unlink(missing_ok=True)


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths in one step (Linux renameat2 RENAME_EXCHANGE); False if unsupported."""
    renameat2 = getattr(ctypes.CDLL(None, use_errno=True), "renameat2", None)
    if renameat2 is None:
        return False
    at_fdcwd, rename_exchange = -100, 2
    return renameat2(at_fdcwd, os.fsencode(a), at_fdcwd, os.fsencode(b), rename_exchange) == 0


@contextmanager
def staged(directory: Path):
    """Yield a temporary folder beside ``directory``; on success it becomes ``directory``,
    replacing an older set as a whole (an atomic exchange where the system has one; else
    the old set is moved aside first, so a process that dies in between leaves it as
    ``.NAME.old-*`` beside the destination, never a mixture)."""
    directory = Path(directory)
    if why := _not_replaceable(directory):
        raise SceneError("output", str(directory), why)
    parent = directory.absolute().parent
    parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(dir=parent, prefix=f".{directory.name}."))
    try:
        yield tmp
        mark(tmp)
        os.chmod(tmp, 0o777 & ~_umask())  # as an ordinary new folder, not mkdtemp's 0700
        if not directory.exists():
            os.rename(tmp, directory)
        elif not _exchange(tmp, directory):
            old = Path(tempfile.mkdtemp(dir=parent, prefix=f".{directory.name}.old-"))
            os.rename(directory, old / directory.name)
            os.rename(tmp, directory)
            tmp = old
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def figure(**options):
    """A matplotlib Figure outside pyplot: no backend is switched (a notebook that writes
    outputs keeps showing its own figures inline) and nothing needs closing."""
    from matplotlib.figure import Figure

    return Figure(**options)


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
            for i in range(0, run.t.size, CSV_BLOCK):  # Python floats for a block at a time
                writer.writerows(zip(*(np.asarray(v[i:i + CSV_BLOCK]).tolist()
                                       for v in columns.values())))
        np.savez_compressed(tmp / "timeseries.npz", **arrays)
        (tmp / "summary.json").write_text(json.dumps(run.summary(), indent=2) + "\n")
        plot_run(run, tmp / "theta.png")
        names = sorted(p.name for p in tmp.iterdir())
    return names


def plot_run(run, path: Path):
    rows = 2 if "orientation" in run.observables else 1
    fig = figure(figsize=(7, 2.6 * rows))
    axes = fig.subplots(rows, 1, sharex=True, squeeze=False)
    axes[0, 0].plot(run.t, run.theta, lw=1)
    axes[0, 0].set_ylabel("Bonnet angle theta (rad)")
    if rows == 2:
        orient = run.observables["orientation"]
        axes[1, 0].plot(run.t, orient - orient[0], lw=1, color="C1")
        axes[1, 0].set_ylabel("orientation - initial (rad)")
    axes[-1, 0].set_xlabel("t (s)")
    summary = run.summary()
    fig.suptitle(f"{run.scene.name}: " + (summary["regime"] or (
        "FAILED" if summary["status"] < 0 else "no regime")))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def write_sweep(result, directory: Path, title: str) -> list[str]:
    """sweep.csv (one row a point, written in blocks) and phase_diagram.png (the first two
    swept keys; further axes at their first value)."""
    from .sweep import CSV_BLOCK

    size = result.plan.size
    with staged(directory) as tmp:
        with open(tmp / "sweep.csv", "w", newline="") as handle:
            writer = None
            for start in range(0, size, CSV_BLOCK):
                rows = result.rows(start, min(size, start + CSV_BLOCK))
                if writer is None:
                    writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
                    writer.writeheader()
                writer.writerows(rows)
        plot_phase_diagram(result, tmp / "phase_diagram.png", title)
        names = sorted(p.name for p in tmp.iterdir())
    return names


REGIME_COLOURS = {"failed": "tab:red", "bounded": "tab:green", "spinning": "tab:blue"}


def plot_phase_diagram(result, path, title):
    """The regime of every point as an image over the first two swept keys (SI units)."""
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    from .sweep import REGIMES

    plan = result.plan
    shape = plan.shape
    codes = result.regime.reshape(shape)
    codes = codes[(slice(None),) * min(2, len(shape)) + (0,) * max(0, len(shape) - 2)]
    axes = plan.axes[:2]
    if codes.ndim == 1:
        codes = codes[:, None]
    fig = figure(figsize=(6.5, 4.2))
    ax = fig.subplots()

    def extent(values):  # the swept values are equispaced: a cell around each
        half = 0.5 * (values[-1] - values[0]) / (values.size - 1) if values.size > 1 else 0.5
        return values[0] - half, values[-1] + half

    x = extent(axes[0].values)
    y = extent(axes[1].values) if len(axes) > 1 else (-0.5, 0.5)
    colours = ListedColormap([REGIME_COLOURS[r] for r in REGIMES])
    ax.imshow(codes.T, origin="lower", extent=(*x, *y), aspect="auto", interpolation="nearest",
              cmap=colours, vmin=-0.5, vmax=len(REGIMES) - 0.5)
    ax.set_xlabel(_axis_label(axes[0].key))
    ax.set_ylabel(_axis_label(axes[1].key) if len(axes) > 1 else "")
    ax.set_title(title + ("" if len(shape) <= 2 else
                          f" ({', '.join(f'{a.key} = {a.values[0]:g}' for a in plan.axes[2:])})"),
                 fontsize=9)
    present = sorted(set(np.unique(codes).tolist()))
    ax.legend(handles=[Patch(color=REGIME_COLOURS[REGIMES[c]], label=REGIMES[c])
                       for c in present], fontsize=8, loc="upper left",
              bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def _axis_label(key: str) -> str:
    from .scene import SCHEMA

    path = key.split(".")
    section = path[1] if path[0] == "effects" and len(path) == 3 else path[0]
    unit = SCHEMA[section][path[-1]].unit
    return f"{key} ({unit})" if unit else key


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
