"""The Sheet: defaults reproduce the paper's estimates, kernels are used, bad input refused."""

import dataclasses
import math

import pytest

from enneper_sym.generated import dynamics as D
from enneper_sym.generated import energy as E
from enneper_sym.sheet import ParameterError, Sheet


def test_defaults_reproduce_paper_estimates():
    s = Sheet()
    assert s.natural_frequency == pytest.approx(6.0, rel=2e-3)  # "f0 ~ 6 Hz"
    assert s.relaxation_time == pytest.approx(1 / 6, rel=2e-2)  # "t_relax ~ 1/6 s"
    assert s.underdamped and s.quality > 1
    assert 0 < s.damped_frequency < s.natural_frequency
    assert s.total_curvature == pytest.approx(0.8 * math.pi, rel=1e-14)


def test_properties_are_the_kernels():
    s = Sheet(r_edge=0.05, thickness=2e-3, aging=0.3, viscosity=500.0, inertia_aging=1e-7)
    k = E.stiffness(0.05, s.R, 2e-3, s.young, s.poisson, 0.3, 1.0)
    beta = D.damping(0.05, s.R, 2e-3, 500.0, 1.0)
    inertia = D.inertia_n1(s.c, s.R, 0.05, 2e-3, s.density, 0.3, 1e-7)[0]
    assert (s.stiffness, s.damping, s.inertia) == (k, beta, inertia)
    assert s.inertia == pytest.approx(D.inertia_n1(s.c, s.R, 0.05, 2e-3, s.density, 0, 0)[0]
                                      + 1e-7 * 0.09, rel=1e-12)
    f0, t_relax, f_d, _q = D.pendulum_constants(inertia, beta, k)
    assert (s.natural_frequency, s.relaxation_time, s.damped_frequency) == (f0, t_relax, f_d)


def test_fresh_plate_is_overdamped_with_finite_relaxation_time():
    s = Sheet(aging=0.0)
    assert s.natural_frequency == 0.0
    assert math.isnan(s.damped_frequency)
    assert math.isfinite(s.relaxation_time) and s.relaxation_time > 0
    assert not s.underdamped


@pytest.mark.parametrize("inertia_aging", [0.0, 1e-6, 1e-4])
def test_critical_aging_is_the_transition(inertia_aging):
    s = Sheet(inertia_aging=inertia_aging)
    delta_c = s.critical_aging
    assert 0 < delta_c <= 1
    assert s.replace(aging=delta_c).quality == pytest.approx(1.0, rel=1e-9)
    assert not s.replace(aging=0.5 * delta_c).underdamped
    assert s.replace(aging=min(1.0, 2 * delta_c)).underdamped


def test_undamped_and_order_two():
    s = Sheet(viscosity=0.0)
    assert s.relaxation_time == math.inf and s.damped_frequency == s.natural_frequency
    s2 = Sheet(order=2)
    assert s2.total_curvature == pytest.approx(8 * math.pi * 0.5**4 / (1 + 0.5**4))
    assert s2.inertia > 0


def test_frozen():
    with pytest.raises(dataclasses.FrozenInstanceError):
        Sheet().aging = 0.5


@pytest.mark.parametrize("name, value, reason", [
    ("thickness", -1e-3, "must be > 0"),
    ("thickness", 0.0, "must be > 0"),
    ("R", 0.0, "must be > 0"),
    ("R", -0.1, "must be > 0"),
    ("r_edge", -0.01, "must be > 0"),
    ("c", 0.0, "must be > 0"),
    ("density", -1.0, "must be > 0"),
    ("young", 0.0, "must be > 0"),
    ("poisson", 0.6, "(-1, 0.5]"),
    ("poisson", -1.0, "(-1, 0.5]"),
    ("aging", 1.5, "[0, 1]"),
    ("aging", -0.1, "[0, 1]"),
    ("viscosity", -1.0, ">= 0"),
    ("inertia_aging", -1e-6, ">= 0"),
    ("order", 3, "orders (1, 2)"),
    ("order", 1.0, "integer"),
    ("thickness", float("nan"), "finite"),
    ("young", float("inf"), "finite"),
    ("aging", "0.5", "real number"),
    ("c", True, "real number"),
])
def test_refusals(name, value, reason):
    with pytest.raises(ParameterError) as info:
        Sheet(**{name: value})
    assert info.value.parameter == name
    assert name in str(info.value) and reason in str(info.value)
    assert isinstance(info.value, ValueError)


def test_poisson_half_is_accepted():
    assert Sheet(poisson=0.5).stiffness > 0
