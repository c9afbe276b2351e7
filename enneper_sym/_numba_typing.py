"""Numba's typing of scalar arithmetic, made cheaper without changing what it decides.

Compiling the generated kernels is Numba's Python front end, ~3 ms an operation on a 2 GHz
core (the shell's element Hessians: 30,659 operations, ~90 s), and most of it goes on
typing operators on two floats, twice (type inference, then lowering asks again):

- NumPy's operator template (``npydecl.NumpyRulesArrayOperator``) finds the ufunc loop of
  every scalar ``a * b`` and only then returns None, because no argument is an array;
- an operator's call type on the same (float64, float64) is resolved again from its
  templates, ~20 of them, at every occurrence.

:func:`install` makes the first return None at once for scalar (number or boolean)
arguments, and remembers the second for an operator on non-literal floats and integers,
with the template's implementation key it records (what lowering looks up). Neither
changes a signature or an implementation: tests/test_numba_typing.py compares them with
Numba's own on a table of operators and argument types. About half the compile time of the
shell's kernels goes (force_boundary 10.5 s -> 6.0 s cold).

It runs as a Numba extension (pyproject.toml, ``numba_extensions``: Numba calls it before
the first compilation in every process) and only on the Numba it was read against
(:data:`NUMBA_VERSION`); elsewhere it leaves Numba as it is, and only compiling is slower.
"""

from __future__ import annotations

import operator

#: The Numba release whose typing code this was read against (pyproject.toml pins it).
NUMBA_VERSION = "0.68.1"
_OPERATORS = frozenset(id(v) for v in vars(operator).values() if callable(v))
_installed = False


def install() -> None:
    """Install both shortcuts (once per process), on the Numba they were read against."""
    global _installed
    import numba

    if numba.__version__ == NUMBA_VERSION and not _installed:
        from numba.core.types import functions
        from numba.core.typing import npydecl

        npydecl.NumpyRulesArrayOperator.generic = _array_operator(
            npydecl.NumpyRulesArrayOperator.generic)
        functions.BaseFunction.get_call_type = _remembered(functions.BaseFunction.get_call_type)
        _installed = True


def _scalars(args) -> bool:
    from numba.core import types

    return all(isinstance(a, (types.Number, types.Boolean)) for a in args)


def _array_operator(generic):
    """NumPy's operator template, None at once for scalars (as it returns after the ufunc
    loop: its signature must hold an array)."""

    def fast(self, args, kws):
        if _scalars(args) and not kws:
            return None
        return generic(self, args, kws)

    fast.original = generic
    return fast


def _remembered(get_call_type):
    """A function type's call type, remembered for an operator on plain numbers (its
    templates are fixed for the type: another overload makes another function type)."""
    from numba.core import types
    from numba.core.target_extension import get_local_target

    memo = {}
    plain = (types.Float, types.Integer)

    def fast(self, context, args, kws):
        if kws or id(self.typing_key) not in _OPERATORS or \
                not all(type(a) in plain for a in args):
            return get_call_type(self, context, args, kws)
        key = (self, tuple(args), get_local_target(context))
        hit = memo.get(key)
        if hit is None:
            sig = get_call_type(self, context, args, kws)
            hit = memo[key] = (sig, self._impl_keys[sig.args])
        sig, impl = hit
        self._impl_keys[sig.args] = impl  # as the resolution records it each time
        return sig

    fast.original = get_call_type
    return fast
