"""The one code generator: derivation records -> Numba modules and the claims ledger.

Code is built as text from SymPy expressions in a fixed order: explicit argument tuples,
canonical CSE over all outputs of a kernel at once, and a printer that emits numba-safe
float code (``math`` functions, float literals, small integer powers as products,
no SymPy at run time). Output depends only on the expressions, never on hash order.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass

import sympy as sp
from sympy.printing.precedence import precedence
from sympy.printing.pycode import PythonCodePrinter

from .record import Claim, Derivation, Kernel, Pack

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


@dataclass(frozen=True)
class CodegenConfig:
    """Every emission option, in one frozen record printed into each generated header."""

    cse: bool = True  # canonical common-subexpression elimination over all outputs
    cancellation_free: bool = True  # a - a cos x -> 2 a sin(x/2)**2 (see cancellation_free)
    fastmath: bool = False  # numba fastmath (reassociation: off, it breaks the forms above)
    error_model: str = "numpy"  # division by zero gives inf/nan, never an exception

    def decorator(self, inline: bool = False) -> str:
        flags = f'cache=True, error_model="{self.error_model}"'
        flags += ", fastmath=True" if self.fastmath else ""
        return f"@numba.njit({flags}{', inline=' + repr('always') if inline else ''})"


DEFAULT = CodegenConfig()


def _identifier(symbol) -> str:
    name = str(symbol)
    if not name.isidentifier() or re.fullmatch(rf"{_CSE_PREFIX}\d+", name):
        raise ValueError(f"argument name {name!r} cannot be a generated identifier")
    return name


def _signature(kernel: Kernel) -> list[str]:
    names = [_identifier(a.name if isinstance(a, Pack) else a) for a in kernel.args]
    return names + ([_identifier(kernel.into)] if kernel.into else [])


def pack_constant(kernel: Kernel, pack: Pack) -> str:
    """The module constant naming a pack's entries, e.g. DIPOLE_TORQUE_P."""
    return f"{kernel.name}_{pack.name}".upper()


def kernel_source(kernel: Kernel, printer: NumbaPrinter, config: CodegenConfig = DEFAULT) -> str:
    """Source of the scalar kernel (and its 1-D array loop if ``kernel.array``)."""
    for symbol in kernel.symbols:
        _identifier(symbol)
    args = _signature(kernel)
    temporaries = sp.numbered_symbols(_CSE_PREFIX)  # one numbering across stages and outputs

    def reduce(expressions):
        if config.cancellation_free:
            expressions = [cancellation_free(e) for e in expressions]
        if not config.cse:
            return [], list(expressions)
        return sp.cse(expressions, symbols=temporaries, order="canonical")

    staged = []
    for group in kernel.stages:
        replacements, reduced = reduce([value for _, value in group])
        staged += replacements
        staged += [(_identifier(symbol), value) for (symbol, _), value in zip(group, reduced)]
    replacements, reduced = reduce(kernel.outputs)
    replacements = staged + replacements
    ops = sum(sp.count_ops(value) for _, value in replacements) + sum(
        sp.count_ops(e) for e in reduced)
    decorator = config.decorator()
    names = ", ".join(kernel.output_names) if kernel.output_names else ""
    if kernel.into:
        returns = f"Writes ({names}) into {kernel.into}." if names else ""
    else:
        returns = f"Returns ({names})." if len(kernel.outputs) > 1 and names else ""
    doc = " ".join(part for part in (kernel.doc, returns, f"{ops} operations.") if part)
    values = [printer.doprint(e) for e in reduced]
    result = f"({', '.join(values)},)" if len(values) > 1 else values[0]
    scalars = [_identifier(s) for s in kernel.symbols]
    if not (kernel.into or any(isinstance(a, Pack) for a in kernel.args)):
        lines = [decorator, f"def {kernel.name}({', '.join(args)}):", f'    """{doc}"""']
        lines += [f"    {sym} = {printer.doprint(value)}" for sym, value in replacements]
        lines.append(f"    return {result}")
    else:
        # The body takes scalars; the packed/into entry point unpacks and is inlined at its
        # call site (a call passing arrays costs reference counting on every evaluation).
        body = f"_{kernel.name}_scalars"
        lines = [decorator, f"def {body}({', '.join(scalars)}):",
                 f'    """{kernel.name} on scalar arguments."""']
        lines += [f"    {sym} = {printer.doprint(value)}" for sym, value in replacements]
        lines += [f"    return {result}", "", "", config.decorator(inline=True),
                  f"def {kernel.name}({', '.join(args)}):", f'    """{doc}"""']
        for pack in (a for a in kernel.args if isinstance(a, Pack)):
            lines += [f"    {_identifier(s)} = {pack.name}[{i}]"
                      for i, s in enumerate(pack.symbols)]
        call = f"{body}({', '.join(scalars)})"
        if kernel.into and len(values) > 1:
            outs = ", ".join(f"{kernel.into}[{k}]" for k in range(len(values)))
            lines.append(f"    {outs} = {call}")
        elif kernel.into:
            lines.append(f"    {kernel.into}[0] = {call}")
        else:
            lines.append(f"    return {call}")
    if kernel.array:
        lines += ["", ""] + _array_loop(kernel, args, len(values), decorator)
    return "\n".join(lines)


def _array_loop(kernel: Kernel, args: list[str], width: int, decorator: str) -> list[str]:
    """The kernel over 1-D arrays of its scalar arguments; packs are shared by all points."""
    scalars = [name for a, name in zip(kernel.args, args) if not isinstance(a, Pack)]
    shape = f"(n, {width})" if width > 1 else "(n,)"
    lines = [decorator, f"def {kernel.name}_array({', '.join(args)}, out):",
             f'    """{kernel.name} over 1-D arrays of equal length n; out has shape {shape}."""',
             f"    for i in range({scalars[0]}.shape[0]):"]
    call = ", ".join(name + "[i]" if not isinstance(a, Pack) else name
                     for a, name in zip(kernel.args, args))
    call = f"{kernel.name}({call})"
    if width > 1:
        lines.append(f"        v = {call}")
        lines += [f"        out[i, {k}] = v[{k}]" for k in range(width)]
    else:
        lines.append(f"        out[i] = {call}")
    return lines


def source_hash(*texts: str) -> str:
    digest = hashlib.sha256()
    for text in texts:
        digest.update(text.encode())
    return digest.hexdigest()[:16]


def module_source(derivation: Derivation, origin: str, sources: dict[str, str],
                  config: CodegenConfig = DEFAULT) -> str:
    """One generated module: header, imports, pack constants, kernels in the record's order.

    ``sources``: {path: text} of everything the derivation's output depends on (its derive/
    modules, transitively, and the generator); their hash goes into the header.
    """
    printer = NumbaPrinter({"fully_qualified_modules": True, "standard": "python3"})
    header = [
        f'"""{derivation.title}.',
        "",
        "GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.",
        f"Derivation: {origin}",
        f"Sources sha256: {source_hash(*(sources[k] for k in sorted(sources)))} "
        f"({', '.join(sorted(sources))})",
        f"SymPy {sp.__version__}; {config}",
        '"""',
        "",
        "import math",
        "",
        "import numba",
    ]
    constants = [f"{pack_constant(k, a)} = {tuple(str(s) for s in a.symbols)!r}"
                 for k in derivation.kernels for a in k.args if isinstance(a, Pack)]
    constants += [f"{k.name.upper()}_SIZE = {len(k.outputs)}" for k in derivation.kernels
                  if k.into]
    body = [kernel_source(k, printer, config) for k in derivation.kernels]
    head = "\n".join(header)
    if constants:
        head += "\n\n" + "\n".join(constants)
    return head + "\n\n\n" + "\n\n\n".join(body) + "\n"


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
