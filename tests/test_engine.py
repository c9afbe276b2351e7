"""The engine: only the effects and observables a scene calls for; the paper's regimes."""

import json
import subprocess
import sys

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from enneper_sym import analysis, engine, scene

SHORT = ["time.duration=1.0", "time.output_step=0.01", "observables.orientation=false",
         "observables.energies=false"]
MAGNET = ["effects.magnet.m1=0.18", "effects.magnet.m2=32", "effects.magnet.d=0.05",
          "effects.magnet.f=4"]


def trajectory(*sets):
    return engine.simulate(scene.load("paper-free-aged", SHORT + list(sets)))


def test_damping_left_out_equals_zero_viscosity():
    absent = trajectory("effects.damping=false", "sheet.viscosity=0.0")
    zero = trajectory("sheet.viscosity=0.0")
    assert "damping" not in absent.scene.effects and "damping" in zero.scene.effects
    np.testing.assert_array_equal(absent.solution.y, zero.solution.y)


def test_magnet_left_out_equals_zero_moment():
    absent = trajectory()
    zero = trajectory(*MAGNET, "effects.magnet.m1=0.0")
    assert "magnet" in zero.scene.effects
    np.testing.assert_array_equal(absent.solution.y, zero.solution.y)
    driven = trajectory(*MAGNET)
    assert np.max(np.abs(driven.theta - absent.theta)) > 1e-3  # the drive does act


def test_shaking_and_gravity_change_nothing_and_say_why():
    plain = trajectory()
    shaken = trajectory("effects.shaking.amplitude=1e-3", "effects.shaking.f=10",
                        "effects.gravity=true")
    np.testing.assert_array_equal(plain.solution.y, shaken.solution.y)
    assert any("shaking" in n and "vanish" in n for n in shaken.notes)


def test_only_requested_observables_are_computed():
    bare = trajectory()
    assert bare.observables == {}
    full = trajectory("observables.orientation=true", "observables.energies=true",
                      "observables.edge_points=['0 deg', '90 deg']",
                      "observables.snapshots=['0.5 s']")
    assert set(full.observables) == {"orientation", "orientation_eccentricity",
                                     "kinetic_energy", "elastic_energy", "edge_0deg",
                                     "edge_90deg", "snapshot_0.5s"}
    assert full.observables["edge_90deg"].shape == (full.t.size, 3)
    assert full.observables["snapshot_0.5s"].shape == (17, 49, 3)


def test_energy_decays_by_the_dissipation_of_the_model():
    run = trajectory("observables.energies=true", "time.output_step=0.001")
    energy = run.observables["kinetic_energy"] + run.observables["elastic_energy"]
    assert np.all(np.diff(energy) <= 1e-12 * energy[0])


def test_methods_fit_on_the_model_recovers_f0_and_t_relax():
    run = engine.simulate(scene.load("paper-free-aged", ["observables.orientation=false",
                                                         "state.theta=0.05"]))
    fit = analysis.free_dynamics_fit(run.t, run.theta)
    sheet = run.scene.sheet
    assert fit.relaxation_time == pytest.approx(sheet.relaxation_time, rel=1e-3)
    assert fit.natural_frequency == pytest.approx(sheet.natural_frequency, rel=1e-3)


@pytest.mark.parametrize("name,regime", [("paper-spinning", "spinning"),
                                         ("paper-bounded", "bounded")])
def test_paper_driven_scenes_through_the_cli(tmp_path, name, regime):
    done = subprocess.run([sys.executable, "-m", "enneper_sym.cli", "run", name, "--json",
                           "--out", str(tmp_path / name), "--set",
                           "observables.orientation=false"],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    summary = json.loads(done.stdout)
    assert summary["regime"] == regime
    assert summary["locking_ratio"] is not None


@settings(max_examples=300, deadline=None)
@given(duration=st.floats(1e-3, 1e3), per_step=st.integers(1, 10**5))
def test_output_times_end_at_the_duration_and_never_pass_it(duration, per_step):
    """n steps of duration / n can round to just past the end or to within roundoff of it:
    the grid still ends exactly at the duration, with no sample beyond it or next to it."""
    step = duration / per_step * (1 + 1e-15)
    times = engine.times_of(duration, step)
    assert times[0] == 0.0 and times[-1] == duration
    gaps = np.diff(times)
    assert np.allclose(gaps[:-1], step, rtol=1e-9) and gaps[-1] > 1e-9 * step
