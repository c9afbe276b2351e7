"""Every emitted kernel equals its derivation record, evaluated independently by lambdify.

The derivations run once here, in parallel processes as `regenerate` runs them, under a
fixed PYTHONHASHSEED of their own: what they emit is compared byte for byte with generated/,
which `regenerate` wrote under whatever seed it had (byte-identical output across seeds).
Every kernel of every module is evaluated at random points against a lambdify of the
record's expressions (SymPy's NumPy printer, stages as assignments in order), without CSE,
the cancellation-free rewrite or the generator's printer: what the generator adds must not
change the values beyond roundoff. tests/conftest.py sends this file to the worker of the
shell tests, first: the kernel tests take their records from the byte-identity test's run of
every derivation (derived once), and the shell's compiles the shell for the tests after it.
"""

from __future__ import annotations

import importlib
from pathlib import Path

import numpy as np
import pytest
from sympy.printing.numpy import NumPyPrinter

from enneper_sym.derive import build
from enneper_sym.derive.record import Pack
from enneper_sym.derive.registry import DERIVATIONS

GENERATED = Path(build.__file__).resolve().parents[1] / "generated"
POINTS = 12


ANOTHER_HASH_SEED = "4242"


class Derived:
    """The derivations' outcomes (``build._run(name, keep=True)``), run when first asked for."""

    def __init__(self):
        self.outcomes = {}

    def every(self) -> dict:
        missing = [n for n in DERIVATIONS if n not in self.outcomes]
        if missing:  # spawned processes: the seed applies to them
            with pytest.MonkeyPatch.context() as patch:
                patch.setenv("PYTHONHASHSEED", ANOTHER_HASH_SEED)
                self.outcomes.update(build.run_all(missing, workers=2, keep=True))
        return {n: self.outcomes[n] for n in DERIVATIONS}

    def record(self, name):
        if name not in self.outcomes:
            self.outcomes[name] = build._run(name, keep=True)
        return self.outcomes[name][4]


@pytest.fixture(scope="module")
def derived():
    return Derived()


def test_emitted_files_are_the_committed_ones(derived):
    files = build.build(report=lambda _: None, results=derived.every())
    assert build.check(GENERATED, files, complete=True) == []


def _reference(kernel):
    """values -> the kernel's outputs from its record, NaN where a formula is undefined.

    What ``sympy.lambdify(modules="numpy")`` builds, with the stages as assignments before
    the outputs (lambdify takes expressions only, and lambdifying each stage apart costs
    minutes for the shell's elements): SymPy's own NumPyPrinter on the raw record, no CSE,
    no cancellation-free rewrite, none of the generator's printer.
    """
    printer = NumPyPrinter()
    names = [str(s) for s in kernel.symbols]
    lines = [f"def reference({', '.join(names)}):"]
    for group in kernel.stages:
        lines += [f"    {symbol} = {printer.doprint(e)}" for symbol, e in group]
    lines.append(f"    return [{', '.join(printer.doprint(e) for e in kernel.outputs)}]")
    namespace = {"numpy": np}
    exec("\n".join(lines), namespace)  # noqa: S102 - our own record, printed by SymPy

    def evaluate(values):
        with np.errstate(all="ignore"):
            out = namespace["reference"](*(np.float64(values[s]) for s in kernel.symbols))
        return np.array(out, dtype=float)
    return evaluate


def _call(module, kernel, values):
    args = [np.array([values[s] for s in a.symbols]) if isinstance(a, Pack) else values[a]
            for a in kernel.args]
    if kernel.array:  # the loop the runtime calls (its compiled specialisation is shared)
        columns = [arg if isinstance(a, Pack) or a in kernel.shared else np.array([values[a]])
                   for a, arg in zip(kernel.args, args)]
        out = np.empty((1, len(kernel.outputs))) if len(kernel.outputs) > 1 else np.empty(1)
        getattr(module, f"{kernel.name}_array")(*columns, out)
        return out.ravel()
    fn = getattr(module, kernel.name)
    if kernel.into:
        out = np.empty(len(kernel.outputs))
        fn(*args, out)
        return out
    got = fn(*args)
    return np.atleast_1d(np.array(got, dtype=float))


@pytest.mark.parametrize("name", sorted(DERIVATIONS))
def test_every_kernel_equals_lambdify_of_its_record(derived, name):
    record = derived.record(name)
    if not record.kernels:
        pytest.skip(f"{name} emits no kernels")
    module = importlib.import_module(f"enneper_sym.generated.{name}")
    rng = np.random.default_rng(20261216)
    for kernel in record.kernels:
        reference = _reference(kernel)
        worst = 0.0
        for _ in range(POINTS):
            # positive, O(1), generic values: every kernel's formulas are defined there
            values = {s: float(v) for s, v in zip(kernel.symbols,
                                                  rng.uniform(0.4, 1.3, len(kernel.symbols)))}
            want = reference(values)
            got = _call(module, kernel, values)
            finite = np.isfinite(want)
            assert np.array_equal(finite, np.isfinite(got)), kernel.name
            if finite.any():
                scale = max(1.0, float(np.max(np.abs(want[finite]))))
                worst = max(worst, float(np.max(np.abs(got[finite] - want[finite]))) / scale)
        assert worst < 1e-11, (kernel.name, worst)


def test_the_bench_lambdifies_the_derived_pendulum_rhs(derived):
    """bench/alternatives lambdifies the dynamics derivation's equation-of-motion step alone
    (the whole derivation takes tens of seconds): the same expressions as its kernel."""
    from enneper_sym.bench import alternatives

    kernel = next(k for k in derived.record("dynamics").kernels if k.name == "pendulum_rhs")
    assert alternatives.pendulum_expressions() == (tuple(kernel.args), tuple(kernel.outputs))
