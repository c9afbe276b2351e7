"""Scenes choose the model: `enneper-sym run` of a model = "shell" scene (tiny mesh)."""

from __future__ import annotations

import csv
import json

import numpy as np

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


def test_the_shells_silhouette_on_the_family_is_the_camera_models():
    """The camera's orientation from the shell's vertices (the exact moments of the projected
    triangles) against analysis.orientation_angle (quadrature of the smooth surface) at the
    same Bonnet angles. No fold: the silhouette is bounded by the edge polygon, whose second
    moments differ from the edge curve's by an isotropic chord term (the mesh is six-fold
    symmetric) and by aliased harmonics m >= 6 rings - 2 of the projected edge: the angle
    agrees to round-off at 5 rings (3e-9 rad at 3), while the area converges at order 2."""
    from enneper_sym import analysis, geometry, mesh
    from enneper_sym.shell import CLAMP_RADIUS
    from enneper_sym.sheet import Sheet

    s, height = Sheet(), 0.4
    theta = s.preferred_angle + np.linspace(-0.6, 0.6, 7)
    want, _ = analysis.orientation_angle(theta, s.c, s.R, s.r_edge, height, s.order)
    smooth, _, _ = analysis.silhouette_moments(theta, s.c, s.R, s.r_edge, height, s.order)
    area_error = []
    for rings in (5, 10):
        m = mesh.disk(rings, s.r_edge, CLAMP_RADIUS)
        X = shell_run.silhouette_points(m, geometry.surface(m.r[None], m.phi[None],
                                                            theta[:, None], s.c, s.R,
                                                            order=s.order))
        got = analysis.surface_orientation(X, mesh.capped(m), height, want[0])
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-12)
        area, _, _ = analysis.surface_moments(X, mesh.capped(m), height)
        area_error.append(np.abs(area / smooth - 1).max())
    order = np.log2(area_error[0] / area_error[1])
    assert 1.9 < order < 2.1, order


def test_a_shell_run_writes_its_orientation_and_renders_its_own_vertices(tmp_path):
    extra = '[observables]\norientation = true\ncamera_height = "40 cm"'
    run, film = tmp_path / "run", tmp_path / "film"
    assert cli.main(["run", str(_scene(tmp_path, extra)), "--out", str(run)]) == 0
    rows = list(csv.DictReader(open(run / "timeseries.csv")))
    assert list(rows[-1])[-1] == "orientation"
    assert cli.main(["render", str(run), "--fps", "250", "--resolution", "64", "--format",
                     "gif", "--quiet", "--out", str(film)]) == 0
    truth = list(csv.DictReader(open(film / "truth.csv")))
    # frames at the samples (4 ms): the camera model on the rendered (float32) vertices
    # is the run's, to float32 rounding
    assert [float(r["t"]) for r in truth] == [float(r["t"]) for r in rows]
    np.testing.assert_allclose([float(r["orientation"]) for r in truth],
                               [float(r["orientation"]) for r in rows], atol=1e-6)
    np.testing.assert_allclose([float(r["theta"]) for r in truth],
                               [float(r["theta"]) for r in rows], atol=1e-11)
