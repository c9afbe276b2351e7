"""Dimension checking: correct formulas pass, wrong ones fail naming the formula; ledger rows."""

from pathlib import Path

import pytest
import sympy as sp
from sympy.physics.units import length, mass, time

from enneper_sym.derive import dimensions as dim
from enneper_sym.derive import dynamics as dyn
from enneper_sym.derive import energy as en

LEDGER = Path(__file__).resolve().parents[1] / "generated" / "CLAIMS.md"

h, Y, nu, tau, R, r_edge = en.h, en.Y, en.nu, dyn.tau, en.R, en.r_edge
I, beta, k = dyn.I_s, dyn.beta_s, dyn.k_s


def test_derived_closed_forms_have_their_dimensions():
    dim.require("k", en.stiffness_closed().subs(en.rho_edge, r_edge / R), dim.ENERGY)
    dim.require("beta", (tau * h**3 / 6 * en.total_curvature_closed()), dim.DAMPING)
    dim.require("t_relax", I / beta, time)
    dim.require("f0", sp.sqrt(k / I) / (2 * sp.pi), 1 / time)
    assert dim.same(dim.dimension_of(dyn.rho * h * R**4), mass * length**2)


@pytest.mark.parametrize("name, expr, expected, fragment", [
    ("paper t_relax", beta / I, time, "has dimension 1/T"),
    ("energy plus inertia", k + I, dim.ENERGY, "adds"),
    ("sine of a length", sp.sin(R), dim.DIMENSIONLESS, "argument R of sin"),
    ("log of a length", sp.log(1 + r_edge), dim.DIMENSIONLESS, "adds"),
    ("length to a symbolic power", R**en.n, length, "symbolic power"),
    ("undeclared symbol", sp.Symbol("mystery") * h, length, "no declared dimension"),
])
def test_wrong_formulas_fail_naming_the_formula(name, expr, expected, fragment):
    with pytest.raises(dim.DimensionMismatch) as info:
        dim.require(name, expr, expected)
    assert str(info.value).startswith(name) and fragment in str(info.value)


def test_check_is_a_ledger_row_and_raises_on_mismatch():
    row = dim.check("x.k", "test", "k", en.stiffness_closed(), dim.ENERGY)
    assert row.verdict == "ours"
    with pytest.raises(dim.DimensionMismatch, match="beta"):
        dim.check("x.beta", "test", "beta", h**3 * Y, dim.DAMPING)


def test_paper_relation_claims():
    wrong = dim.paper_dimension_claim("x", "s", "t_relax", time, beta / I, expect="differs",
                                      because="a rate")
    assert wrong.verdict == "differs"
    right = dim.paper_dimension_claim("y", "s", "beta", dim.DAMPING, h**3 * tau)
    assert right.verdict == "matches"


def test_ledger_records_the_dimension_and_paper_verdicts():
    text = LEDGER.read_text()
    expected = {
        "dynamics.dimension.paper_t_relax": "differs",
        "dynamics.dimension.paper_beta": "matches",
        "dynamics.dimension.paper_inertia": "matches",
        "energy.dimension.paper_eq2": "matches",
        "energy.bending_prefactor": "differs",
        "dynamics.inertia.leading": "differs",
        "dynamics.relaxation_time": "differs",
        "dynamics.damping": "differs",
        "dynamics.coupling.translations": "matches",
        "dynamics.aging.inertia": "differs",
        "energy.aging.renormalization": "matches",
    }
    for row_id, verdict in expected.items():
        line = next((ln for ln in text.splitlines() if ln.startswith(f"| {row_id} |")), None)
        assert line is not None, row_id
        assert f"**{verdict}**" in line or f"| {verdict} |" in line, (row_id, line)
