"""The tabulated drive: the generated harmonics against the generated torque, the table's
error against the exact torque at angles and times it was not built on, its convergence,
the effect in the equation of motion, the scene keys, and a trajectory. ~10 s."""

import numpy as np
import pytest

from enneper_sym import drive_table, engine, equation, scene
from enneper_sym.generated import magnet, magnet_radial

KERNELS = {"normal": magnet, "radial": magnet_radial}


def _drive(d="5 cm", moment="normal"):
    s = scene.load("paper-phase-diagram", ['effects.magnet.drive_model="exact"',
                                           f'effects.magnet.d="{d}"',
                                           f'effects.magnet.moment="{"tangent" if moment == "radial" else "normal"}"'])
    return engine.effects_of(s)[2]


def _random(n, seed=7):
    rng = np.random.default_rng(seed)
    return rng.uniform(-20.0, 20.0, n), rng.uniform(0.0, 10.0, n)


@pytest.mark.parametrize("moment", ["normal", "radial"])
def test_the_harmonics_make_the_torque(moment):
    """Qc cos(2 pi f t) + Qs sin(2 pi f t) of dipole_torque_harmonics is dipole_torque (two
    separately generated kernels) at random angles and times."""
    p = _drive(moment=moment)[:-1]
    kernel = KERNELS[moment]
    theta, t = _random(500)
    q = np.empty(theta.size)
    kernel.dipole_torque_array(theta, t, p, q)
    h = drive_table.exact_harmonics(theta, p, moment)
    w = 2 * np.pi * p[0] * t
    np.testing.assert_allclose(h[:, 0] * np.cos(w) + h[:, 1] * np.sin(w), q,
                               rtol=0, atol=1e-12 * np.max(np.abs(q)))
    assert all(kernel.torque_of_harmonics(ti, p[0], a, b) == pytest.approx(qi, abs=1e-12 * np.max(np.abs(q)))
               for ti, (a, b), qi in zip(t[:50], h[:50], q[:50]))


@pytest.mark.parametrize("d", ["3.2 cm", "7 cm"])
@pytest.mark.parametrize("moment", ["normal", "radial"])
def test_the_table_meets_its_tolerance_where_it_was_not_built(d, moment):
    """Off the sample and check grids, at random (theta, t), |Q_table - Q| / max |Q| stays
    within the tolerance and agrees with the error the table reports; more pieces for a
    tighter tolerance."""
    drive = _drive(d, moment)
    p, kernel = drive[:-1], KERNELS[moment]
    theta, t = _random(4000)
    exact = np.empty(theta.size)
    kernel.dipole_torque_array(theta, t, p, exact)
    scale = np.max(np.hypot(*drive_table.exact_harmonics(np.linspace(0, 2 * np.pi, 4001), p,
                                                         moment).T))
    pieces = []
    for tol in (1e-4, 1e-7, 1e-10):
        table = drive_table.build(p, moment, tol)
        got = np.array([drive_table.tabulated_torque(a, b, table.array) for a, b in zip(theta, t)])
        error = np.max(np.abs(got - exact)) / scale
        assert error <= tol and error <= 1.01 * table.error + 1e-15
        pieces.append(table.intervals)
        half = table.intervals // 2  # fewer pieces would not do: the smallest that meets it
        assert half < drive_table.MIN_INTERVALS or _error(p, moment, half) > tol
    assert pieces[0] < pieces[1] < pieces[2] <= 256


def _error(p, moment, intervals):
    """The relative error of M pieces on a check grid of 16384 angles."""
    check = 2 * np.pi * (np.arange(16384) + 0.5) / 16384
    exact = drive_table.exact_harmonics(check, p, moment)
    array = np.concatenate(([p[0], intervals, drive_table.DEGREE],
                            drive_table._pieces(p, moment, intervals).ravel()))
    return drive_table.measured_error(array, exact, np.max(np.hypot(*exact.T)), check)


def test_the_pieces_converge_at_their_order():
    """Degree-7 interpolants: the error falls as (2 pi / M)^8 when the pieces halve
    (observed order ~8.1 at d = 5 cm)."""
    p = _drive()[:-1]
    m = np.array([16, 32, 64])
    err = [_error(p, "normal", intervals) for intervals in m]
    order = -np.polyfit(np.log(m), np.log(err), 1)[0]
    assert 7.5 < order < 9.0, (err, order)


def test_the_effect_in_the_equation_of_motion():
    """drive_table in place of drive: theta'' changes by at most tolerance x max|Q| / I;
    both at once are refused; the table is an effect of its own (compiled in only when
    given)."""
    s = scene.load("paper-spinning")
    drive = engine.effects_of(s)[2]
    table = engine.tabulate(drive, 1e-9)
    inertia, k = s.sheet.inertia, s.sheet.stiffness
    exact = equation.make_effects((inertia, k), (s.sheet.damping,), drive=drive)
    tabulated = equation.make_effects((inertia, k), (s.sheet.damping,), drive_table=table.array)
    theta, t = _random(200, seed=3)
    q_max = np.max(np.hypot(*drive_table.exact_harmonics(np.linspace(0, 2 * np.pi, 4001),
                                                         drive[:-1]).T))
    for a, b in zip(theta, t):
        ya, yb = equation.evaluate(b, [a, 0.3], exact), equation.evaluate(b, [a, 0.3], tabulated)
        assert ya[0] == yb[0] and abs(ya[1] - yb[1]) <= 1e-9 * q_max / inertia
    with pytest.raises(ValueError, match="same drive"):
        equation.make_effects((inertia, k), drive=drive, drive_table=table.array)
    with pytest.raises(ValueError, match="not a table"):
        equation.make_effects((inertia, k), drive_table=table.array[:-1])
    other_degree = np.r_[table.array[:2], 5.0, np.zeros(table.intervals * 2 * 6)]
    with pytest.raises(ValueError, match="not a table"):  # evaluated at DEGREE only
        equation.make_effects((inertia, k), drive_table=other_degree)
    assert any(str(sig[2]).endswith("none, array(float64, 1d, C))")
               for sig in equation.rhs.signatures)


@pytest.mark.parametrize("key, value, reason", [
    ("drive_model", '"fast"', "not one of exact, tabulated"),
    ("drive_tolerance", "1e-15", "out of range"),
    ("drive_tolerance", "0.5", "out of range"),
])
def test_scene_keys_are_validated(key, value, reason):
    with pytest.raises(scene.SceneError) as info:
        scene.load("paper-spinning", [f"effects.magnet.{key}={value}"])
    assert info.value.key == f"effects.magnet.{key}" and reason in info.value.reason


def test_a_trajectory_with_the_tabulated_drive():
    """paper-bounded (not chaotic) over its 10 s at drive_tolerance 1e-10 against the exact
    drive (both at rtol 1e-11): they differ by less than 1e-8 rad (observed ~1e-10), and
    the run says how its drive was tabulated."""
    sets = ["solver.rtol=1e-11", "solver.atol=1e-13"]
    exact = engine.simulate(scene.load("paper-bounded", sets))
    table = engine.simulate(scene.load("paper-bounded", sets + [
        'effects.magnet.drive_model="tabulated"', "effects.magnet.drive_tolerance=1e-10"]))
    assert np.max(np.abs(exact.theta - table.theta)) < 1e-8
    assert any(n.startswith("drive tabulated: ") for n in table.notes)
    assert table.summary()["regime"] == exact.summary()["regime"] == "bounded"
