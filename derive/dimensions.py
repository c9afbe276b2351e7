"""Dimensional analysis of derived formulas and of the paper's printed relations.

Every physical symbol of the energy and dynamics derivations is given an SI dimension in
:data:`DIMENSIONS` (SymPy's ``sympy.physics.units`` dimension system). :func:`dimension_of`
walks an expression: sums must have terms of one dimension, arguments of ``sin``, ``cos``,
``log``, ``exp``, ``atan``... must be dimensionless, exponents must be dimensionless
numbers. A mismatch raises :class:`DimensionMismatch` naming the formula.

:func:`check` turns a successful check into a ledger row of our own (``identity``), so that
a wrong formula stops the run; :func:`paper_dimension_claim` records the dimension of a
relation printed in the paper as a paper claim (``matches`` or ``differs``).
"""

from __future__ import annotations

import sympy as sp
from sympy.physics.units import Dimension, length, mass, time
from sympy.physics.units.systems.si import dimsys_SI as SI

from .record import identity, paper_claim

DIMENSIONLESS = Dimension(1)
ENERGY = mass * length**2 / time**2
PRESSURE = ENERGY / length**3
INERTIA = mass * length**2
VISCOSITY = PRESSURE * time
DAMPING = ENERGY * time  # beta: 2 beta theta_dot is a torque (energy per radian)
RATE = 1 / time
DENSITY = mass / length**3

# Symbols of the derivations, by name: the map is keyed by name so that the same physical
# quantity declared with different assumptions in two modules gets one dimension.
DIMENSIONS: dict[str, Dimension] = {
    # geometry
    "r": length, "R": length, "r_edge": length, "c": DIMENSIONLESS, "n": DIMENSIONLESS,
    "phi": DIMENSIONLESS, "theta": DIMENSIONLESS, "theta_bar": DIMENSIONLESS,
    "x": DIMENSIONLESS, "rho_edge": DIMENSIONLESS,
    # thickness coordinate and thickness
    "z": length, "h": length,
    # material
    "rho": DENSITY, "Y": PRESSURE, "nu": DIMENSIONLESS, "tau": VISCOSITY,
    "zeta": VISCOSITY, "kbar": PRESSURE, "delta": DIMENSIONLESS,
    # pendulum
    "I": INERTIA, "I_delta": INERTIA, "I_0": INERTIA, "beta": DAMPING, "k": ENERGY,
    "k_1": ENERGY, "t": time, "omega": RATE, "theta_dot": RATE, "f0": RATE,
    "t_relax": time, "omega0": RATE, "omega_D": RATE, "f_D": RATE,
    # mount and gravity
    "u_x": length, "u_y": length, "u_z": length, "g": length / time**2,
}

_L, _M, _T = sp.symbols("L M T", positive=True)
_BASE = {"length": _L, "mass": _M, "time": _T}


class DimensionMismatch(ValueError):
    """A formula is dimensionally inconsistent; the message names it."""


def _deps(dim: Dimension) -> dict:
    return {str(k.name if hasattr(k, "name") else k): v
            for k, v in SI.get_dimensional_dependencies(dim).items()}


def as_expr(dim: Dimension) -> sp.Expr:
    """A dimension as a monomial in the base symbols L, M, T (for the ledger)."""
    out = sp.Integer(1)
    for name, power in _deps(dim).items():
        key = str(name).replace("Dimension(", "").rstrip(")").split(",")[0].strip()
        out *= _BASE.get(key, sp.Symbol(key)) ** power
    return out


def same(a: Dimension, b: Dimension) -> bool:
    return _deps(a) == _deps(b)


def dimension_of(expr, name: str = "formula", dims: dict[str, Dimension] | None = None):
    """The dimension of ``expr``; raises :class:`DimensionMismatch` naming ``name``."""
    dims = DIMENSIONS if dims is None else dims

    def walk(e):
        e = sp.sympify(e)
        if e.is_Number or e in (sp.pi, sp.E) or e.is_NumberSymbol:
            return DIMENSIONLESS
        if e.is_Symbol:
            if e.name not in dims:
                raise DimensionMismatch(f"{name}: symbol {e.name!r} has no declared dimension")
            return dims[e.name]
        if e.is_Mul:
            out = DIMENSIONLESS
            for a in e.args:
                out = out * walk(a)
            return out
        if e.is_Pow:
            base, power = e.args
            if not same(walk(power), DIMENSIONLESS):
                raise DimensionMismatch(f"{name}: exponent {power} is not dimensionless")
            b = walk(base)
            if same(b, DIMENSIONLESS):
                return DIMENSIONLESS
            if not power.is_number:
                raise DimensionMismatch(
                    f"{name}: dimensional base {base} raised to a symbolic power {power}")
            return b**power
        if e.is_Add:
            terms = [(a, walk(a)) for a in e.args]
            first, d0 = terms[0]
            for a, d in terms[1:]:
                if not same(d, d0):
                    raise DimensionMismatch(
                        f"{name}: adds {first} [{as_expr(d0)}] and {a} [{as_expr(d)}]")
            return d0
        if isinstance(e, (sp.Abs, sp.re, sp.im, sp.conjugate)):
            return walk(e.args[0])
        if isinstance(e, (sp.Max, sp.Min)):
            return walk(sp.Add(*e.args))  # forces equal dimensions
        if isinstance(e, sp.Function):
            for a in e.args:
                if not same(walk(a), DIMENSIONLESS):
                    raise DimensionMismatch(
                        f"{name}: argument {a} of {e.func.__name__} is not dimensionless "
                        f"[{as_expr(walk(a))}]")
            return DIMENSIONLESS
        if isinstance(e, sp.Derivative):
            out = walk(e.expr)
            for var, count in e.variable_count:
                out = out / walk(var) ** count
            return out
        raise DimensionMismatch(f"{name}: cannot take the dimension of {e!r}")

    return walk(expr)


def require(name: str, expr, expected: Dimension, dims=None) -> None:
    """Raise :class:`DimensionMismatch` unless ``expr`` has dimension ``expected``."""
    found = dimension_of(expr, name, dims)
    if not same(found, expected):
        raise DimensionMismatch(
            f"{name}: has dimension {as_expr(found)}, expected {as_expr(expected)}: {expr}")


def check(id: str, section: str, name: str, expr, expected: Dimension, dims=None):
    """Check a derived formula's dimension; a ledger row of ours (raises on mismatch)."""
    require(name, expr, expected, dims)
    found = dimension_of(expr, name, dims)
    return identity(id, section, f"dimension of {name} is {as_expr(expected)}",
                    as_expr(found), as_expr(expected))


def paper_dimension_claim(id: str, section: str, statement: str, relation_lhs, relation_rhs,
                          *, expect: str = "matches", because: str = "", paper_text=None):
    """Compare the dimensions of both sides of a relation printed in the paper.

    ``relation_lhs`` may be a Dimension (what the quantity must be) or an expression.
    """
    lhs = relation_lhs if isinstance(relation_lhs, Dimension) else dimension_of(
        relation_lhs, id)
    rhs = relation_rhs if isinstance(relation_rhs, Dimension) else dimension_of(
        relation_rhs, id)
    return paper_claim(id, section, statement, as_expr(rhs), as_expr(lhs), expect=expect,
                       because=because, paper_text=paper_text)
