"""The one code generator: derivation records -> Numba modules and the claims ledger.

Code is built as text from SymPy expressions in a fixed order: explicit argument tuples,
canonical CSE over all outputs of a kernel at once, and a printer that emits numba-safe
float code (``math`` functions, float literals, small integer powers as products,
no SymPy at run time). Output depends only on the expressions, never on hash order.
"""

from __future__ import annotations

import hashlib
import re

import sympy as sp
from sympy.printing.precedence import precedence
from sympy.printing.pycode import PythonCodePrinter

from .record import Claim, Derivation, Kernel

GENERATOR_VERSION = "2"
_CSE_PREFIX = "t"


def cancellation_free(expr):
    """Rewrite ``a - a cos x`` as ``2 a sin(x/2)**2`` and ``a + a cos x`` as ``2 a cos(x/2)**2``.

    Both forms lose all relative accuracy where the difference is small (x near 0, resp. pi);
    the half-angle forms keep it.
    """

    def rewrite(add):
        terms = list(add.args)
        if not any(t.func is sp.cos or (t.is_Mul and any(f.func is sp.cos for f in t.args))
                   for t in terms):  # no term with a factor cos(x): nothing to rewrite
            return add
        for i, term in enumerate(terms):
            coeff, factor = term.as_independent(sp.cos, as_Add=False)
            if not isinstance(factor, sp.cos):
                continue
            half = factor.args[0] / 2
            for j, other in enumerate(terms):
                if j == i:
                    continue
                if other == -coeff:
                    repl = 2 * other * sp.sin(half) ** 2
                elif other == coeff:
                    repl = 2 * other * sp.cos(half) ** 2
                else:
                    continue
                rest = [t for k, t in enumerate(terms) if k not in (i, j)]
                return sp.Add(repl, *rest)
        return add

    previous = None
    expr = sp.sympify(expr)
    if not expr.has(sp.cos):
        return expr
    while previous != expr:
        previous, expr = expr, expr.replace(lambda e: e.is_Add, rewrite)
    return expr


class NumbaPrinter(PythonCodePrinter):
    """Python printer for ``@numba.njit`` float code."""

    def _print_Integer(self, expr):
        return repr(float(expr))

    def _print_Rational(self, expr):
        return repr(float(expr))

    def _print_Float(self, expr):
        return repr(float(expr))

    def _print_ImaginaryUnit(self, expr):
        raise ValueError("complex value in a real kernel")

    def _print_Pow(self, expr, rational=False):
        base, exp = expr.args
        prec = precedence(expr)
        if exp == sp.S.Half:
            return f"math.sqrt({self._print(base)})"
        if exp == -sp.S.Half:
            return f"(1.0/math.sqrt({self._print(base)}))"
        if exp.is_Integer:
            n = int(exp)
            b = self.parenthesize(base, prec, strict=True)
            if n == 0:
                return "1.0"
            if abs(n) == 1:
                body = b
            elif abs(n) <= 4:
                body = "(" + "*".join([b] * abs(n)) + ")"
            else:
                body = f"{b}**{abs(n)}"
            return body if n > 0 else f"(1.0/{body})"
        if not exp.is_number:  # symbolic exponent, e.g. the Weierstrass order n
            return f"{self.parenthesize(base, prec, strict=True)}**({self._print(exp)})"
        return f"{self.parenthesize(base, prec, strict=True)}**{self._print(sp.Float(exp))}"


def _identifier(symbol) -> str:
    name = str(symbol)
    if not name.isidentifier() or re.fullmatch(rf"{_CSE_PREFIX}\d+", name):
        raise ValueError(f"argument name {name!r} cannot be a generated identifier")
    return name


def kernel_source(kernel: Kernel, printer: NumbaPrinter, *, cse: bool = True,
                  fastmath: bool = False) -> str:
    """Source of the scalar kernel and its 1-D array loop."""
    args = [_identifier(a) for a in kernel.args]
    temporaries = sp.numbered_symbols(_CSE_PREFIX)  # one numbering across stages and outputs

    def reduce(expressions):
        expressions = [cancellation_free(e) for e in expressions]
        if not cse:
            return [], expressions
        return sp.cse(expressions, symbols=temporaries, order="canonical")

    staged = []
    for group in kernel.stages:
        replacements, reduced = reduce([value for _, value in group])
        staged += replacements
        staged += [(_identifier(symbol), value) for (symbol, _), value in zip(group, reduced)]
    replacements, reduced = reduce(kernel.outputs)
    replacements = staged + replacements
    # error_model="numpy": a division by zero gives inf/nan, never an exception from compiled
    # code (the integrators report non-finite states as a status).
    flags = 'cache=True, error_model="numpy"' + (", fastmath=True" if fastmath else "")
    decorator = f"@numba.njit({flags})"
    names = ", ".join(kernel.output_names) if kernel.output_names else ""
    returns = f"Returns ({names})." if len(kernel.outputs) > 1 and names else ""
    lines = [decorator, f"def {kernel.name}({', '.join(args)}):",
             f'    """{kernel.doc}{" " + returns if returns else ""}"""']
    for sym, value in replacements:
        lines.append(f"    {sym} = {printer.doprint(value)}")
    values = [printer.doprint(e) for e in reduced]
    lines.append(f"    return ({', '.join(values)},)" if len(values) > 1 else f"    return {values[0]}")
    lines += ["", "", decorator, f"def {kernel.name}_array({', '.join(args)}, out):"]
    shape = f"(n, {len(values)})" if len(values) > 1 else "(n,)"
    lines.append(f'    """{kernel.name} over 1-D arrays of equal length n; out has shape {shape}."""')
    lines.append(f"    for i in range({args[0]}.shape[0]):")
    call = f"{kernel.name}({', '.join(a + '[i]' for a in args)})"
    if len(values) > 1:
        lines.append(f"        v = {call}")
        lines += [f"        out[i, {k}] = v[{k}]" for k in range(len(values))]
    else:
        lines.append(f"        out[i] = {call}")
    return "\n".join(lines)


def source_hash(*texts: str) -> str:
    digest = hashlib.sha256()
    for text in texts:
        digest.update(text.encode())
    return digest.hexdigest()[:16]


def module_source(derivation: Derivation, origin: str, derivation_hash: str, **options) -> str:
    """One generated module: header, imports, kernels in the record's order."""
    printer = NumbaPrinter({"fully_qualified_modules": True, "standard": "python3"})
    header = [
        f'"""{derivation.title}.',
        "",
        "GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.",
        f"Derivation: {origin}",
        f"Derivation source sha256: {derivation_hash}",
        f"SymPy {sp.__version__}, generator {GENERATOR_VERSION}",
        '"""',
        "",
        "import math",
        "",
        "import numba",
    ]
    body = [kernel_source(k, printer, **options) for k in derivation.kernels]
    return "\n".join(header) + "\n\n\n" + "\n\n\n".join(body) + "\n"


def _cell(text: str) -> str:
    return str(text).replace("|", "\\|").replace("\n", " ")


def ledger_source(claims: list[Claim]) -> str:
    """The claims ledger: every paper claim with its verdict, then our identities."""
    paper = [c for c in claims if c.verdict != "ours"]
    ours = [c for c in claims if c.verdict == "ours"]
    counts = {v: sum(c.verdict == v for c in paper) for v in ("matches", "differs")}
    lines = [
        "# Claims ledger",
        "",
        "GENERATED by `enneper-sym regenerate` from the derivations in `derive/`: do not edit.",
        "",
        f"Paper claims: {len(paper)} ({counts['matches']} match, {counts['differs']} differ). "
        f"Identities of our own, all proven: {len(ours)}.",
        "",
        "## Paper claims",
        "",
        "| id | claim | paper | derived | verdict | why |",
        "|---|---|---|---|---|---|",
    ]
    lines += [
        f"| {c.id} | {_cell(c.statement)} | {_cell(c.paper)} | {_cell(c.derived)} | "
        f"**{c.verdict}** | {_cell(c.note)} |"
        for c in paper
    ]
    lines += ["", "## Identities of our own (proven symbolically)", "",
              "| id | statement |", "|---|---|"]
    lines += [f"| {c.id} | {_cell(c.statement)} |" for c in ours]
    return "\n".join(lines) + "\n"
