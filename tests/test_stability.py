"""Fixed-step methods beyond their stability limit are refused; coarse ones are flagged.

References: RK4's stability polynomial on the imaginary axis, |R(iy)|^2 = 1 - y^6/72 +
y^8/576 (Hairer & Wanner II, Sec. IV.2), equal to 1 at y = 2 sqrt 2; velocity Verlet's
step matrix on q'' = -q, [[1 - y^2/2, y], [-y (1 - y^2/4), 1 - y^2/2]] (trace 2 - y^2,
stable to y = 2), and the triple jump as three such Verlet steps of y w1, y w0, y w1.
"""

import math

import numpy as np
import pytest

from enneper_sym import cli
from enneper_sym.integrators import TABLEAUS, stability
from enneper_sym.integrators import _tableaus as T


def _verlet(y):
    return np.array([[1 - y * y / 2, y], [-y * (1 - y * y / 4), 1 - y * y / 2]])


def test_rk4_limit_is_two_sqrt_two():
    assert stability.imaginary_limit(TABLEAUS["rk4"]) == pytest.approx(2 * math.sqrt(2),
                                                                       abs=1e-9)
    for y in (0.5, 1.7, 2.8):
        r = stability.amplification(TABLEAUS["rk4"], 1j * y)
        assert abs(r) ** 2 == pytest.approx(1 - y**6 / 72 + y**8 / 576, rel=1e-13)


def test_splitting_limits_from_the_verlet_matrix():
    assert stability.imaginary_limit(TABLEAUS["verlet"]) == pytest.approx(2.0, abs=1e-9)
    for x in (0.3, 1.0, 1.9):
        assert stability.splitting_trace(TABLEAUS["verlet"], x) == pytest.approx(
            np.trace(_verlet(x)), rel=1e-13)
        jump = _verlet(T._W1 * x) @ _verlet(T._W0 * x) @ _verlet(T._W1 * x)
        assert stability.splitting_trace(TABLEAUS["yoshida4"], x) == pytest.approx(
            np.trace(jump), rel=1e-12)
    limit = stability.imaginary_limit(TABLEAUS["yoshida4"])
    traces = [abs(np.trace(_verlet(T._W1 * x) @ _verlet(T._W0 * x) @ _verlet(T._W1 * x)))
              for x in (limit - 1e-6, limit + 1e-6)]
    assert traces[0] <= 2 < traces[1] and 1.5 < limit < 1.6


@pytest.mark.parametrize("sets, needle", [
    (["effects.damping=false", "solver.method=yoshida4", "solver.dt=0.2"], "take dt < 0.0417"),
    (["solver.method=rk4", "solver.dt=1"], "take dt < 0.0785"),
])
def test_unstable_fixed_steps_are_refused(sets, needle, tmp_path, capsys):
    """The issue's cases: yoshida4 at dt = 0.2 s ran to 'spinning' with its energy grown
    2090x, rk4 at dt = 1 s to theta = -3.7e6, both with status 0."""
    out = tmp_path / "run"
    argv = ["run", "--out", str(out)] + [a for s in sets for a in ("--set", s)]
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert "linear stability limit" in err and needle in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1 and not out.exists()


def test_coarse_stable_step_and_energy_drift_are_said(tmp_path, capsys):
    out = tmp_path / "run"
    argv = ["run", "--out", str(out), "--json", "--set", "effects.damping=false", "--set",
            "solver.method=verlet", "--set", "solver.dt=0.05", "--set", "time.duration=0.5"]
    assert cli.main(argv) == 0
    captured = capsys.readouterr()
    assert "steps a period only" in captured.err
    assert "energy of this conservative run drifts" in captured.out
