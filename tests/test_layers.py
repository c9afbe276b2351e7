"""The one-way flow of DESIGN.md, read off the imports (ast), and the Numba cache guard.

derive -> generated -> enneper_sym -> tests: derive/ imports only SymPy (and mpmath, which
SymPy is built on) and itself; generated kernel modules only math and numba; the integrator
core and template no model module; nobody outside a package imports its private modules.
And every cached compiled function that calls a compiled function in another file is
watched by the cache guard (Numba keys its cache on the caller's file only).
"""

from __future__ import annotations

import ast
import importlib
import pkgutil
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
STDLIB = set(sys.stdlib_module_names)


def _imports(path: Path) -> list[tuple[str, int]]:
    """(absolute module, relative level) of every import statement in a file."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [(a.name, 0) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            out.append((node.module or "", node.level))
    return out


def _top(name: str) -> str:
    return name.split(".")[0]


def test_derive_imports_only_sympy_and_itself():
    for path in sorted((ROOT / "derive").glob("*.py")):
        for module, level in _imports(path):
            if level:
                continue  # relative: derive itself
            assert module == "__future__" or _top(module) in STDLIB | {"sympy", "mpmath"}, \
                f"{path.name} imports {module}"


def test_generated_kernels_import_only_math_numba_and_numpy():
    """numpy for constant tables only (the rotor phase's: Numba compiles a global array in
    as a constant, loaded by index, where a tuple indexed at run time is a switch)."""
    for path in sorted((ROOT / "generated").glob("*.py")):
        assert {m for m, _ in _imports(path)} <= {"math", "numba", "numpy"}, path.name


def test_emitted_integrators_import_numerics_and_their_system_only():
    for path in sorted((ROOT / "generated" / "integrators").glob("*.py")):
        modules = {m for m, _ in _imports(path)}
        system = {m for m in modules if m.startswith("enneper_sym")}
        assert modules - system <= {"math", "collections", "numba", "numpy"}, path.name
        assert len(system) <= 1 and not any(m.split(".")[-1].startswith("_") for m in system)


def test_integrator_core_and_template_import_no_model_module():
    folder = ROOT / "enneper_sym" / "integrators"
    for name in ("_core.py", "_tableaus.py", "template.py", "toy.py"):
        for module, level in _imports(folder / name):
            assert level == 1 or _top(module) in STDLIB | {"numba", "numpy"}, (name, module)


def _dotted(path: Path) -> str:
    """The module name a file installs as (derive/ and generated/ under enneper_sym)."""
    parts = path.relative_to(ROOT).with_suffix("").parts
    if parts[0] in ("derive", "generated"):
        parts = ("enneper_sym", *parts)
    return ".".join(parts)


def test_no_private_module_is_imported_from_outside_its_package():
    for folder in ("enneper_sym", "derive", "generated", "notebooks"):
        for path in sorted((ROOT / folder).rglob("*.py")):
            here = _dotted(path)
            for module, level in _imports(path):
                parts = module.split(".")
                private = [i for i, p in enumerate(parts) if p.startswith("_")
                           and p != "__future__"]
                if level or not private:
                    continue
                package = ".".join(parts[:private[0]])
                assert here.startswith(package + "."), f"{path}: imports {module}"


def _package_modules():
    import enneper_sym

    names = []
    for info in pkgutil.walk_packages(enneper_sym.__path__, "enneper_sym."):
        if info.name.startswith(("enneper_sym.derive", "enneper_sym.bench.report")):
            continue
        names.append(info.name)
    return names


def _cross_file_callees(dispatcher):
    """Compiled functions in other files that a compiled function refers to by name."""
    from numba.core.registry import CPUDispatcher

    func = dispatcher.py_func
    here = Path(func.__code__.co_filename).resolve()
    names = set(func.__code__.co_names)
    for const in func.__code__.co_consts:  # nested code objects (closures, generators)
        if hasattr(const, "co_names"):
            names |= set(const.co_names)
    found = set()
    for name in names:
        value = func.__globals__.get(name)
        candidates = [value]
        if isinstance(value, type(sys)):  # a module: the attributes used through it
            candidates = [getattr(value, n, None) for n in names]
        for c in candidates:
            if isinstance(c, CPUDispatcher) and Path(c.py_func.__code__.co_filename).resolve() != here:
                found.add(Path(c.py_func.__code__.co_filename).resolve())
    return found


def uncovered_cross_file_calls(modules):
    """[(caller module, callee file)] of cached dispatchers not covered by the cache guard."""
    from enneper_sym import _cache_guard
    from enneper_sym._cache_guard import dispatchers_of

    problems = []
    for mod in modules:
        for disp in dispatchers_of(mod):
            if not disp._cache.__class__.__name__ == "FunctionCache":
                continue  # not cache=True
            for callee in _cross_file_callees(disp):
                watched = _cache_guard.GUARDED.get(mod.__name__, set())
                if callee not in watched:
                    problems.append((mod.__name__, callee.name))
    return problems


def test_every_cross_file_cached_call_is_guarded():
    from enneper_sym import integrators

    modules = [importlib.import_module(n) for n in _package_modules()]
    for system in integrators.SYSTEMS:
        modules.append(integrators.module_of(system))
    assert uncovered_cross_file_calls(modules) == []


def test_the_guard_check_catches_an_unguarded_caller(tmp_path, monkeypatch):
    """A cached function in one file calling a compiled function of another, unguarded (as
    bench/hierarchy.py's mathieu_rk4 once called generated/mathieu.py), is reported."""
    (tmp_path / "callee_mod.py").write_text(
        "import numba\n\n@numba.njit(cache=True)\ndef f(x):\n    return 2.0 * x\n")
    (tmp_path / "caller_mod.py").write_text(
        "import numba\nfrom callee_mod import f\n\n@numba.njit(cache=True)\n"
        "def g(x):\n    return f(x) + 1.0\n")
    monkeypatch.syspath_prepend(str(tmp_path))
    caller = importlib.import_module("caller_mod")
    assert uncovered_cross_file_calls([caller]) == [("caller_mod", "callee_mod.py")]
    from enneper_sym import _cache_guard

    _cache_guard.guard("test-caller", _cache_guard.dispatchers_of(caller),
                       [tmp_path / "caller_mod.py", tmp_path / "callee_mod.py"])
    assert uncovered_cross_file_calls([caller]) == []


def _guarded_imports(tree):
    """Modules imported inside a ``try`` whose handlers catch ImportError."""
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Try) and any(
                h.type is not None and "ImportError" in ast.unparse(h.type)
                for h in node.handlers):
            for inner in node.body:
                for sub in ast.walk(inner):
                    if isinstance(sub, ast.Import):
                        out += [a.name for a in sub.names]
                    elif isinstance(sub, ast.ImportFrom):
                        out += [("." * sub.level) + (sub.module or "") + "." + a.name
                                for a in sub.names]
    return out


@pytest.mark.parametrize("folder", ["enneper_sym", "derive", "generated"])
def test_no_fallback_for_a_missing_generated_module(folder):
    """Generated modules are part of the package: nothing guards their import (an optional
    extra, such as dask.distributed for --scheduler, may be guarded)."""
    for path in sorted((ROOT / folder).rglob("*.py")):
        text = path.read_text()
        guarded = [m for m in _guarded_imports(ast.parse(text)) if "generated" in m]
        assert not guarded and "HAVE_DRIVE" not in text, (path, guarded)


def test_the_fallback_check_sees_a_guarded_generated_import():
    tree = ast.parse("try:\n    from .generated import magnet\nexcept ImportError:\n"
                     "    magnet = None\n")
    assert _guarded_imports(tree) == [".generated.magnet"]


CACHE_SCRIPT = """
import numpy as np
from enneper_sym import equation, integrators
from enneper_sym.integrators import solve
free = equation.make_effects((1.0, 1.0))
damped = equation.make_effects((1.0, 1.0), damping=(0.05,))
runs = {
    "pendulum": [("dop853", free, {}), ("dopri5", damped, {}), ("rk4", damped, {"dt": 0.1}),
                 ("verlet", free, {"dt": 0.1}), ("sdirk4", damped, {})],
    "mathieu": [("rk4", (0.01, 0.1, 2.0, 0.0, 0.01, 0.0), {"dt": 0.1})],
    "mathieu_variational": [("rk4", (0.01, 0.1, 2.0, 0.0), {"dt": 0.1})],
}
y0 = {"pendulum": [1.0, 0.0], "mathieu": [0.1, 0.0], "mathieu_variational": [1.0, 0, 0, 1.0]}
for system, calls in runs.items():
    for method, args, kw in calls:
        solve(method, y0[system], (0.0, 1.0), args, system=system, t_eval=[0.5, 1.0], **kw)
    module = integrators.module_of(system)
    for loop in ("adaptive_erk", "fixed_erk", "splitting", "sdirk"):
        s = getattr(module, loop).stats
        if s.cache_hits or s.cache_misses:
            print(system, loop, sum(s.cache_hits.values()), sum(s.cache_misses.values()))
"""


def test_every_emitted_integrator_module_hits_the_cache_in_a_new_process():
    """Two processes run every emitted module's loops; the second compiles nothing."""
    import subprocess

    runs = [subprocess.run([sys.executable, "-c", CACHE_SCRIPT], capture_output=True,
                           text=True, timeout=900, check=True).stdout.split("\n")
            for _ in range(2)]
    second = [line.split() for line in runs[1] if line]
    used = {(system, loop) for system, loop, _, _ in second}
    assert used == {("pendulum", "adaptive_erk"), ("pendulum", "fixed_erk"),
                    ("pendulum", "splitting"), ("pendulum", "sdirk"),
                    ("mathieu", "fixed_erk"), ("mathieu_variational", "fixed_erk")}
    for system, loop, hits, misses in second:
        assert int(misses) == 0 and int(hits) >= 1, (system, loop, hits, misses)


def test_the_sparse_midpoint_stepper_imports_no_model_module():
    """Its own package, the standard library and the numerical ones only (threadpoolctl
    holds BLAS to one thread in the stepper)."""
    path = ROOT / "enneper_sym" / "integrators" / "midpoint.py"
    for module, level in _imports(path):
        assert level == 1 or _top(module) in STDLIB | {"numpy", "scipy", "threadpoolctl"}, \
            module
