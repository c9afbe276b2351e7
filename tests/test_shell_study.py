"""The reduction under the drive (enneper_sym.shell_study) on the smallest mesh."""

from __future__ import annotations

import math

import numpy as np
import pytest

from enneper_sym import shell_study
from enneper_sym.derive import shell as derived


def test_a_case_is_the_same_scene_in_both_models():
    sets = shell_study._drive(12.0, d=0.04, duration=0.2, transient=0.05)
    pendulum = shell_study.load("paper-spinning", sets)
    shell = shell_study.load("paper-spinning", sets, model="shell")
    assert (pendulum.model, shell.model) == ("pendulum", "shell")
    assert pendulum.effects == shell.effects and pendulum.sheet == shell.sheet
    assert shell.effects["magnet"]["f"] == 12.0 and shell.effects["magnet"]["d"] == 0.04


def test_a_driven_case_on_the_smallest_mesh():
    """A short driven run of both models at 3 rings: the shell's energy balance closes, its
    locking ratio is the least-squares slope of its Bonnet angle over pi f (numpy's polyfit
    here), and the decimated series' envelopes bound every sample."""
    sets = shell_study._drive(4.0, duration=0.06, transient=0.0) + ["time.output_step=0.002"]
    row, series = shell_study.case("tiny", "paper-spinning", 3, 2e-3, sets)
    assert row["shell_status"] == 0 and row["shell_energy_balance"] < 1e-9
    assert row["pendulum_regime"] == row["shell_regime"] == "bounded"  # 60 ms: no turn yet
    slope = np.polyfit(series["t"], series["theta"], 1)[0]
    assert math.isclose(row["shell_ratio"], slope / (math.pi * 4.0), rel_tol=1e-9)
    rows = list(shell_study.decimated(series, step=0.01))
    assert len(rows) == math.ceil(series["t"].size / 5)
    envelope = np.array([r[2] for r in rows])
    assert np.all(np.repeat(envelope, 5)[:series["t"].size] >= np.abs(series["flapping"]))
    assert envelope.max() == np.abs(series["flapping"]).max() == row["shell_max_flapping_m"]


def test_the_ledgers_driven_rows_quote_the_study_table():
    """The numbers derive/shell.py quotes for shell.driven_regimes and shell.small_d_spinning
    are those of benchmarks/shell-study.csv (its 6 significant digits)."""
    import csv

    table = {r["case"]: r for r in csv.DictReader(open(shell_study.TABLE))}
    fields = ("f_hz", "d_m", "pendulum_regime", "pendulum_max_abs_theta", "shell_regime",
              "shell_max_abs_theta", "shell_max_residual_m", "shell_late_flapping_m")
    for case, quoted in derived.DRIVEN.items():
        row = table[case]
        for field, value in zip(fields, quoted):
            if isinstance(value, str):
                assert row[field] == value, (case, field)
            else:
                assert float(row[field]) == pytest.approx(value, rel=1e-6), (case, field)


def test_the_ledgers_flapping_offsets_are_the_series():
    """derive/shell.py FLAP_OFFSET_10: the shell's mean Bonnet angle over the last 0.5 s of
    each 10-ring flapping-drive case, from benchmarks/shell-study-series.csv (3 decimals)."""
    import csv

    series = {}
    for r in csv.DictReader(open(shell_study.SERIES)):
        series.setdefault(r["case"], []).append((float(r["t"]), float(r["theta"])))
    for case, quoted in derived.FLAP_OFFSET_10.items():
        t, theta = np.array(series[case]).T
        assert theta[t >= t[-1] - 0.5].mean() == pytest.approx(quoted, abs=5e-4), case
