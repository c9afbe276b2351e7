"""The areal shrinking from the metric kernel and the Methods' six annuli."""

import numpy as np
import pytest

from enneper_sym import fabrication
from enneper_sym.sheet import Sheet


def closed_form(r, c, R):
    return (c * (1 + (r / R) ** 2)) ** 2  # Methods: Omega(r) = [c (1 + (r/R)^2)]^2


def test_areal_shrinking_is_the_methods_closed_form():
    c, R = 0.7, 0.12
    r = np.linspace(0, 0.12, 41)
    np.testing.assert_allclose(fabrication.areal_shrinking(r, c, R), closed_form(r, c, R),
                               rtol=1e-13)


def test_six_annuli_of_the_paper_sheet():
    s = Sheet()
    steps = fabrication.annuli(s.c, s.R, s.r_edge, 6)
    lo, hi = closed_form(0.0, s.c, s.R), closed_form(s.r_edge, s.c, s.R)
    assert steps.radii[0] == 0.0 and steps.radii[-1] == s.r_edge
    assert np.all(np.diff(steps.radii) > 0)
    # equal steps in Omega, each the midpoint of its annulus' range of the smooth Omega
    np.testing.assert_allclose(np.diff(steps.levels), (hi - lo) / 6, rtol=1e-12)
    ends = closed_form(steps.radii, s.c, s.R)
    np.testing.assert_allclose(steps.levels, 0.5 * (ends[:-1] + ends[1:]), rtol=1e-12)
    # the radii invert the closed form: r = R sqrt(sqrt(Omega)/c - 1)
    bounds = np.linspace(lo, hi, 7)
    np.testing.assert_allclose(steps.radii, s.R * np.sqrt(np.sqrt(bounds) / s.c - 1),
                               rtol=1e-10, atol=1e-15)
    # the smooth curve crosses each level inside its annulus
    assert np.all((steps.crossings > steps.radii[:-1]) & (steps.crossings < steps.radii[1:]))
    np.testing.assert_allclose(closed_form(steps.crossings, s.c, s.R), steps.levels,
                               rtol=1e-12)
    assert steps(0.0) == steps.levels[0] and steps(s.r_edge) == steps.levels[-1]


def test_refuses_bad_steps():
    with pytest.raises(ValueError, match="steps"):
        fabrication.annuli(0.7, 0.12, 0.06, 0)
    with pytest.raises(ValueError, match="r_edge"):
        fabrication.annuli(0.7, 0.12, 0.0)
