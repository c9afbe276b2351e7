"""The command line as a user runs it: outputs, JSON, and refusals (exit 2, nothing written)."""

import json
import subprocess
import sys

import pytest

CLI = [sys.executable, "-m", "enneper_sym.cli"]


def cli(*args, timeout=600):
    return subprocess.run(CLI + list(args), capture_output=True, text=True, timeout=timeout)


BAD_SETS = [
    (["--set", "sheet.aging=1.5"], "sheet.aging: must be in [0, 1]"),
    (["--set", "sheet.poisson=0.7"], "sheet.poisson: must be in (-1, 0.5]"),
    (["--set", "sheet.thickness=-1e-3"], "sheet.thickness: must be > 0"),
    (["--set", "sheet.R=12 Hz"], "sheet.R: '12 Hz' is not in units of m"),
    (["--set", "sheet.colour=1"], "sheet.colour: unknown key"),
    (["--set", "solver.method='euler'"], "solver.method: 'euler' is not one of"),
    (["--set", "time.duration=-1"], "time.duration: -1 is out of range"),
    (["--set", "sheet.r_edge=0.3"], "sheet.r_edge: 0.3 m reaches sqrt(3) R"),
    (["--set", "solver.method='yoshida4'", "--set", "solver.dt=1e-3"],
     "solver.method: the symplectic integrator needs a conservative scene"),
    (["--set", "observables.camera_height=0"], "observables.camera_height: 0 is out of range"),
    (["--set", "sheet.aging"], "--set: sheet.aging: expected KEY=VALUE"),
    (["no-such-scene"], "no-such-scene: (scene): no such file and no shipped scene"),
    (["--set", "observables.camera_height=1 cm"],
     "observables.camera_height: the camera (0.01 m) is not above the plate"),
    (["--set", "sheet.r_edge=12 cm"], "sheet.r_edge: 0.12 m: at some Bonnet angle the top "
     "view of the plate folds over itself"),
    (["--set", "time.duration=1e12"], "time.output_step: 1e+12 s every 0.001 s is 1e+15 "
     "output samples"),
    (["--set", "time.output_step=1e-9"], "(half the memory available now)"),
    (["--set", "sheet.aging=57 deg"], "sheet.aging: '57 deg' is an angle"),
    (["--set", "solver.dt=1e-300"], "solver.dt: 1e-300 s is below the resolution"),
]


@pytest.mark.parametrize("args,message", BAD_SETS, ids=[m.split(":")[0] for _, m in BAD_SETS])
def test_run_refuses_bad_input_before_anything_runs(tmp_path, args, message):
    out = tmp_path / "out"
    done = cli("run", *args, "--out", str(out))
    assert done.returncode == 2
    assert message in done.stderr, done.stderr
    assert "Traceback" not in done.stderr and len(done.stderr.strip().splitlines()) == 1
    assert not out.exists() and list(tmp_path.iterdir()) == []


def test_refusal_names_the_file(tmp_path):
    scene = tmp_path / "mine.toml"
    scene.write_text("[time]\nduration = '2 s'\n[sheet]\nyoung = '-3 MPa'\n")
    done = cli("quantities", str(scene), "--json")
    assert done.returncode == 2
    assert done.stderr.startswith(f"enneper-sym: {scene}: sheet.young: must be > 0")


def test_run_default_scene_writes_series_plot_and_summary(tmp_path):
    out = tmp_path / "aged"
    done = cli("run", "--out", str(out), "--json")
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    for key in ("regime", "locking_ratio", "final_theta", "max_abs_theta"):
        assert key in summary
    assert summary["regime"] == "bounded" and summary["scene"] == "paper-free-aged"
    assert sorted(p.name for p in out.iterdir()) == RUN_SET
    header = (out / "timeseries.csv").read_text().splitlines()[0].split(",")
    assert header == ["t", "theta", "omega", "orientation", "orientation_eccentricity",
                      "kinetic_energy", "elastic_energy"]


def test_quantities_json():
    done = cli("quantities", "paper-free-aged", "--set", "sheet.aging=0.3", "--json")
    assert done.returncode == 0, done.stderr
    values = json.loads(done.stdout)
    for key in ("inertia", "stiffness", "damping", "natural_frequency_hz",
                "relaxation_time_s", "total_curvature"):
        assert values[key] > 0
    aged = json.loads(cli("quantities", "--json").stdout)
    # k is linear in the aging delta and I does not depend on it (I_delta = 0):
    assert values["stiffness"] / aged["stiffness"] == pytest.approx(0.3 / 0.42, rel=1e-12)
    assert values["natural_frequency_hz"] / aged["natural_frequency_hz"] == pytest.approx(
        (0.3 / 0.42) ** 0.5, rel=1e-12)


def test_quantities_reports_the_principal_tongue_and_labels_the_others():
    """paper-bounded: the principal 2:1 tongue is the unstable interval containing f = 2 f0
    (about 8.2 to 15.5 Hz), not the low-frequency region the old scan kept; the others are
    listed apart, labelled, and the drive's own region (1 Hz: 1:5) named. paper-spinning:
    the multiple-scales edges (lower edge -7.1 Hz) are outside the method's validity: null,
    with the reason."""
    bounded = json.loads(cli("quantities", "paper-bounded", "--json").stdout)["mathieu"]
    lo, hi = bounded["floquet_tongue_hz"]
    assert lo < 2 * bounded["f0_hz"] < hi and lo == pytest.approx(8.16, abs=0.01) \
        and hi == pytest.approx(15.53, abs=0.01)
    labels = [r["label"] for r in bounded["instability_regions"]]
    assert labels[:3] == ["1:1", "2:3", "1:2"] and "2:1" not in labels
    assert bounded["drive_region"] == "1:5"
    assert all(r["hz"][1] < lo for r in bounded["instability_regions"])
    spinning = json.loads(cli("quantities", "paper-spinning", "--json").stdout)["mathieu"]
    assert spinning["tongue_hz"] == [None, None]
    assert any("outside the method's validity" in n for n in spinning["notes"])
    assert spinning["floquet_tongue_hz"][0] > 0


def test_failed_run_reports_its_failure_and_no_regime(tmp_path):
    """max_steps exhausted (status -1): no "bounded", no regime; the message, the status
    and where it stopped; exit 1."""
    out = tmp_path / "failed"
    done = cli("run", "paper-spinning", "--set", "solver.max_steps=10", "--out", str(out))
    assert done.returncode == 1 and "Traceback" not in done.stderr, done.stderr
    assert done.stdout.startswith("paper-spinning: FAILED: Too many steps")
    assert "bounded" not in done.stdout and "spinning: spinning" not in done.stdout
    summary = json.loads((out / "summary.json").read_text())
    assert summary["status"] == -1 and summary["regime"] is None
    assert summary["locking_ratio"] is None and summary["t_final"] < 1.0
    assert any("the run failed (status -1" in n for n in summary["notes"])


def test_one_sample_after_the_transient_gives_no_locking_ratio(tmp_path):
    """output_step 5 s with transient 8 s: one sample (t = 10 s) after the transient. The
    regime read off the samples used to say "bounded" for a spinning run; it now counts the
    crossings over the top on the solution itself, whatever the output grid, so the run is
    spinning as at 1 ms; the locking ratio (a fit to the samples) is null with the reason.
    (paper-spinning is chaotic: the 8 s leave ~6 crossings, where a transient of 9.5 s left
    one or two as the rounding of the rotor's phase moved the trajectory.)"""
    fine = json.loads(cli("run", "paper-spinning", "--set", "time.transient=8.0", "--out",
                          str(tmp_path / "fine"), "--json").stdout)
    done = cli("run", "paper-spinning", "--set", "time.output_step=5", "--set",
               "time.transient=8.0", "--out", str(tmp_path / "o"), "--json")
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary["regime"] == fine["regime"] == "spinning"
    assert summary["crossings_after_transient"] == fine["crossings_after_transient"] >= 2
    assert summary["locking_ratio"] is None and fine["locking_ratio"] is not None
    assert any("got 1: shorten time.output_step" in n for n in summary["notes"])


UNWRITABLE = [  # (--out relative to tmp_path or absolute, reason)
    ("afile", "is a file, not a folder"),
    ("/proc", "the folder is not writable"),  # even root cannot write in /proc
    ("/proc/enneper-out", "cannot write in /proc"),  # the staging folder goes in the parent
    ("afile/sub", "is a file, not a folder"),
]


@pytest.mark.parametrize("command,cases", [
    (["run"], UNWRITABLE),
    (["sweep", "paper-phase-diagram", "--over", "effects.magnet.f=1:2:2"], UNWRITABLE[:1]),
    (["modes", "--mesh", "20"], UNWRITABLE[2:3]),
    (["bench", "--only", "import"], UNWRITABLE[1:2]),
], ids=["run", "sweep", "modes", "bench"])
def test_unwritable_out_is_refused_before_computing(tmp_path, command, cases):
    """--out an existing file, a folder nothing can be written in, a new folder whose
    parent is such a folder: exit 2, one line naming --out, nothing written (every command
    checks with output.check_folder)."""
    afile = tmp_path / "afile"
    afile.write_text("keep")
    for out, reason in cases:
        out = tmp_path / out
        done = cli(*command, "--out", str(out))
        assert done.returncode == 2, done.stderr
        assert done.stderr.startswith(f"enneper-sym: --out: {out}: ") and reason in done.stderr
        assert len(done.stderr.strip().splitlines()) == 1
    assert afile.read_text() == "keep" and sorted(p.name for p in tmp_path.iterdir()) == ["afile"]


RUN_SET = [".enneper-sym-output", "summary.json", "theta.png", "timeseries.csv",
           "timeseries.npz"]


def test_run_replaces_the_whole_output_set(tmp_path):
    """A folder holding an older, different set (here as if mode-03.png were left by
    `modes --count 8` before `--count 2`): after the run only the run's own files are
    there; an empty folder is written into."""
    out = tmp_path / "out"
    out.mkdir()
    assert cli("run", "--out", str(out), "--set", "time.duration=0.1").returncode == 0
    (out / "mode-03.png").write_text("stale")
    done = cli("run", "--out", str(out), "--set", "time.duration=0.1")
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in out.iterdir()) == RUN_SET
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # no staging left behind


def test_a_folder_of_the_users_own_files_is_refused_and_kept(tmp_path):
    """An output set replaces its folder whole, so a folder holding files enneper-sym did
    not write, and the current folder, are refused before computing: exit 2, one line
    naming --out, nothing touched."""
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "thesis.tex").write_text("keep")
    for out, cwd, reason in [(str(mine), None, "is not empty and not an earlier output "
                              "(no .enneper-sym-output; it holds thesis.tex)"),
                             (".", mine, "is the current folder")]:
        done = subprocess.run(CLI + ["run", "--out", out], capture_output=True, text=True,
                              timeout=600, cwd=cwd)
        assert done.returncode == 2, done.stderr
        assert done.stderr.startswith(f"enneper-sym: --out: {out}: {reason}")
        assert len(done.stderr.strip().splitlines()) == 1
        assert [(p.name, p.read_text()) for p in mine.iterdir()] == [("thesis.tex", "keep")]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["mine"]


@pytest.mark.parametrize("args,flag,reason", [
    (["--order", "3"], "--order", "orders (1, 2) only"),
    (["--angles", "0", "nan"], "--angles", "must be finite"),
    (["--out", "plate.txt"], "--out", "not a figure format"),
])
def test_figure_refuses_bad_arguments(tmp_path, args, flag, reason):
    done = subprocess.run(CLI + ["figure", *args], capture_output=True, text=True,
                          cwd=tmp_path, timeout=300)
    assert done.returncode == 2 and done.stderr.startswith(f"enneper-sym: {flag}: ")
    assert reason in done.stderr and list(tmp_path.iterdir()) == []


def test_figure_into_a_folder_writes_plate_png_in_it(tmp_path):
    done = cli("figure", "--out", str(tmp_path), "--angles", "0", "0.5")
    assert done.returncode == 0, done.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["plate.png"]
    assert (tmp_path / "plate.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_quantities_without_stiffness_has_no_mathieu_form():
    """aging 0: k = 0, f0 = 0: the Mathieu form (normalised by omega0) does not exist;
    quantities says so instead of a traceback."""
    done = cli("quantities", "paper-spinning", "--set", "sheet.aging=0", "--json")
    assert done.returncode == 0, done.stderr
    values = json.loads(done.stdout)
    assert values["stiffness"] == 0 and values["mathieu"] is None
    assert "no Mathieu form" in values["notes"][0]
