"""What a derivation returns: named expressions, kernels to emit, and checked claims.

A derivation is a function of SymPy symbols returning a :class:`Derivation`. Claims come
in two kinds:

* :func:`identity`: a statement of ours (e.g. "the metric does not depend on theta"). If it
  fails, the derivation is wrong and :class:`IdentityFailed` stops the run, naming it.
* :func:`paper_claim`: a formula printed in the paper compared with the derived one. The
  author of the derivation states the verdict they expect and, for ``differs``, the factor
  or convention that explains it. If SymPy's comparison contradicts the stated verdict the
  run stops: the ledger never carries a verdict nobody checked.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp


class IdentityFailed(AssertionError):
    """One of our own identities does not hold: the derivation is wrong."""


class VerdictChanged(AssertionError):
    """A paper claim's computed verdict contradicts the one the derivation states."""


@dataclass(frozen=True)
class Pack:
    """Kernel arguments passed as one float64 array: ``name[i]`` is ``symbols[i]``.

    For a parameter vector (e.g. the drive's frequency and placement): the kernel unpacks it
    once, so its callers pass one array instead of a long argument list.
    """

    name: str
    symbols: tuple[sp.Symbol, ...]


@dataclass(frozen=True)
class Kernel:
    """A function to emit: explicit argument order, one scalar expression per output.

    ``args`` are symbols or :class:`Pack` s, in the emitted order. ``stages`` are named
    intermediates, groups of ``(symbol, expression)`` emitted in order before the outputs
    (each group CSE'd on its own): a chain rule written as a sequence of small steps, so
    that derivatives of a composite never have to be expanded. ``into`` names an output
    array argument the kernel fills instead of returning a tuple (a system's right-hand
    side). ``array``: also emit ``<name>_array``, the kernel over 1-D arrays of its scalar
    arguments (only where something uses it). ``shared``: arguments the array loop takes
    as one value for all points, as it takes packs (e.g. a surface's scale c and R).
    """

    name: str
    args: tuple
    outputs: tuple[sp.Expr, ...]
    doc: str
    output_names: tuple[str, ...] = ()
    stages: tuple[tuple[tuple[sp.Symbol, sp.Expr], ...], ...] = ()
    into: str = ""
    array: bool = False
    shared: tuple[sp.Symbol, ...] = ()

    @property
    def symbols(self) -> tuple[sp.Symbol, ...]:
        """Every scalar argument, packed ones included, in order."""
        out = []
        for a in self.args:
            out += list(a.symbols) if isinstance(a, Pack) else [a]
        return tuple(out)

    def __post_init__(self):
        names = [a.name if isinstance(a, Pack) else str(a) for a in self.args]
        names += [str(s) for a in self.args if isinstance(a, Pack) for s in a.symbols]
        names += [self.into] if self.into else []
        repeated = sorted({n for n in names if names.count(n) > 1})
        if repeated:
            raise ValueError(f"kernel {self.name}: duplicate arguments: {', '.join(repeated)}")
        if self.into and self.array:
            raise ValueError(f"kernel {self.name}: an `into` kernel has no array loop")
        if self.shared and (not self.array or not set(self.shared) <= set(self.args)):
            raise ValueError(f"kernel {self.name}: shared arguments need an array loop and "
                             "must be plain arguments")
        known = set(self.symbols)
        for group in self.stages:
            for symbol, value in group:
                missing = sp.sympify(value).free_symbols - known
                if missing:
                    names = ", ".join(sorted(map(str, missing)))
                    raise ValueError(f"kernel {self.name}: stage {symbol} uses symbols not yet "
                                     f"defined: {names}")
            known |= {symbol for symbol, _ in group}
        free = set().union(*(sp.sympify(e).free_symbols for e in self.outputs))
        missing = free - known
        if missing:
            names = ", ".join(sorted(map(str, missing)))
            raise ValueError(f"kernel {self.name}: outputs use symbols not in args: {names}")
        if self.output_names and len(self.output_names) != len(self.outputs):
            raise ValueError(f"kernel {self.name}: output_names does not match outputs")


@dataclass(frozen=True)
class Claim:
    """One ledger row."""

    id: str
    section: str
    statement: str
    paper: str
    derived: str
    verdict: str  # "matches", "differs", or "ours" (an identity of our own that holds)
    note: str = ""


@dataclass
class Derivation:
    """The record of one derivation module."""

    name: str
    title: str
    codegen: dict = field(default_factory=dict)  # the module's CodegenConfig fields, if not default
    expressions: dict[str, sp.Expr] = field(default_factory=dict)
    kernels: list[Kernel] = field(default_factory=list)
    claims: list[Claim] = field(default_factory=list)


def is_zero(expr) -> bool:
    """Exact zero test for the trigonometric-polynomial-rational expressions used here.

    Rewrites trig functions as exponentials, so that an identity between trig
    polynomials becomes one between Laurent polynomials, which ``cancel`` decides.
    """
    expr = sp.sympify(expr)
    if expr == 0:
        return True
    candidate = sp.cancel(sp.expand(sp.sympify(expr).rewrite(sp.exp)))
    if candidate == 0:
        return True
    return sp.simplify(candidate) == 0


def _equal(a, b) -> bool:
    a, b = sp.Matrix([a]) if not isinstance(a, sp.MatrixBase) else a, (
        sp.Matrix([b]) if not isinstance(b, sp.MatrixBase) else b
    )
    if a.shape != b.shape:
        return False
    return all(is_zero(x - y) for x, y in zip(a, b))


def _show(expr) -> str:
    """One-line text of an expression; a column vector as (a, b, c), a matrix as rows."""
    if isinstance(expr, str):
        return expr
    if isinstance(expr, sp.MatrixBase):
        rows = [", ".join(_show(e) for e in expr.row(i)) for i in range(expr.rows)]
        if expr.cols == 1:
            return "(" + ", ".join(rows) + ")"
        return "[" + "; ".join(rows) + "]"
    return sp.sstr(expr, order="lex")


def identity(id: str, section: str, statement: str, lhs, rhs, *, note: str = "") -> Claim:
    """An identity of ours; raises :class:`IdentityFailed` when it does not hold."""
    if not _equal(lhs, rhs):
        raise IdentityFailed(f"identity {id!r} fails: {statement}\n  lhs = {lhs}\n  rhs = {rhs}")
    return Claim(id, section, statement, "", _show(rhs), "ours", note)


def paper_claim(
    id: str,
    section: str,
    statement: str,
    paper,
    derived,
    *,
    expect: str = "matches",
    because: str = "",
    paper_text: str | None = None,
) -> Claim:
    """Compare a formula printed in the paper with the derived one.

    ``expect`` is the verdict the author states ("matches" or "differs"); ``because`` is
    required for "differs" and names the factor or convention that explains it.
    """
    if expect not in ("matches", "differs"):
        raise ValueError(f"claim {id!r}: expect must be 'matches' or 'differs'")
    if expect == "differs" and not because:
        raise ValueError(f"claim {id!r}: a 'differs' verdict needs its explanation")
    found = "matches" if _equal(paper, derived) else "differs"
    if found != expect:
        raise VerdictChanged(
            f"claim {id!r}: stated verdict {expect!r} but SymPy finds {found!r}\n"
            f"  paper   = {paper}\n  derived = {derived}"
        )
    return Claim(
        id, section, statement, paper_text or _show(paper), _show(derived), found, because
    )
