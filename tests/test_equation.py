"""The composed equation of motion: generated kernels only, effects in or out."""

import inspect
from pathlib import Path

import numpy as np
import pytest

from enneper_sym import equation as E
from enneper_sym.generated import dynamics as gdyn
from enneper_sym.generated import energy as gen

LEDGER = Path(E.__file__).resolve().parent.parent / "generated" / "CLAIMS.md"
I, K = 2.0e-6, 3.0e-4
STATES = [(0.3, -1.2), (2.9, 4.0), (-7.1, 0.05), (0.0, 0.0)]


def test_elastic_only_is_the_generated_kernel():
    eff = E.make_effects([I, K])
    for theta, omega in STATES:
        got = tuple(E.evaluate(0.7, [theta, omega], eff))
        assert got == gdyn.pendulum_rhs(theta, omega, I, 0.0, K)


def test_damping_is_the_generated_kernel():
    eff = E.make_effects([I, K], damping=[1.5e-7])
    for theta, omega in STATES:
        assert tuple(E.evaluate(0.0, [theta, omega], eff)) == \
            gdyn.pendulum_rhs(theta, omega, I, 1.5e-7, K)


def test_damping_none_equals_zero_damping_bitwise():
    absent = E.make_effects([I, K])
    zero = E.make_effects([I, K], damping=[0.0])
    for theta, omega in STATES:
        assert np.array_equal(E.evaluate(1.0, [theta, omega], absent),
                              E.evaluate(1.0, [theta, omega], zero))


def test_shaking_and_gravity_are_derived_zero_in_the_ledger():
    text = LEDGER.read_text()
    row = next(line for line in text.splitlines()
               if line.startswith(f"| {E.DERIVED_ZERO['shaking']} |"))
    assert "**matches**" in row and "(0, 0)" in row
    assert set(E.DERIVED_ZERO.values()) == {"dynamics.coupling.translations"}


def test_energies_are_the_generated_kernels():
    y = np.array([[0.2, -2.0, 3.1], [1.0, 0.0, -5.0]])
    out = E.energy(y, [I, K])
    for i in range(3):
        assert out[0, i] == gdyn.kinetic_energy(y[1, i], I)
        assert out[1, i] == gen.elastic_energy(y[0, i], K)
    # and they are what they say (independent check)
    np.testing.assert_allclose(out[0], I * y[1] ** 2 / 2, rtol=1e-15)
    np.testing.assert_allclose(out[1], K * (1 - np.cos(y[0])), rtol=1e-14)


def test_absent_effects_are_not_compiled_in():
    E.evaluate(0.0, [0.1, 0.2], E.make_effects([I, K]))
    E.evaluate(0.0, [0.1, 0.2], E.make_effects([I, K], damping=[1e-7]))
    sigs = [str(s[2]) for s in E.rhs.signatures]
    assert any("none, none" in s for s in sigs)


@pytest.mark.parametrize("bad, message", [
    (dict(elastic=None), "always on"),
    (dict(elastic=[1.0]), "expected 2 parameters"),
    (dict(elastic=[1.0, np.nan]), "finite"),
    (dict(elastic=[1.0, 1.0], damping=[1.0, 2.0]), "expected 1 parameters"),
    (dict(elastic=[[1.0, 1.0]]), "1-D"),
    (dict(elastic=[0.0, 1.0]), "I > 0"),
    (dict(elastic=[1.0, -1.0]), "k >= 0"),
    (dict(elastic=[1.0, 1.0], damping=[-0.1]), "beta >= 0"),
])
def test_make_effects_refuses(bad, message):
    with pytest.raises(ValueError, match=message):
        E.make_effects(**bad)


def test_drive_parameters_follow_the_generated_kernel():
    from enneper_sym.generated import magnet

    names = tuple(inspect.signature(magnet.dipole_torque.py_func).parameters)
    assert names == ("theta", "t", "p")
    assert E.DRIVE_PARAMETERS == magnet.DIPOLE_TORQUE_P + ("moment",)


@pytest.mark.parametrize("moment", ["normal", "radial"])
def test_drive_adds_the_generated_torque(moment):
    import importlib

    module = importlib.import_module("enneper_sym.generated." +
                                     {"normal": "magnet", "radial": "magnet_radial"}[moment])
    values = dict(f=3.0, r_m=0.04, phi_m=0.2, theta_bar=0.1, c=0.7, R=0.05, d=0.05, m1=0.1,
                  m2=0.5, mu0=4e-7 * np.pi, a_h=1.0, a_t=0.0, a_z=0.0, b_h=0.0, b_t=0.0, b_z=1.0)
    drive = E.drive_parameters(moment, **values)
    undriven = E.make_effects([I, K], damping=[1e-7])
    driven = E.make_effects([I, K], damping=[1e-7], drive=drive)
    for theta, omega in STATES:
        q = module.dipole_torque(theta, 0.13, drive[:-1])
        a = E.evaluate(0.13, [theta, omega], undriven)
        b = E.evaluate(0.13, [theta, omega], driven)
        assert b[0] == a[0] and b[1] == a[1] + q / I


def test_drive_refuses_unknown_moment():
    with pytest.raises(ValueError, match="moment"):
        E.drive_parameters("sideways")
