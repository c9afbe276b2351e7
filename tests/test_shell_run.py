"""Scenes choose the model: `enneper-sym run` of a model = "shell" scene (tiny mesh)."""

from __future__ import annotations

import csv
import json

from enneper_sym import cli, scene, shell_run

TINY = """name = "tiny-shell"
model = "shell"
[state]
theta = 0.3
[effects]
damping = true
{extra}
[time]
duration = "12 ms"
output_step = "4 ms"
[mesh]
rings = 3
dt = "2 ms"
"""


def _scene(tmp_path, extra=""):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY.format(extra=extra))
    return path


def test_shell_run_writes_the_series_and_balances_energy(tmp_path, capsys):
    out = tmp_path / "out"
    assert cli.main(["run", str(_scene(tmp_path)), "--out", str(out)]) == 0
    err = capsys.readouterr().err
    assert "shell run:" in err and "dofs" in err  # the resource estimate, before the run
    rows = list(csv.DictReader(open(out / "timeseries.csv")))
    assert list(rows[0]) == list(shell_run.COLUMNS) and len(rows) == 4
    assert abs(float(rows[0]["theta"]) - 0.3) < 0.01  # the release angle, seen by projection
    summary = json.loads((out / "summary.json").read_text())
    assert summary["model"] == "shell" and summary["status"] == 0
    assert summary["energy_balance"] < 1e-9


def test_a_driven_shell_scene_runs(tmp_path):
    extra = '[effects.magnet]\nm1 = 0.18\nm2 = 32.0\nd = "5 cm"\nf = "4 Hz"'
    out = tmp_path / "out"
    assert cli.main(["run", str(_scene(tmp_path, extra)), "--out", str(out), "--json"]) == 0
    assert json.loads((out / "summary.json").read_text())["energy_balance"] < 1e-9


def test_unknown_model_and_effects_the_shell_lacks_are_refused(tmp_path, capsys):
    path = tmp_path / "bad.toml"
    path.write_text(TINY.format(extra="").replace('"shell"', '"membrane"'))
    assert cli.main(["run", str(path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "model" in err and "membrane" in err and len(err.strip().splitlines()) == 1
    shaken = _scene(tmp_path, '[effects.shaking]\namplitude = "1 mm"\nf = "3 Hz"')
    assert cli.main(["run", str(shaken), "--out", str(tmp_path / "o")]) == 2
    assert "effects.shaking" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_scenes_default_to_the_pendulum():
    assert scene.load("paper-free-aged").model == "pendulum"
