"""The cheaper typing of scalar arithmetic (enneper_sym._numba_typing) decides as Numba does:
the same signature and implementation key, or the same refusal, for every operator on a
table of argument types (scalars, literals, arrays, mixed), against Numba's own code."""

import itertools
import operator

import numba
import pytest
from numba.core import entrypoints, types
from numba.core.registry import cpu_target
from numba.core.types import functions
from numba.core.typing import npydecl

from enneper_sym import _numba_typing

entrypoints.init_all()  # what Numba runs before its first compilation (installs them)
OPERATORS = (operator.add, operator.sub, operator.mul, operator.truediv, operator.floordiv,
             operator.mod, operator.pow, operator.lt, operator.le, operator.eq, operator.ne,
             operator.and_, operator.lshift, operator.iadd, operator.imul)
UNARY = (operator.neg, operator.pos, operator.not_, operator.invert)
TYPES = (types.float64, types.float32, types.int64, types.int32, types.uint64, types.boolean,
         types.complex128, types.IntegerLiteral(3), types.Array(types.float64, 1, "C"),
         types.Array(types.int64, 2, "A"))


def _resolve(op, args):
    """(signature, implementation key) of ``op`` on ``args``, or the refusal's class. The
    keys recorded before are dropped first: a resolution records its own."""
    context = cpu_target.typing_context
    context.refresh()
    fnty = context.resolve_value_type(op)
    fnty._impl_keys.clear()
    try:
        sig = fnty.get_call_type(context, args, {})
    except Exception as err:  # noqa: BLE001 (Numba's own refusals, whatever their class)
        return type(err)
    return sig, fnty._impl_keys[sig.args]


def _cases():
    return ([(op, pair) for op in OPERATORS for pair in itertools.product(TYPES, repeat=2)]
            + [(op, (t,)) for op in UNARY for t in TYPES])


def test_installed_by_numba():
    """Numba ran the entry point before compiling (pyproject.toml), on the pinned Numba."""
    numba.njit(lambda a, b: a * b)(2.0, 3.0)
    assert numba.__version__ == _numba_typing.NUMBA_VERSION
    assert hasattr(npydecl.NumpyRulesArrayOperator.generic, "original")
    assert hasattr(functions.BaseFunction.get_call_type, "original")


def test_same_decisions_as_numba():
    cases = _cases()
    with pytest.MonkeyPatch.context() as mp:
        for name, cls in (("generic", npydecl.NumpyRulesArrayOperator),
                          ("get_call_type", functions.BaseFunction)):
            mp.setattr(cls, name, getattr(cls, name).original)
        reference = [_resolve(op, args) for op, args in cases]
    assert any(isinstance(r, tuple) for r in reference)
    assert any(r is not None and not isinstance(r, tuple) for r in reference)
    for _ in range(2):  # the second pass from what the first remembered
        for (op, args), ref in zip(cases, reference):
            assert _resolve(op, args) == ref, (op, args)


def test_array_operator_template_same_as_numba():
    """NumPy's operator templates: None for scalars, the ufunc's signature with an array."""
    context = cpu_target.typing_context
    templates, todo = [], [npydecl.NumpyRulesArrayOperator]
    while todo:  # the registered templates: one subclass per operator
        cls = todo.pop()
        todo += cls.__subclasses__()
        if getattr(cls, "key", None) in OPERATORS + UNARY:
            templates.append(cls)
    assert templates
    fast = npydecl.NumpyRulesArrayOperator.generic
    arity = {op: 1 for op in UNARY}
    for cls in templates:
        for args in itertools.product(TYPES, repeat=arity.get(cls.key, 2)):
            template = cls(context)
            assert fast(template, args, {}) == fast.original(template, args, {}), \
                (cls.key, args)
