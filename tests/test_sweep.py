"""Sweeps: the grid and its refusals, the compiled engine against single runs (bit for bit),
local processes and a dask cluster, and the command line: refusals, a failing point,
Ctrl-C and --resume, the estimate of a huge grid. ~60 s warm (two kernels compile once
cold, ~30 s more)."""

import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from enneper_sym import analysis, cli, engine, output, scene, sweep, sweep_kernel
from enneper_sym.scene import SceneError

OVER = ["effects.magnet.d=4 cm:7 cm:2", "effects.magnet.f=1:6:2"]
GRID6 = ["effects.magnet.d=4 cm:7 cm:6", "effects.magnet.f=1:6:6"]
SHORT = ["time.duration=4.0", "time.transient=1.0"]
LOCKED = ["effects.magnet.d=4.67 cm:4.73 cm:3", "effects.magnet.f=5.29:5.45:3"]
CLI = [sys.executable, "-m", "enneper_sym.cli"]


def test_parse_over_with_units():
    key, values = sweep.parse_over("effects.magnet.d=4 cm:7 cm:4")
    assert key == "effects.magnet.d"
    assert values.tolist() == pytest.approx([0.04, 0.05, 0.06, 0.07])


@pytest.mark.parametrize("spec,key,reason", [
    ("effects.magnet.d", "effects.magnet.d", "KEY=START:STOP:N"),
    ("effects.magnet.d=4 cm:7 cm", "effects.magnet.d", "START:STOP:N"),
    ("effects.magnet.d=4 cm:7 Hz:3", "effects.magnet.d", "not in units of m"),
    ("effects.magnet.d=4:7:zero", "effects.magnet.d", "positive integer"),
    ("solver.method=1:2:3", "solver.method", "takes a number"),
    ("sheet.nonesuch=1:2:3", "sheet.nonesuch", "takes a number"),
])
def test_parse_over_refusals(spec, key, reason):
    with pytest.raises(SceneError) as info:
        sweep.parse_over(spec)
    assert info.value.key == key and reason in info.value.reason


def test_swept_values_are_the_decimal_grid_asked_for():
    """4 cm:7 cm:7 is 0.04, 0.045, ..., 0.07 as written (float arithmetic gives
    0.05500000000000001 for the fourth, which then stood in sweep.csv); a grid without a
    finite decimal step gets the nearest floats (4/3)."""
    key, values = sweep.parse_over("effects.magnet.d=4 cm:7 cm:7")
    assert [repr(float(v)) for v in values] == ["0.04", "0.045", "0.05", "0.055", "0.06",
                                                "0.065", "0.07"]
    assert repr(float(np.linspace(0.04, 0.07, 7)[3])) == "0.05500000000000001"
    _, values = sweep.parse_over("effects.magnet.f=1:2:4")
    assert values.tolist() == [1.0, 4 / 3, 5 / 3, 2.0]
    assert sweep.parse_over("effects.magnet.f=3 Hz:9 Hz:1")[1].tolist() == [3.0]


def test_every_axis_value_is_validated_before_anything_runs():
    with pytest.raises(SceneError) as info:
        sweep.plan("paper-phase-diagram", ["sheet.aging=0.5:1.5:3"], SHORT)
    assert info.value.key == "sheet.aging" and "at the grid point sheet.aging = 1.5" in str(info.value)


def test_the_corners_are_validated():
    """d = 3.2 cm is fine with the shipped rotor, a 6 cm rotor is fine at 5 cm; together
    the magnets' bodies touch: refused, naming the point."""
    with pytest.raises(SceneError) as info:
        sweep.plan("paper-phase-diagram", ["effects.magnet.d=3.2 cm:5 cm:3",
                                           "effects.magnet.rotor_diameter=2 cm:6 cm:3"])
    assert info.value.key == "effects.magnet.d" and "0.032" in str(info.value)


@pytest.mark.parametrize("over, composed", [
    (["sheet.aging=0.3:0.9:3", "effects.magnet.d=4 cm:6 cm:3", "state.theta=0:0.1:2"], True),
    (["sheet.aging=0.3:0.9:3", "sheet.viscosity=5:20:2"], False),
    (["effects.magnet.r_m=4 cm:5 cm:2", "sheet.r_edge=5 cm:7 cm:3"], False),
])
def test_each_points_inputs_are_its_scenes(over, composed):
    """The composed rows (base row, each axis's columns replaced) are the rows of each
    point's own scene; keys acting on the same inputs build every point instead."""
    p = sweep.plan("paper-phase-diagram", over, SHORT)
    assert (p.rows is None) == composed and bool(p.notes) != composed
    rows = p.point_rows(np.arange(p.size))
    for i, values in enumerate(zip(*p.values(np.arange(p.size)))):
        sets = SHORT + [f"{k}={float(v)!r}" for k, v in zip(p.keys, values)]
        expect = sweep.row_of(scene.load("paper-phase-diagram", sets))
        assert np.array_equal(rows[i], expect, equal_nan=True), (i, values)


def test_a_point_out_of_range_in_a_built_grid_is_refused():
    with pytest.raises(SceneError) as info:
        sweep.plan("paper-phase-diagram", ["effects.magnet.r_m=5.5 cm:6 cm:2",
                                           "sheet.r_edge=5 cm:6 cm:2"])
    assert info.value.key == "effects.magnet.r_m" and "beyond the plate's edge" in str(info.value)


def test_radau_is_refused():
    with pytest.raises(SceneError, match="compiled loop: use sdirk4"):
        sweep.plan("paper-phase-diagram", OVER, SHORT + ['solver.method="radau"'])


def _single(sets, values):
    s = scene.load("paper-phase-diagram", sets + [f"{k}={float(v)!r}" for k, v in values.items()])
    return engine.simulate(s)


@pytest.mark.parametrize("model", ["exact", "tabulated"])
def test_the_sweep_engine_and_single_runs_agree_bit_for_bit(model):
    """Each point as `engine.simulate` runs it (what `enneper-sym run` does): the same
    compiled loop on the same records takes the same steps, so the crossings over the top
    fall at the same times, the regime is the same, and the locking ratio (the same compiled
    least-squares slope of the same samples) is equal bit for bit. Label only, a point stops
    at its second crossing after the transient: exactly the single run's second one."""
    over = GRID6 if model == "exact" else OVER
    sets = SHORT + [f'effects.magnet.drive_model="{model}"', "sweep.settle=0.0"]
    full = sweep.run(sweep.plan("paper-phase-diagram", over, sets + ["sweep.locking=true"]),
                     progress=False)
    label = sweep.run(sweep.plan("paper-phase-diagram", over, sets), progress=False)
    assert full.failed == label.failed == 0
    transient = 1.0
    for i, row in enumerate(full.rows()):
        values = {k: row[k] for k in full.plan.keys}
        run = _single(sets, values)
        summary = run.summary()
        crossings = run.solution.t_events[0]
        after = crossings[crossings >= transient]
        assert row["regime"] == summary["regime"] == label.rows(i, i + 1)[0]["regime"]
        assert row["crossings"] == summary["crossings_after_transient"] == after.size
        assert row["locking_ratio"] == summary["locking_ratio"]  # bit for bit
        if after.size >= analysis.SPINNING_CROSSINGS:
            assert label.t_end[i] == after[analysis.SPINNING_CROSSINGS - 1]
            assert label.status[i] == 2 and label.nfev[i] < full.nfev[i]
        else:
            assert label.t_end[i] == full.t_end[i] == 4.0
    assert {r["regime"] for r in full.rows()} == {"spinning", "bounded"} or model != "exact"


@pytest.mark.parametrize("model", ["exact", "tabulated"])
def test_a_points_effects_have_the_types_of_a_single_runs(model, monkeypatch):
    """The effects the compiled loop hands the integrators are typed as engine.effects_of's
    for the scene (absent effects None, not Optional arrays): the sweep runs the single
    run's specialization of the integrators, the absent effects compiled out."""
    import numba

    sets = SHORT + [f'effects.magnet.drive_model="{model}"']
    plan = sweep.plan("paper-phase-diagram", OVER, sets)
    inputs = []
    monkeypatch.setitem(sweep_kernel.KERNELS, plan.method,
                        lambda tab, points, setup, out_i, out_f: inputs.append((points, setup)))
    sweep.integrate(plan, np.arange(plan.size))
    sweep_kernel._inputs(0, *inputs[0])  # the compiled typing of a point's inputs
    typed = {r.signature.return_type[1] for r in sweep_kernel._inputs.overloads.values()}
    single = numba.typeof(engine.effects_of(scene.load("paper-phase-diagram", sets)))
    assert single in typed
    assert not any(isinstance(t, numba.types.Optional) for effects in typed for t in effects)


def test_settled_points_keep_their_whole_runs_label():
    """sweep.settle: a label-only point stops once its samples at whole drive periods
    repeat (a periodic orbit); its regime and its crossings after the transient (capped at
    the terminal count) are those of its whole single run, at every point of the grid, and
    the settled ones stop sooner than they would at their crossings or their end."""
    regimes = set()
    for over in (GRID6, LOCKED):  # the plane, and a patch of locked spinning orbits
        settled = sweep.run(sweep.plan("paper-phase-diagram", over, ["sweep.settle=1e-6"]),
                            progress=False)
        plain = sweep.run(sweep.plan("paper-phase-diagram", over, ["sweep.settle=0.0"]),
                          progress=False)
        assert settled.failed == 0
        stopped = settled.status == sweep_kernel.SETTLED
        assert np.all(settled.nfev[stopped] < plain.nfev[stopped])
        assert np.all(settled.t_end[stopped] < plain.t_end[stopped])
        transient = settled.plan.base[sweep.COLUMNS["transient"]][0]
        for i, row in enumerate(settled.rows()):
            run = _single([], {k: row[k] for k in settled.plan.keys})
            crossings = run.solution.t_events[0]
            after = int(np.count_nonzero(crossings >= transient))
            assert row["regime"] == run.summary()["regime"]
            assert row["crossings"] == min(after, analysis.SPINNING_CROSSINGS)
        regimes |= set(settled.regime[stopped].tolist())
    assert regimes == {1, 2}  # bounded and spinning orbits both settle


@given(st.lists(st.floats(0.0, 1.0), min_size=1, max_size=6), st.floats(0.05, 1.0),
       st.floats(0.0, 3.0), st.floats(0.0, 10.0), st.floats(0.0, 10.0))
def test_recurrences_count_what_a_longer_run_would_cross(phases, cycle, t_sample, transient,
                                                          duration):
    """The crossings of the last cycle recurring after the stop, after the transient and up
    to the duration, against listing the recurrences one by one."""
    crossings = np.array([t_sample - cycle * (1 - x) for x in phases] + [t_sample - 2 * cycle])
    t_end = t_sample + 0.01 * cycle
    brute = sum(1 for c in crossings if t_sample - cycle < c <= t_sample
                for q in range(1, int(duration / cycle) + 3) if t_end < c + q * cycle <= duration
                and c + q * cycle >= transient)
    assert sweep_kernel._recurrences(crossings, crossings.size, t_sample, cycle, t_end,
                                     transient, duration) == brute


def test_a_periodic_orbit_is_found_at_its_period_and_a_growing_deviation_is_not():
    """The settle criterion on made-up samples at whole drive periods: a period-2 orbit
    approached geometrically (turning once a period, theta modulo 2 pi) settles at lag 2
    once its deviation is below the tolerance; a deviation far below the tolerance that
    grows (a state leaving an unstable orbit) does not."""
    f = 3.0
    scale = 2 * np.pi * f
    j = np.arange(12)
    orbit = np.where(j % 2 == 0, 0.4, -0.3) + 2 * np.pi * j  # period 2, one turn a period
    approach = np.c_[orbit + 0.5 ** j, scale * (np.where(j % 2 == 0, 1.0, -2.0) + 0.5 ** j)]
    settled_at = [k for k in range(2, 12) if sweep_kernel._period_of(approach, k, 1e-2, scale)]
    assert settled_at and sweep_kernel._period_of(approach, settled_at[0], 1e-2, scale) == 2
    deviation = 0.75 * 0.5 ** (np.arange(12) - 2)  # |x_k - x_(k-2)|, theta and omega alike
    k = settled_at[0]
    assert deviation[k - 1] <= 1e-2 < deviation[k - 2]  # the first with two samples within
    growing = np.c_[1e-9 * 1.5 ** j, np.zeros(12)]
    assert not any(sweep_kernel._period_of(growing, k, 1e-2, scale) for k in range(2, 12))


def test_settle_needs_an_explicit_pair():
    with pytest.raises(SceneError, match="sweep.settle.*needs an explicit pair"):
        sweep.plan("paper-phase-diagram", OVER, SHORT + ["sweep.settle=1e-6",
                                                         'solver.method="rk4"',
                                                         "solver.dt=0.001"])


def test_local_processes_and_a_dask_cluster_give_the_same_results():
    distributed = pytest.importorskip("distributed")
    p = sweep.plan("paper-phase-diagram", OVER, SHORT + ["sweep.locking=true"])
    here = sweep.run(p, progress=False)
    local = sweep.run(p, workers=2, progress=False)
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                                  dashboard_address=None) as cluster:
        remote = sweep.run(p, scheduler=cluster.scheduler_address, progress=False)
    assert here.rows() == local.rows() == remote.rows()
    assert [(r["effects.magnet.d"], r["effects.magnet.f"]) for r in here.rows()] == [
        (0.04, 1.0), (0.04, 6.0), (0.07, 1.0), (0.07, 6.0)]


# ---- through the command line ----------------------------------------------------------

def _main(capsys, *args):
    code = cli.main(["sweep", "paper-phase-diagram", *args])
    out, err = capsys.readouterr()
    return code, out, err


def _refused(capsys, tmp_path, *args):
    out = tmp_path / "out"
    code, stdout, err = _main(capsys, *args, "--out", str(out))
    assert code == 2 and "Traceback" not in err and len(err.strip().splitlines()) == 1, err
    assert not out.exists()
    return err


@pytest.mark.parametrize("args, message", [
    (["--workers", "0"], "--workers: 0: must be at least 1"),
    (["--workers", "-1"], "--workers: -1: must be at least 1"),
    (["--scheduler", "not an address"], "--scheduler: not an address: cannot connect"),
    (["--scheduler", "tcp://127.0.0.1:9"], "--scheduler: tcp://127.0.0.1:9: cannot connect"),
    (["--over", "sheet.aging=0.5:1.5:3"], "sheet.aging: must be in [0, 1]"),
])
def test_refusals(capsys, tmp_path, args, message):
    if "--scheduler" in args:
        pytest.importorskip("distributed")
    err = _refused(capsys, tmp_path, *args, *[a for s in SHORT for a in ("--set", s)])
    assert message in err


def test_scheduler_without_the_cluster_extra(capsys, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "distributed", None)  # import distributed fails
    err = _refused(capsys, tmp_path, "--scheduler", "tcp://127.0.0.1:8786")
    assert "needs the dask.distributed package: pip install 'enneper-sym[cluster]'" in err


def test_a_grid_beyond_the_memory_is_refused_with_the_estimate(capsys, tmp_path, monkeypatch):
    from enneper_sym import machine

    monkeypatch.setattr(machine, "memory_limit", lambda: 2**20)
    err = _refused(capsys, tmp_path, "--over", "effects.magnet.d=4cm:7cm:300", "--over",
                   "effects.magnet.f=1:6:300")
    assert "9e+04 points, ~11 MiB to hold, above the limit 1 MiB" in err


def test_workers_beyond_the_cores_are_capped(capsys, tmp_path):
    code, out, err = _main(capsys, "--over", OVER[0], "--workers", "1000", "--quiet",
                           "--out", str(tmp_path / "o"), *[a for s in SHORT for a in ("--set", s)])
    assert code == 0 and f"capped at {os.cpu_count()}" in err
    assert (tmp_path / "o" / "sweep.csv").read_text().count("\n") == 3


def test_a_failing_point_is_recorded_and_the_exit_status_says_so(capsys, tmp_path):
    """20 s cannot be done in 2000 steps, 0.5 s can: the sweep finishes, the failed row says
    why, the other is fine, exit 1."""
    out = tmp_path / "o"
    code, stdout, err = _main(capsys, "--over", "time.duration=0.5:20:2", "--set",
                              "time.transient=0.1", "--set", "solver.max_steps=2000", "--set",
                              "sweep.locking=true", "--quiet", "--out", str(out))
    assert code == 1 and "1 of 2 points failed" in err and "Traceback" not in err
    rows = (out / "sweep.csv").read_text().splitlines()
    assert rows[1].split(",")[1] != "failed" and "Too many steps" not in rows[1]
    assert rows[2].split(",")[1] == "failed" and "Too many steps" in rows[2]


def _interruptible():
    """Ctrl-C as a terminal delivers it: a suite started in the background (``&`` in a
    non-interactive shell) ignores SIGINT, and a child would inherit that."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _wait_for(predicate, timeout):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.05)
    return False


def test_ctrl_c_keeps_the_finished_chunks_and_resume_finishes(tmp_path):
    """Interrupted after a few chunks: it stops within seconds, exit 130, one line, no
    traceback, the chunks are kept; --resume computes only the rest, and the table is the
    one an uninterrupted sweep gives."""
    out = tmp_path / "o"
    over, sets = ["effects.magnet.d=4cm:7cm:16", "effects.magnet.f=2:6:4"], [
        "time.duration=40.0", "sweep.locking=true"]
    args = ["sweep", "paper-phase-diagram", "--over", over[0], "--over", over[1], "--set",
            sets[0], "--set", sets[1], "--quiet", "--out", str(out)]
    proc = subprocess.Popen(CLI + args, stderr=subprocess.PIPE, text=True,
                            preexec_fn=_interruptible)
    chunks = out / "chunks"
    started = _wait_for(lambda: len(list(chunks.glob("chunk-*.npz"))) >= 2, 300)
    proc.send_signal(signal.SIGINT)
    sent = time.monotonic()
    _, err = proc.communicate(timeout=60)
    assert started and proc.returncode == 130 and time.monotonic() - sent < 10
    assert "Traceback" not in err and "sweep interrupted:" in err and "--resume" in err
    kept = len(list(chunks.glob("chunk-*.npz")))
    assert 2 <= kept < 16 and not (out / "sweep.csv").exists()
    done = subprocess.run(CLI + args + ["--resume"], capture_output=True, text=True,
                          timeout=600)
    assert done.returncode == 0, done.stderr
    assert f"resuming: {kept} of 16 chunks already done" in done.stderr
    assert not chunks.exists()  # the finished set replaced the folder whole
    expect = sweep.run(sweep.plan("paper-phase-diagram", over, sets), progress=False).rows()
    lines = (out / "sweep.csv").read_text().splitlines()
    assert len(lines) == 65
    assert [line.split(",")[2] for line in lines[1:]] == [r["regime"] for r in expect]
    assert [float(line.split(",")[3]) for line in lines[1:]] == [r["locking_ratio"] for r in expect]


def test_resume_refuses_the_chunks_of_another_sweep(capsys, tmp_path):
    out = tmp_path / "o"
    (out / "chunks").mkdir(parents=True)
    (out / "chunks" / "manifest.json").write_text(json.dumps({"digest": "another"}))
    output.mark(out)  # as another sweep's store marks its output folder
    code, _, err = _main(capsys, "--over", OVER[0], "--resume", "--out", str(out),
                         *[a for s in SHORT for a in ("--set", s)])
    assert code == 2 and "--resume: " in err and "of another sweep" in err
    assert sorted(p.name for p in (out / "chunks").iterdir()) == ["manifest.json"]


def test_a_3000_by_3000_sweep_says_how_long_before_it_starts(tmp_path):
    """9 million points: the time and memory estimate comes first (about a minute of
    validation and calibration at most), and Ctrl-C then stops it cleanly."""
    out = tmp_path / "o"
    proc = subprocess.Popen(CLI + ["sweep", "paper-phase-diagram", "--over",
                                   "effects.magnet.d=4cm:7cm:3000", "--over",
                                   "effects.magnet.f=1:6:3000", "--quiet", "--out", str(out)],
                            stderr=subprocess.PIPE, text=True, preexec_fn=_interruptible)
    line = proc.stderr.readline()
    proc.send_signal(signal.SIGINT)
    _, rest = proc.communicate(timeout=120)
    assert line.startswith("enneper-sym: estimated ~") and "for 9e+06 points" in line, line
    assert "hours" in line or "days" in line
    assert proc.returncode == 130 and "Traceback" not in rest
