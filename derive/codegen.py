"""The one code generator: derivation records -> Numba modules and the claims ledger.

Code is built as text from SymPy expressions in a fixed order: explicit argument tuples,
canonical CSE over all outputs of a kernel at once, and a printer that emits numba-safe
float code (``math`` functions, float literals, small integer powers as products,
no SymPy at run time). Output depends only on the expressions, never on hash order.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, replace

import sympy as sp
from sympy.printing.precedence import precedence
from sympy.printing.pycode import PythonCodePrinter

from .record import Claim, Derivation, Kernel, Pack
from .unit_phases import combination, cos_sin, cycle_sincos_source, sincos_source, unit_phase_form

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

    sqrt_powers = False  # x**(k/2) as x**((k-1)/2) * sqrt(x) (CodegenConfig.sqrt_powers)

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
        if self.sqrt_powers and exp.is_Rational and exp.q == 2:
            whole = self._print(sp.Pow(base, (abs(exp.p) - 1) // 2, evaluate=False))
            body = f"({whole}*math.sqrt({self._print(base)}))"
            return body if exp > 0 else f"(1.0/{body})"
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


ARRAY_LOOPS = ("plain", "spans", "parallel")


@dataclass(frozen=True)
class CodegenConfig:
    """Every emission option, in one frozen record printed into each generated header."""

    cse: bool = True  # canonical common-subexpression elimination over all outputs
    cancellation_free: bool = True  # a - a cos x -> 2 a sin(x/2)**2 (see cancellation_free)
    fastmath: bool = False  # numba fastmath (reassociation: off, it breaks the forms above)
    # Fused multiply-adds only (fastmath={"contract"}): a*b + c rounded once, nothing
    # reassociated. Safe for the unit phases' reduction (fdlibm's split products of pi/2
    # are exact, fused or not); not for the cycle phases (Dekker's split needs its rounded
    # products).
    contract: bool = False
    error_model: str = "numpy"  # division by zero gives inf/nan, never an exception
    # Angles whose sin/cos of integer combinations are emitted as products of powers of the
    # unit phases e^{i angle}, from one sin and cos of each angle (see unit_phase_form).
    unit_phases: tuple[str, ...] = ()
    # Angles 2 pi a b of two arguments, as (name, a, b), e.g. a rotor's phase 2 pi f t: unit
    # phases too, their sincos taken of a b reduced in whole cycles (see cycle_sincos_source),
    # so they keep their accuracy for any t.
    cycle_phases: tuple[tuple[str, str, str], ...] = ()
    # x**(k/2) as an integer power times math.sqrt(x) (one pow call is ~15 ns; LLVM shares
    # the sqrt of a base among its powers), a few u from pow's result.
    sqrt_powers: bool = False
    # Array loops: "plain", one loop calling the scalar kernel; "spans", a loop LLVM
    # vectorizes (flat stores into a C-contiguous out, inlined bodies, branch-free sincos);
    # "parallel", spans of parallel_min/2 points on numba's threads from parallel_min points
    # (one span on the calling thread below).
    array_loops: str = "plain"
    parallel_min: int = 16384
    # Per-point arguments that must not be negative (a polar radius): the span loops count
    # the points where one is, and the array loop returns that count, so the caller refuses
    # them without a pass of its own over the inputs (NaN is not counted).
    nonnegative: tuple[str, ...] = ()

    def __post_init__(self):
        if self.fastmath and (self.unit_phases or self.cycle_phases):
            raise ValueError("fastmath reassociates the exact range reduction of the unit "
                             "phases' sincos: choose one")
        if self.contract and (self.fastmath or self.cycle_phases):
            raise ValueError("contract: fused multiply-adds break the cycle phases' exact "
                             "products (and fastmath contracts already)")
        if self.array_loops not in ARRAY_LOOPS:
            raise ValueError(f"array_loops must be one of {ARRAY_LOOPS}, got "
                             f"{self.array_loops!r}")

    def decorator(self, inline: bool = False, parallel: bool = False) -> str:
        flags = f'cache=True, error_model="{self.error_model}"'
        flags += ", fastmath=True" if self.fastmath else ""
        flags += ', fastmath={"contract"}' if self.contract else ""
        flags += ", parallel=True" if parallel else ""
        return f"@numba.njit({flags}{', inline=' + repr('always') if inline else ''})"


DEFAULT = CodegenConfig()


def config_for(derivation: Derivation) -> CodegenConfig:
    """The options a derivation's module is emitted with: the defaults and its own."""
    return replace(DEFAULT, **derivation.codegen)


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


def _cycles(kernel: Kernel, config: CodegenConfig) -> dict:
    """{angle symbol: (a, b)} of the config's cycle phases whose factors the kernel takes."""
    symbols = {str(s): s for s in kernel.symbols}
    cycles = {}
    for name, a, b in config.cycle_phases:
        if a in symbols and b in symbols:
            if name in symbols:
                raise ValueError(f"kernel {kernel.name}: cycle phase {name!r} is an argument")
            cycles[sp.Symbol(name, real=True)] = (symbols[a], symbols[b])
    return cycles


def _with_cycles(expr, cycles, angles):
    """sin/cos of integer combinations of the angles and 2 pi a b written over the cycle
    phases' symbols; other arguments are left as they are."""
    def swap(trig):
        arg = trig.args[0]
        for w, (a, b) in cycles.items():
            arg = arg.subs(a * b, w / (2 * sp.pi))
        return trig.func(arg) if combination(arg, angles) is not None else trig

    return expr.replace(lambda e: isinstance(e, (sp.sin, sp.cos)), swap)


def _phase_form(kernel: Kernel, config: CodegenConfig, groups):
    """(the kernel's expressions in unit-phase form, {cycle phase: (a, b)}), or None if no
    angle's trig is in them."""
    cycles = _cycles(kernel, config)
    angles = [s for s in kernel.symbols if str(s) in config.unit_phases] + list(cycles)
    if not angles:
        return None
    expressions = [e for group in groups for e in group]
    if cycles:
        expressions = [_with_cycles(e, cycles, angles) for e in expressions]
    form = unit_phase_form(expressions, angles)
    if not form.angles:
        return None
    free = set().union(*(e.free_symbols for e in form.expressions),
                       *(v.free_symbols for _, v in form.lines))
    if free & set(cycles):
        raise ValueError(f"kernel {kernel.name}: a cycle phase enters outside sin/cos")
    packed = kernel.into or any(isinstance(a, Pack) for a in kernel.args)
    if kernel.array and config.array_loops != "plain" and (packed or cycles):
        raise ValueError(f"kernel {kernel.name}: span loops of unit phases take plain "
                         "arguments and no cycle phases")
    return form, cycles


def _phase_arguments(kernel: Kernel, form, cycles) -> list[str]:
    """The phase body's arguments: the kernel's, each angle as its (cos, sin), the angle
    itself kept where it also enters outside trig functions; then the cycle phases' and the
    summed angles' (cos, sin)."""
    free = set().union(*(e.free_symbols for e in form.expressions),
                       *(v.free_symbols for _, v in form.lines))
    summed = {a for _, terms in form.sums for a, _ in terms}
    names = []
    for symbol in kernel.symbols:
        if symbol in form.angles:
            names += [str(symbol)] if symbol in free else []
            names += [str(x) for x in cos_sin(symbol)]
        elif symbol in summed:
            names += [str(symbol)] if symbol in free else []
        else:
            names.append(_identifier(symbol))
    extra = [*(w for w in cycles if w in form.angles), *(w for w, _ in form.sums)]
    return names + [str(x) for w in extra for x in cos_sin(w)]


def _terms(form, angle, index: str) -> list[str] | None:
    """A summed angle's two exact terms (k a, k a power of two) as printed; None if it is an
    angle of its own."""
    terms = dict(form.sums).get(angle)
    if terms is None:
        return None
    sign = {1: "", -1: "-"}
    return [f"{sign[k]}{a}{index}" if k in sign else f"{float(k)!r} * {a}{index}"
            for a, k in terms]


def _far(form, index: str) -> list[str]:
    """What must be within SINCOS_LIMIT for the branch-free sincos: each angle read, or a
    summed angle's rounded sum."""
    return [" + ".join(_terms(form, a, index) or [f"{a}{index}"]) for a in form.angles]


def _sincos_lines(form, cycles, indent: str, reduced: bool, index: str = "") -> list[str]:
    call = "_sincos_reduced" if reduced else "_sincos"
    lines = []
    for angle in form.angles:
        cos, sin = cos_sin(angle)
        terms = _terms(form, angle, index)
        if angle in cycles:
            a, b = cycles[angle]
            lines.append(f"{indent}{sin}, {cos} = _cycle_sincos({a}, {b})")
        elif terms:
            sums = "_sincos_sum_reduced" if reduced else "_sincos_sum"
            lines.append(f"{indent}{sin}, {cos} = {sums}({', '.join(terms)})")
        else:
            lines.append(f"{indent}{sin}, {cos} = {call}({angle}{index})")
    return lines


def kernel_source(kernel: Kernel, printer: NumbaPrinter, config: CodegenConfig = DEFAULT):
    """(source of the scalar kernel and of its array loop if ``kernel.array``, (whether it
    calls the unit phases' sincos, the cycle phases', the sincos of a sum))."""
    for symbol in kernel.symbols:
        _identifier(symbol)
    args = _signature(kernel)
    temporaries = sp.numbered_symbols(_CSE_PREFIX)  # one numbering across stages and outputs
    groups = [[value for _, value in group] for group in kernel.stages] + [list(kernel.outputs)]
    if config.cancellation_free:
        groups = [[cancellation_free(e) for e in group] for group in groups]
    form, cycles = _phase_form(kernel, config, groups) or (None, {})
    if form is not None:
        flat = iter(form.expressions)
        groups = [[next(flat) for _ in group] for group in groups]

    def reduce(expressions):
        if not config.cse:
            return [], list(expressions)
        return sp.cse(expressions, symbols=temporaries, order="canonical")

    staged = list(form.lines) if form is not None else []
    for group, values in zip(kernel.stages, groups):
        replacements, reduced = reduce(values)
        staged += replacements
        staged += [(_identifier(symbol), value) for (symbol, _), value in zip(group, reduced)]
    replacements, reduced = reduce(groups[-1])
    replacements = staged + replacements
    ops = sum(sp.count_ops(value) for _, value in replacements) + sum(
        sp.count_ops(e) for e in reduced)
    spans = kernel.array and config.array_loops != "plain"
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
    body = [f"    {sym} = {printer.doprint(value)}" for sym, value in replacements]
    body.append(f"    return {result}")
    packed = kernel.into or any(isinstance(a, Pack) for a in kernel.args)
    if form is not None and not packed:
        # The body takes the phases; the kernel computes them (one sincos per angle).
        phased = _phase_arguments(kernel, form, cycles)
        angles = ", ".join(str(a) for a in form.angles)
        lines = [config.decorator(inline=True), f"def _{kernel.name}_phases({', '.join(phased)}):",
                 f'    """{kernel.name} of the unit phases e^(i angle) of {angles}."""']
        lines += body + ["", "", decorator, f"def {kernel.name}({', '.join(args)}):",
                         f'    """{doc}"""']
        lines += _sincos_lines(form, cycles, "    ", reduced=False)
        lines.append(f"    return _{kernel.name}_phases({', '.join(phased)})")
    elif not packed:
        lines = [config.decorator(inline=spans), f"def {kernel.name}({', '.join(args)}):",
                 f'    """{doc}"""'] + body
    else:
        # The body takes scalars; the packed/into entry point unpacks and is inlined at its
        # call site (a call passing arrays costs reference counting on every evaluation).
        # With unit phases the body starts with one sincos per angle.
        scalar_body = f"_{kernel.name}_scalars"
        lines = [decorator, f"def {scalar_body}({', '.join(scalars)}):",
                 f'    """{kernel.name} on scalar arguments."""']
        lines += _sincos_lines(form, cycles, "    ", reduced=False) if form else []
        lines += body
        lines += ["", "", config.decorator(inline=True),
                  f"def {kernel.name}({', '.join(args)}):", f'    """{doc}"""']
        for pack in (a for a in kernel.args if isinstance(a, Pack)):
            lines += [f"    {_identifier(s)} = {pack.name}[{i}]"
                      for i, s in enumerate(pack.symbols)]
        call = f"{scalar_body}({', '.join(scalars)})"
        if kernel.into and len(values) > 1:
            outs = ", ".join(f"{kernel.into}[{k}]" for k in range(len(values)))
            lines.append(f"    {outs} = {call}")
        elif kernel.into:
            lines.append(f"    {kernel.into}[0] = {call}")
        else:
            lines.append(f"    return {call}")
    if spans:
        lines += ["", ""] + _span_loops(kernel, args, len(values), config, form)
    elif kernel.array:
        lines += ["", ""] + _array_loop(kernel, args, len(values), decorator,
                                        [a for a in config.nonnegative
                                         if a in _per_point(kernel, args)])
    cycled = form is not None and any(w in form.angles for w in cycles)
    return "\n".join(lines), (form is not None, cycled, bool(form is not None and form.sums))


def _per_point(kernel: Kernel, args: list[str]) -> list[str]:
    """The array loop's per-point arguments (not packs, not shared)."""
    return [name for a, name in zip(kernel.args, args)
            if not isinstance(a, Pack) and a not in kernel.shared]


def _indexed(kernel: Kernel, args: list[str], names=None) -> str:
    """The call arguments at point i: per-point ones indexed, packs and shared ones whole."""
    points = set(_per_point(kernel, args))
    return ", ".join(name + "[i]" if name in points else name for name in (names or args))


def _loop_doc(kernel: Kernel, args: list[str], width: int) -> str:
    points = _per_point(kernel, args)
    shape = f"(n, {width})" if width > 1 else "(n,)"
    shared = [str(s) for s in kernel.shared]
    once = f"; {', '.join(shared)}: one value for all points" if shared else ""
    return f"{kernel.name} over 1-D arrays ({', '.join(points)}) of equal length n{once}; " \
           f"out has shape {shape}"


def _array_loop(kernel: Kernel, args: list[str], width: int, decorator: str,
                negative: list[str]) -> list[str]:
    """The kernel over 1-D arrays of its scalar arguments; packs are shared by all points.
    With ``negative`` (CodegenConfig.nonnegative) it returns the count of points where one
    of those is < 0."""
    points = _per_point(kernel, args)
    if kernel.shared:
        doc = _loop_doc(kernel, args, width) + "."
    else:
        doc = (f"{kernel.name} over 1-D arrays of equal length n; out has shape "
               f"{'(n, ' + str(width) + ')' if width > 1 else '(n,)'}.")
    doc += (f" Returns the count of points with {' or '.join(negative)} < 0 (computed, to be "
            "refused by the caller)." if negative else "")
    lines = [decorator, f"def {kernel.name}_array({', '.join(args)}, out):", f'    """{doc}"""']
    lines += ["    negative = 0"] if negative else []
    lines.append(f"    for i in range({points[0]}.shape[0]):")
    lines += _store(f"{kernel.name}({_indexed(kernel, args)})", width, " " * 8)
    if negative:
        lines += ["        negative += " + " | ".join(f"({a}[i] < 0.0)" for a in negative),
                  "    return negative"]
    return lines


def _store(call: str, width: int, indent: str) -> list[str]:
    """Lines writing the kernel's outputs at point i into out, shape (n, width) or (n,)."""
    if width == 1:
        return [f"{indent}out[i] = {call}"]
    return [f"{indent}v = {call}"] + [f"{indent}out[i, {k}] = v[{k}]" for k in range(width)]


def _span_loops(kernel: Kernel, args: list[str], width: int, config: CodegenConfig,
                form) -> list[str]:
    """A vectorizable span loop and the array loop that runs it (on threads if parallel).

    The span writes through a flat view of the C-contiguous out (a constant stride LLVM
    vectorizes, where out[i, k] is a run-time stride) and calls only inlined, branch-free
    code; with unit phases it counts the points whose angles are beyond the branch-free
    sincos, and the array loop recomputes those through the scalar kernel.
    """
    points = _per_point(kernel, args)
    span = f"_{kernel.name}_span"
    far = "(not abs({0}) <= SINCOS_LIMIT)"
    negative = [a for a in config.nonnegative if a in points]
    # what a span counts: far points (with unit phases), negative ones (nonnegative)
    counts = (["far"] if form else []) + (["negative"] if negative else [])
    doc = f"{kernel.name} at each point of a span, a loop LLVM vectorizes"
    doc += (f"; returns the count{'s' if len(counts) > 1 else ''} of points "
            + " and ".join((["with an angle beyond SINCOS_LIMIT"] if form else [])
                           + ([f"with {' or '.join(negative)} < 0"] if negative else []))
            + "." if counts else ".")
    lines = [config.decorator(), f"def {span}({', '.join(args)}, out):", f'    """{doc}"""']
    lines += ["    flat = out.reshape(-1)"] if width > 1 else []
    lines += [f"    {c} = 0" for c in counts]
    lines.append(f"    for i in range({points[0]}.shape[0]):")
    if form:
        lines += _sincos_lines(form, {}, "        ", reduced=True, index="[i]")
        call = (f"_{kernel.name}_phases("
                f"{_indexed(kernel, args, _phase_arguments(kernel, form, {}))})")
    else:
        call = f"{kernel.name}({_indexed(kernel, args)})"
    if width > 1:
        lines.append(f"        v = {call}")
        lines += [f"        flat[{width} * i{f' + {k}' if k else ''}] = v[{k}]"
                  for k in range(width)]
    else:
        lines.append(f"        out[i] = {call}")
    if form:
        lines.append("        far += " + " | ".join(far.format(a) for a in _far(form, "[i]")))
    if negative:
        lines.append("        negative += " + " | ".join(f"({a}[i] < 0.0)" for a in negative))
    if counts:
        lines.append(f"    return {', '.join(counts)}")
    parallel = config.array_loops == "parallel"
    doc = _loop_doc(kernel, args, width) + ", C-contiguous."
    doc += (" From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's "
            "threads." if parallel else "")
    doc += (" Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar "
            "kernel." if form else "")
    doc += (f" Returns the count of points with {' or '.join(negative)} < 0 (computed, to be "
            "refused by the caller)." if negative else "")
    lines += ["", "", config.decorator(parallel=parallel),
              f"def {kernel.name}_array({', '.join(args)}, out):", f'    """{doc}"""',
              f"    n = {points[0]}.shape[0]"]
    run = f"{span}({', '.join(args)}, out)"
    sliced = ", ".join(name + "[lo:hi]" if name in points else name for name in args)
    assign = f"{', '.join(counts)} = " if counts else ""
    if parallel:
        lines += ["    if n < PARALLEL_MIN:", f"        {assign}{run}", "    else:"]
        lines += [f"        {c} = 0" for c in counts]
        lines += ["        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):",
                  "            lo = k * PARALLEL_SPAN",
                  "            hi = min(n, lo + PARALLEL_SPAN)"]
        if len(counts) > 1:  # prange reduces scalars: unpack, then add
            parts = ", ".join(f"{c}_k" for c in counts)
            lines += [f"            {parts} = {span}({sliced}, out[lo:hi])"]
            lines += [f"            {c} += {c}_k" for c in counts]
        else:
            lines.append(f"            {counts[0] + ' += ' if counts else ''}"
                         f"{span}({sliced}, out[lo:hi])")
    else:
        lines.append(f"    {assign}{run}")
    if form:
        inside = " and ".join(f"abs({a}) <= SINCOS_LIMIT" for a in _far(form, "[i]"))
        lines += ["    if far:", "        for i in range(n):", f"            if not ({inside}):"]
        lines += _store(f"{kernel.name}({_indexed(kernel, args)})", width, " " * 16)
    if negative:
        lines.append("    return negative")
    return lines


def source_hash(*texts: str) -> str:
    digest = hashlib.sha256()
    for text in texts:
        digest.update(text.encode())
    return digest.hexdigest()[:16]


def module_source(derivation: Derivation, origin: str, sources: dict[str, str],
                  config: CodegenConfig | None = None) -> str:
    """One generated module: header, imports, pack constants, kernels in the record's order.

    ``sources``: {path: text} of everything the derivation's output depends on (its derive/
    modules, transitively, and the generator); their hash goes into the header. ``config``:
    the derivation's own (:func:`config_for`) unless given.
    """
    config = config or config_for(derivation)
    printer = NumbaPrinter({"fully_qualified_modules": True, "standard": "python3"})
    printer.sqrt_powers = config.sqrt_powers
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
    emitted = [kernel_source(k, printer, config) for k in derivation.kernels]
    body = [text for text, _ in emitted]
    if config.array_loops == "parallel" and any(k.array for k in derivation.kernels):
        constants += [f"PARALLEL_MIN = {config.parallel_min}",
                      f"PARALLEL_SPAN = {max(1, config.parallel_min // 2)}  # points per task"]
    if any(cycles for _, (_, cycles, _) in emitted):
        body.insert(0, cycle_sincos_source(config.decorator(inline=True)))
        header.append("import numpy")  # the cycle table: a constant array to Numba
    if any(phases for _, (phases, _, _) in emitted):
        sums = any(summed for _, (_, _, summed) in emitted)
        body.insert(0, sincos_source(config.decorator(), config.decorator(inline=True), sums))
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
