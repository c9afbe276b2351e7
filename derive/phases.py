"""Exact algebra of trigonometric polynomials through unit phases.

Angles enter the derivations only through unit complex phases, ``p = exp(i phi)`` and
``q = exp(i theta)``. A trigonometric polynomial is then a Laurent polynomial in the phases,
so ``cancel`` decides identities exactly and fast, where trig simplification is slow and
unreliable. :func:`to_trig` turns a real phase expression back into a sum of
``cos``/``sin`` of integer combinations of the angles, the form the kernels are emitted in.
"""

from __future__ import annotations

import sympy as sp


class Phases:
    """A set of unit phases ``{phase_symbol: angle_symbol}`` with conjugation and Re."""

    def __init__(self, pairs: dict[sp.Symbol, sp.Symbol]):
        self.pairs = dict(pairs)

    def conj(self, expr):
        """Complex conjugate, for expressions whose other symbols are real."""
        swap = {z: 1 / z for z in self.pairs}
        swap[sp.I] = -sp.I
        return sp.sympify(expr).subs(swap, simultaneous=True)

    def re(self, expr):
        return sp.cancel(sp.expand((expr + self.conj(expr)) / 2))

    def im(self, expr):
        return sp.cancel(sp.expand((expr - self.conj(expr)) / (2 * sp.I)))

    def cos(self, z):
        return (z + 1 / z) / 2

    def sin(self, z):
        return (z - 1 / z) / (2 * sp.I)

    def to_trig(self, expr):
        """A real phase expression as a sum of coefficients times cos/sin of the angles.

        The denominator may contain the phases only as a monomial (true of every
        expression here); anything else is refused rather than converted wrongly.
        """
        phases = tuple(self.pairs)
        num, den = sp.fraction(sp.cancel(sp.sympify(expr)))
        den_poly = sp.Poly(den, *phases)
        if len(den_poly.terms()) != 1:
            raise ValueError(f"denominator is not a monomial in the phases: {den}")
        (shift, den_coeff), = den_poly.terms()
        terms: dict[tuple[int, ...], sp.Expr] = {}
        for powers, coeff in sp.Poly(sp.expand(num), *phases).terms():
            key = tuple(a - b for a, b in zip(powers, shift))
            terms[key] = terms.get(key, 0) + coeff / den_coeff
        result = sp.Integer(0)
        for key, coeff in sorted(terms.items()):
            negative = tuple(-k for k in key)
            if key < negative:
                continue  # its conjugate partner carries the pair
            if key == negative:
                if not sp.expand(coeff - self.conj(coeff)) == 0:
                    raise ValueError("expression is not real")
                result += sp.factor(coeff)
                continue
            partner = terms.get(negative, 0)
            if sp.expand(partner - self.conj(coeff)) != 0:
                raise ValueError("expression is not real")
            angle = sum(k * self.pairs[z] for k, z in zip(key, phases))
            real = sp.factor(sp.expand(coeff + self.conj(coeff)))
            imag = sp.factor(sp.expand((coeff - self.conj(coeff)) / sp.I))
            result += real * sp.cos(angle) - imag * sp.sin(angle)
        return result
