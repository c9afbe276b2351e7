"""Unit-phase emission: sin/cos of integer angle combinations from one sincos per angle.

The derivations hold the angles as unit phases ``p = e^{i phi}``, ``q = e^{i theta}`` and
print their results as ``cos``/``sin`` of integer combinations (``cos(3 phi + 2 theta)``).
:func:`unit_phase_form` turns those back into products of powers of the phases: each
angle's ``(cos, sin)`` enters once, ``p^k = p^(k-1) p`` and ``p^a q^b`` are complex
multiplications written out in real arithmetic. A kernel then costs one sincos per angle
instead of one per combination, and no argument ``3 phi + 2 theta`` is ever rounded.

Accuracy. ``|p| = 1``; a complex product in floating point has a normwise relative error of
at most ``sqrt(5) u`` (Brent, Percival, Zimmermann 2007; ``u = 2^-53``) and the phases enter
with ``|p_computed - p| <= sqrt(2) u``, so ``p^a q^b`` is within about
``((|a| + |b|) sqrt(2) + (|a| + |b| - 1) sqrt(5)) u`` of the exact value in absolute terms:
for the third powers here at most ``16 u``, independent of the angles' size (a libm call on
a rounded ``3 phi + 2 theta`` of size 25 is already ``8 u`` off). Near ``theta = m pi``,
``Im q^k = Im q^(k-1) cos + Re q^(k-1) sin`` adds terms of one sign, so ``sin k theta``
keeps its relative accuracy there (k ulp).

The sincos. This machine's Numba has no vector math library (no SVML), so a ``math.sin``
call stops LLVM from vectorizing a loop. :data:`SINCOS` is a branch-free ``sin``/``cos``
that LLVM vectorizes: fdlibm's Cody-Waite reduction by pi/2 (its constants, 118 bits of
pi/2, and a third round of 151 bits selected near multiples of pi/2, where the second
round's subtraction was exact), then fdlibm's ``__kernel_sin``/``__kernel_cos`` (FreeBSD's
forms, < 1 ulp on ``[-pi/4, pi/4]`` with the reduction's tail). It holds for
``|x| <= SINCOS_LIMIT = 2^20`` (the multiples of pi/2 are then exact products); the array
loops count the points beyond, or not finite, and recompute them through ``math.sin``.

Sums. Where every combination a kernel needs is a multiple of one, ``g . angles`` with
coefficients +-powers of two (the normal's ``phi + theta``, the second form's
``2 phi + theta``), :func:`unit_phase_form` makes that sum the kernel's one angle: a single
sincos per point instead of one per angle. The sum is taken exactly: the products by powers
of two are exact and Knuth's TwoSum gives ``x + y = s + e``; ``s`` is reduced by pi/2 as
above, ``e`` is added exactly to the reduced head (``h + l``) and the reduced tail to ``l``,
so the kernels see the reduced angle of the exact sum to about ``2^-106 |s|`` plus the
reduction's own error: within one ulp of the result (tests/test_unit_phases.py: 0.71 ulp),
also next to multiples of pi/2 where ``s`` and ``e`` cancel (``e`` added to the reduced
tail instead is rounded at ``|e| u``: 113 ulp of such a result). Beyond SINCOS_LIMIT the
head goes to libm and the tail enters by the angle sum with its own sincos.

Cycle phases. A phase ``2 pi a b`` of two arguments (a rotor's ``2 pi f t``) is reduced in
whole cycles and then in 64ths of a cycle, both exactly, and needs no reduction by pi/2:
``a b = p + e`` exactly (Dekker's two-product), ``u = p - rint(p)`` and ``r = u - k/64``
with ``k = rint(64 u)`` exactly (``k/64`` is a multiple of ``ulp(u)`` whenever ``k != 0``),
so ``y = 2 pi (r + e)``, ``|y| <= pi/64``, is within about ``2 u |y|`` of the exact reduced
angle for any ``a b`` (``math.cos(2 pi f t)`` is off by ``|2 pi f t| u`` in its rounded
argument alone). On ``|y| <= pi/64`` Taylor's polynomials of degree 7 (sin) and 8 (cos) are
within ``y^9/9! < 5e-18`` and ``y^10/10! < 3e-20``; the angle sum with ``cos, sin(2 pi k/64)``
(:data:`CYCLE_STEPS` correctly rounded values, from SymPy at 30 digits) rounds a few times
at unit scale: within ``3 u`` of the exact sine and cosine (tests/test_unit_phases.py against
mpmath: ``1.5 u``, where the reduction by pi/2 of the cycle remainder it replaces was ``4.8
u``, and ``pi u`` just below half cycles: its ``floor(p + 0.5)`` rounded ``p + 0.5`` up
there), in a third of the time (7.6 against 25.2 ns a call, independent calls; 24.5 against
45 ns in a dependent chain).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import sympy as sp

SINCOS_LIMIT = 2.0**20

# fdlibm's constants, bit for bit (e_rem_pio2.c, k_sin.c, k_cos.c).
_CONSTANTS = (
    ("INVPIO2", "0x1.45f306dc9c883p-1"),  # 2/pi
    ("PIO2_1", "0x1.921fb54400000p+0"),  # first 33 bits of pi/2
    ("PIO2_2", "0x1.0b4611a600000p-34"),  # second 33 bits of pi/2
    ("PIO2_2T", "0x1.3198a2e037073p-69"),  # pi/2 - PIO2_1 - PIO2_2
    ("PIO2_3", "0x1.3198a2e000000p-69"),  # third 33 bits of pi/2
    ("PIO2_3T", "0x1.b839a252049c1p-104"),  # pi/2 - PIO2_1 - PIO2_2 - PIO2_3
    ("S1", "-0x1.5555555555549p-3"), ("S2", "0x1.111111110f8a6p-7"),
    ("S3", "-0x1.a01a019c161d5p-13"), ("S4", "0x1.71de357b1fe7dp-19"),
    ("S5", "-0x1.ae5e68a2b9cebp-26"), ("S6", "0x1.5d93a5acfd57cp-33"),
    ("C1", "0x1.555555555554cp-5"), ("C2", "-0x1.6c16c16c15177p-10"),
    ("C3", "0x1.a01a019cb1590p-16"), ("C4", "-0x1.27e4f809c52adp-22"),
    ("C5", "0x1.1ee9ebdb4b1c4p-29"), ("C6", "-0x1.8fae9be8838d4p-37"),
)

_SINCOS_BODY = '''
def _reduce_pio2(x):
    """x = fn pi/2 + y0 + y1 for |x| <= SINCOS_LIMIT, branch-free: (fn, y0, y1)."""
    fn = math.floor(x * INVPIO2 + 0.5)
    t = x - fn * PIO2_1
    w = fn * PIO2_2
    r = t - w
    w = fn * PIO2_2T - ((t - r) - w)
    y0 = r - w
    # third round, within 2^-50 |x| of a multiple of pi/2 (where t - w above was exact)
    w3 = fn * PIO2_3
    r3 = r - w3
    w3 = fn * PIO2_3T - ((r - r3) - w3)
    y3 = r3 - w3
    deep = abs(y0) < abs(x) * 8.881784197001252e-16
    r = r3 if deep else r
    w = w3 if deep else w
    y0 = y3 if deep else y0
    return fn, y0, (r - y0) - w


{inline}
def _sincos_pio2(fn, y0, y1):
    """(sin, cos) of fn pi/2 + y0 + y1, |y0| <= pi/4 and |y1| <= ulp(y0)/2: fdlibm's kernels."""
    z = y0 * y0
    zz = z * z
    v = z * y0
    rs = S2 + z * (S3 + z * S4) + z * zz * (S5 + z * S6)
    s = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * S1)
    rc = z * (C1 + z * (C2 + z * C3)) + zz * zz * (C4 + z * (C5 + z * C6))
    hz = 0.5 * z
    u = 1.0 - hz
    c = u + (((1.0 - u) - hz) + (z * rc - y0 * y1))
    quadrant = int(fn) & 3
    odd = (quadrant & 1) == 1
    sin_x = c if odd else s
    cos_x = s if odd else c
    sin_x = -sin_x if quadrant >= 2 else sin_x
    cos_x = -cos_x if (quadrant == 1) | (quadrant == 2) else cos_x
    return sin_x, cos_x


{inline}
def _sincos_reduced(x):
    """(sin x, cos x) for |x| <= SINCOS_LIMIT, branch-free (LLVM vectorizes it); < 1 ulp."""
    fn, y0, y1 = _reduce_pio2(x)
    return _sincos_pio2(fn, y0, y1)


{plain}
def _sincos(x):
    """(sin x, cos x) for every x: _sincos_reduced within SINCOS_LIMIT, libm beyond."""
    if abs(x) <= SINCOS_LIMIT:
        return _sincos_reduced(x)
    return math.sin(x), math.cos(x)'''

_SUM_BODY = '''
{inline}
def _two_sum(x, y):
    """x + y = s + e exactly (Knuth's TwoSum)."""
    s = x + y
    b = s - x
    return s, (x - (s - b)) + (y - b)


{inline}
def _sincos_sum_pio2(s, e):
    """(sin, cos) of s + e, e the exact tail of s = fl(s + e), |s| <= SINCOS_LIMIT,
    branch-free: s reduced by pi/2, then e added exactly to the reduced head (near a multiple
    of pi/2 the two cancel: e added to the reduced tail instead would be rounded at |e| u,
    far more than the result's ulp) and the sum renormalized."""
    fn, y0, y1 = _reduce_pio2(s)
    h, l = _two_sum(y0, e)
    y0, y1 = _two_sum(h, l + y1)
    return _sincos_pio2(fn, y0, y1)


{inline}
def _sincos_sum_reduced(x, y):
    """(sin, cos) of the exact x + y for |x + y| <= SINCOS_LIMIT."""
    s, e = _two_sum(x, y)
    return _sincos_sum_pio2(s, e)


{plain}
def _sincos_sum(x, y):
    """(sin, cos) of the exact x + y for every x, y: _sincos_sum_pio2 within SINCOS_LIMIT;
    beyond, libm's of the head and the angle sum with the tail's."""
    s, e = _two_sum(x, y)
    if abs(s) <= SINCOS_LIMIT:
        return _sincos_sum_pio2(s, e)
    sin_e, cos_e = _sincos(e)
    sin_s, cos_s = math.sin(s), math.cos(s)
    return sin_s * cos_e + cos_s * sin_e, cos_s * cos_e - sin_s * sin_e'''


#: The cycle is cut in this many steps (a power of two: the remainder r is exact).
CYCLE_STEPS = 64

_CYCLE_SINCOS_BODY = '''
def _cycle_sincos(a, b):
    """(sin, cos) of 2 pi a b, reduced in whole cycles and 64ths of one, exactly: a b = p + e
    (Dekker's product, Numba's math has no fma), u = p - rint(p), r = u - k/64, so the angle
    2 pi (r + e), |.| <= pi/64, is within 2 u of the exact reduced one for any a b; Taylor's
    polynomials there, then the angle sum with the table's 2 pi k/64 (< 3 u)."""
    p = a * b
    x = 134217729.0 * a  # 2^27 + 1: splits a and b into 26-bit halves
    a_hi = x - (x - a)
    a_lo = a - a_hi
    x = 134217729.0 * b
    b_hi = x - (x - b)
    b_lo = b - b_hi
    e = ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo
    # nearest integers by rint: floor(p + 0.5) rounds p + 0.5 first (up, for p just below
    # 1/2), and the remainder is then 2^-54 of a cycle off exact
    u = p - numpy.rint(p)
    k = numpy.rint({steps:.1f} * u)
    y = TWO_PI * ((u - k * {step!r}) + e)
    z = y * y
    s = y + (y * z) * (CYCLE_S3 + z * (CYCLE_S5 + z * CYCLE_S7))
    c = 1.0 + z * (-0.5 + z * (CYCLE_C4 + z * (CYCLE_C6 + z * CYCLE_C8)))
    j = int(k) & {mask}
    sin_k = CYCLE_SIN[j]
    cos_k = CYCLE_COS[j]
    return sin_k * c + cos_k * s, cos_k * c - sin_k * s'''


def _cycle_constants() -> list[str]:
    """The Taylor coefficients (rounded from the exact 1/n!) and the table of 2 pi k/64."""
    taylor = {"CYCLE_S3": -sp.Rational(1, 6), "CYCLE_S5": sp.Rational(1, 120),
              "CYCLE_S7": -sp.Rational(1, 5040), "CYCLE_C4": sp.Rational(1, 24),
              "CYCLE_C6": -sp.Rational(1, 720), "CYCLE_C8": sp.Rational(1, 40320)}
    lines = [f"{name} = {float(value)!r}" for name, value in taylor.items()]
    for name, fn in (("CYCLE_SIN", sp.sin), ("CYCLE_COS", sp.cos)):
        values = [float(fn(2 * sp.pi * k / CYCLE_STEPS).evalf(30)) for k in range(CYCLE_STEPS)]
        # an array, not a tuple: Numba indexes a global array by a load, a tuple by a switch
        lines.append(f"{name} = numpy.array(({', '.join(repr(v) for v in values)}))")
    return lines


def cycle_sincos_source(inline: str) -> str:
    """The sincos of the cycle phases 2 pi a b (after :func:`sincos_source`)."""
    constants = [f"TWO_PI = {2 * math.pi!r}", *_cycle_constants()]
    body = _CYCLE_SINCOS_BODY.format(steps=CYCLE_STEPS, step=1.0 / CYCLE_STEPS,
                                     mask=CYCLE_STEPS - 1)
    return "\n".join(constants) + "\n\n\n" + inline + body


def sincos_source(plain: str, inline: str, sums: bool = False) -> str:
    """The constants and the sincos functions, under the given decorators; with ``sums``,
    also the sincos of an exact sum of two doubles."""
    lines = [f"SINCOS_LIMIT = {SINCOS_LIMIT!r}"]
    lines += [f"{name} = {float.fromhex(value)!r}" for name, value in _CONSTANTS]
    body = _SINCOS_BODY + ("\n\n" + _SUM_BODY if sums else "")
    return "\n".join(lines) + "\n\n\n" + inline + body.format(plain=plain, inline=inline)


def cos_sin(angle) -> tuple[sp.Symbol, sp.Symbol]:
    """The symbols an angle's own phase is passed as."""
    return sp.Symbol(f"cos_{angle}", real=True), sp.Symbol(f"sin_{angle}", real=True)


def combination(arg, angles) -> tuple[int, ...] | None:
    """Integer coefficients of ``arg`` over ``angles``; None if it is not such a combination."""
    arg = sp.sympify(arg)
    if not arg.free_symbols or not arg.free_symbols <= set(angles):
        return None
    poly = sp.Poly(arg, *angles)
    if poly.total_degree() != 1 or poly.coeff_monomial(1) != 0:
        return None
    coefficients = [poly.coeff_monomial(a) for a in angles]
    if not all(k.is_Integer for k in coefficients):
        return None
    return tuple(int(k) for k in coefficients)


def _name(combo, angles) -> str:
    """3 phi - theta -> '3phi_mtheta' (and 2 x '2phi_theta' -> '2x2phi_theta')."""
    parts = [("m" if k < 0 else "") + (str(abs(k)) if abs(k) != 1 else "")
             + ("x" if abs(k) != 1 and str(a)[0].isdigit() else "") + str(a)
             for k, a in zip(combo, angles) if k]
    return "_".join(parts)


def _power_of_two(k: int) -> bool:
    return k != 0 and abs(k) & (abs(k) - 1) == 0


def common_sum(combos) -> tuple[int, ...] | None:
    """The combination g of two angles, coefficients +-powers of two (so g . angles is an
    exact sum of two doubles), of which every combination in ``combos`` is a multiple; None
    if there is none, or if g is one angle (its own phase serves)."""
    combos = {c for c in combos if any(c)}
    if not combos:
        return None
    first = next(iter(combos))
    divisor = math.gcd(*first)
    g = tuple(k // divisor for k in first)
    g = g if next(k for k in g if k) > 0 else tuple(-k for k in g)
    if sum(k != 0 for k in g) != 2 or not all(_power_of_two(k) for k in g if k):
        return None
    for c in combos:  # parallel to g: c = m g with m an integer
        m = next(ck // gk for ck, gk in zip(c, g) if gk)
        if tuple(m * k for k in g) != c:
            return None
    return g


@dataclass(frozen=True)
class PhaseForm:
    """Expressions with the angles' trig replaced by phase components, and their definitions."""

    angles: tuple[sp.Symbol, ...]  # the angles whose (cos, sin) the expressions need
    lines: tuple[tuple[sp.Symbol, sp.Expr], ...]  # powers and products, in order
    expressions: tuple[sp.Expr, ...]
    # an angle of ``angles`` that is a sum of two: {its symbol: ((angle, coefficient), x2)}
    sums: tuple[tuple[sp.Symbol, tuple[tuple[sp.Symbol, int], ...]], ...] = ()


class _Builder:
    def __init__(self, angles):
        self.angles = tuple(angles)
        self.lines: list[tuple[sp.Symbol, sp.Expr]] = []
        self.known: dict[tuple[int, ...], tuple[sp.Symbol, sp.Symbol]] = {}

    def unit(self, combo):
        """(cos, sin) of e^{i combo . angles}; the first nonzero entry of combo is > 0."""
        if combo in self.known:
            return self.known[combo]
        nonzero = [j for j, k in enumerate(combo) if k]
        last = nonzero[-1]
        name = _name(combo, self.angles)
        c, s = sp.Symbol(f"cos_{name}", real=True), sp.Symbol(f"sin_{name}", real=True)
        self.known[combo] = (c, s)
        if len(nonzero) == 1 and combo[last] == 1:
            return c, s  # the angle's own phase, an input
        if len(nonzero) == 1:  # p^k = p^(k-1) p
            head = tuple(k - (j == last) for j, k in enumerate(combo))
            tail = tuple(int(j == last) for j in range(len(combo)))
            sign = 1
        else:  # p^a q^b = p^a (q^|b| or its conjugate)
            head = tuple(0 if j == last else k for j, k in enumerate(combo))
            tail = tuple(abs(k) if j == last else 0 for j, k in enumerate(combo))
            sign = 1 if combo[last] > 0 else -1
        (hc, hs), (tc, ts) = self.unit(head), self.unit(tail)
        ts = sign * ts
        self.lines += [(c, hc * tc - hs * ts), (s, hs * tc + hc * ts)]
        return c, s


def unit_phase_form(expressions, angles) -> PhaseForm:
    """Replace every sin/cos of an integer combination of ``angles`` by a phase component.

    Other trig functions (e.g. a half angle) are left as they are. Only the powers and
    products something uses are kept. Where every combination is a multiple of one sum
    (:func:`common_sum`), that sum is the one angle (``form.sums`` says of what).
    """
    angles = tuple(angles)
    expressions = [sp.sympify(e) for e in expressions]
    atoms = set().union(*(e.atoms(sp.sin, sp.cos) for e in expressions))
    combos = {atom: combination(atom.args[0], angles)
              for atom in sorted(atoms, key=sp.default_sort_key)}
    combos = {atom: combo for atom, combo in combos.items() if combo is not None and any(combo)}
    g = common_sum(combos.values())
    sums = ()
    if g is not None:  # one sincos of the sum, its multiples as powers of its phase
        summed = sp.Symbol(_name(g, angles), real=True)
        sums = ((summed, tuple((a, k) for a, k in zip(angles, g) if k)),)
        builder = _Builder((summed,))
        at = next(j for j, k in enumerate(g) if k)
        combos = {atom: (combo[at] // g[at],) for atom, combo in combos.items()}
    else:
        builder = _Builder(angles)
    mapping = {}
    for atom, combo in combos.items():
        sign = 1 if next(k for k in combo if k) > 0 else -1
        c, s = builder.unit(tuple(sign * k for k in combo))
        mapping[atom] = c if isinstance(atom, sp.cos) else sign * s
    replaced = tuple(e.xreplace(mapping) for e in expressions)
    needed = set().union(*(e.free_symbols for e in replaced))
    kept = []
    for symbol, value in reversed(builder.lines):
        if symbol in needed:
            kept.append((symbol, value))
            needed |= value.free_symbols
    used = tuple(a for a in builder.angles if set(cos_sin(a)) & needed)
    return PhaseForm(used, tuple(reversed(kept)), replaced,
                     tuple(entry for entry in sums if entry[0] in used))
