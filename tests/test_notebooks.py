"""The notebooks in notebooks/ (jupytext percent scripts) execute and produce their figures.

Each script is converted with jupytext and run with nbclient on the venv's python3 kernel in
a temporary directory, with the backend Jupyter uses (matplotlib-inline): every figure it is
expected to save must exist there and be non-empty, and it must show at least as many
figures inline as it saves (what a reader sees when opening it). Figures are PNGs named
after the notebook.
"""

from __future__ import annotations

from pathlib import Path

import pytest

import jupytext  # noqa: E402  (the test extra)
import nbclient  # noqa: E402

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
CELL_TIMEOUT = 300  # s, per cell (a cold Numba cache compiles kernels on first use)

FIGURES = {
    "01-geometry.py": ["01-associate-family.png", "01-edge-paths.png",
                       "01-principal-directions.png", "01-areal-shrinking.png",
                       "01-curvature-maps.png"],
    "02-energy-and-reduction.py": ["02-bending-energy.png", "02-ledger-verdicts.png"],
    "03-free-dynamics-and-aging.py": ["03-aging-traces.png", "03-transition.png",
                                      "03-methods-fit.png"],
    "04-driving.py": ["04-mathieu-tongue.png", "04-phase-diagram.png",
                      "04-orientation-traces.png", "04-phase-locking.png"],
    "05-accuracy-costs.py": ["05-workprecision-paper-free-aged.png",
                             "05-workprecision-paper-free-aged-undamped.png",
                             "05-hierarchy.png", "05-kernels.png", "05-effects.png"],
    "06-normal-modes.py": ["06-bonnet-mode.png", "06-flapping-mode.png", "06-clamp.png",
                           "06-frequency-vs-aging.png", "06-mesh-convergence.png"],
    "07-footage.py": ["07-frames.png", "07-tracking.png", "07-fit.png", "07-round-trip.png",
                      "07-spinning.png"],
    "08-shell-dynamics.py": ["08-free-release.png", "08-reduction-convergence.png",
                             "08-damping-limit.png", "08-flapping-drive.png"],
}


def test_every_notebook_is_listed():
    assert sorted(p.name for p in NOTEBOOKS.glob("[0-9][0-9]-*.py")) == sorted(FIGURES)


@pytest.mark.parametrize("name", sorted(FIGURES))
def test_notebook_runs_and_saves_its_figures(name, tmp_path, monkeypatch):
    notebook = jupytext.read(NOTEBOOKS / name)
    monkeypatch.setenv("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    client = nbclient.NotebookClient(notebook, timeout=CELL_TIMEOUT, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})
    client.execute()  # the kernel's working directory is resources["metadata"]["path"]
    for figure in FIGURES[name]:
        path = tmp_path / figure
        assert path.is_file(), f"{name} did not save {figure}"
        assert path.stat().st_size > 1000, f"{name} saved an empty {figure}"
    shown = sum("image/png" in output.get("data", {}) for cell in notebook.cells
                for output in cell.get("outputs", ()))
    assert shown >= len(FIGURES[name]), f"{name} shows {shown} figures inline"
