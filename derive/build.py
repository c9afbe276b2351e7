"""Run the derivations and compare or update ``generated/`` (SymForce's compare_or_update)."""

from __future__ import annotations

import contextlib
import difflib
import importlib
import inspect
import multiprocessing
import os
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from functools import partial
from pathlib import Path

from . import codegen, integrators
from .registry import DERIVATIONS, SCHEDULE
from .sources import closure

LEDGER = "CLAIMS.md"
INTEGRATORS = "integrators"  # the emitted integrator modules (derive/integrators.py)
PACKAGE_INIT = '"""Kernels and the claims ledger emitted by `enneper-sym regenerate`. Do not edit."""\n'


ROOT = Path(__file__).resolve().parent.parent  # the repository, or the installed enneper_sym/
GENERATOR = ("derive/codegen.py", "derive/record.py", "derive/unit_phases.py")


def derivation_sources(module_name: str) -> dict[str, str]:
    """{path: text}: the derivation module, every derive/ module it imports (transitively),
    and the generator: everything its emitted module depends on."""
    here = Path(__file__).resolve().parent
    text = (here / f"{module_name}.py").read_text()
    sources = {f"derive/{module_name}.py": text,
               **closure(text, ROOT, {}, f"enneper_sym.derive.{module_name}")}
    sources.update({label: (here / Path(label).name).read_text() for label in GENERATOR})
    return sources


def _run(name: str, keep: bool = False):
    """One derivation: (its module text or None, its claims, seconds, kernel count[, record])."""
    module_name, kwargs = DERIVATIONS[name]
    start = time.perf_counter()
    module = importlib.import_module(f"{__package__}.{module_name}")
    # Positionally, as the derivations that build on another call it (geometry's derive(1)
    # in energy, magnet, ...): functools.cache keys derive(order=1) apart from derive(1),
    # and the process would derive the same record twice.
    record = module.derive(*inspect.signature(module.derive).bind(**kwargs).args)
    args = ", ".join(f"{k}={v!r}" for k, v in sorted(kwargs.items()))
    source = None
    if record.kernels:  # a derivation of claims alone emits no module
        source = codegen.module_source(record, f"derive/{module_name}.py derive({args})",
                                       derivation_sources(module_name))
    out = (source, record.claims, time.perf_counter() - start, len(record.kernels))
    return out + (record,) if keep else out


def run_all(names, workers=None, keep=False) -> dict:
    """{name: _run(name, keep)} in parallel processes, heaviest first (SCHEDULE)."""
    order = sorted(names, key=lambda n: SCHEDULE.index(n) if n in SCHEDULE else len(SCHEDULE))
    workers = max(1, min(len(names), workers or os.cpu_count() or 1))
    if workers == 1:
        return {name: _run(name, keep) for name in names}
    context = multiprocessing.get_context("spawn")
    with _unbounded_sympy_cache(), ProcessPoolExecutor(workers, mp_context=context) as pool:
        return dict(zip(order, pool.map(partial(_run, keep=keep), order)))


@contextlib.contextmanager
def _unbounded_sympy_cache():
    """The spawned workers' SymPy cache unbounded (read when they import sympy): its default
    1000 entries evict within one derivation, and the derivations repeat their operations
    (the shell's emission 30 % faster, the same output)."""
    before = os.environ.get("SYMPY_CACHE_SIZE")
    os.environ["SYMPY_CACHE_SIZE"] = "none"
    try:
        yield
    finally:
        if before is None:
            del os.environ["SYMPY_CACHE_SIZE"]
        else:
            os.environ["SYMPY_CACHE_SIZE"] = before


def build(only: list[str] | None = None, report=print, workers: int | None = None,
          results: dict | None = None) -> dict[str, str]:
    """Run the derivations (in parallel processes); return {file in generated/: content}.

    ``results``: the derivations' outcomes if already run (:func:`run_all`).

    Results are assembled in registry order, so the output does not depend on which
    process finishes first. With ``only``, just those derivations' modules (the ledger
    needs every derivation and is left out); the name ``integrators`` in ``only`` emits the
    integrator modules (hashing the kernel modules as this run or the disk holds them).
    """
    unknown = sorted(set(only or ()) - set(DERIVATIONS) - {INTEGRATORS})
    if unknown:
        raise KeyError(f"unknown derivation(s): {', '.join(unknown)}; "
                       f"known: {', '.join(DERIVATIONS)}, {INTEGRATORS}")
    names = [n for n in DERIVATIONS if not only or n in only]
    results = results or run_all(names, workers)
    files: dict[str, str] = {}
    claims = []
    for name in names:
        source, record_claims, seconds, kernels = results[name][:4]
        if source is not None:
            files[f"{name}.py"] = source
        claims += record_claims
        report(f"{name:<16} {seconds:6.2f} s  {kernels} kernels, {len(record_claims)} claims")
    if not only:
        files["__init__.py"] = PACKAGE_INIT
        files[LEDGER] = codegen.ledger_source(claims)
    if not only or INTEGRATORS in only:
        # the integrator modules hash the kernels they call: emitted after them
        files.update(integrators.emit(ROOT, files))
    return files


def _generated_files(directory: Path) -> list[Path]:
    """The files regenerate owns: .py and .md in generated/ and its integrators/ folder."""
    found = [p for p in sorted(directory.iterdir()) if p.suffix in (".py", ".md") and p.is_file()]
    sub = directory / "integrators"
    if sub.is_dir():
        found += [p for p in sorted(sub.iterdir()) if p.suffix == ".py" and p.is_file()]
    return found


def check(directory: Path, files: dict[str, str], *, complete: bool) -> list[str]:
    """Unified diffs of every stale, missing or (if ``complete``) unexpected file."""
    problems = []
    for name, content in sorted(files.items()):
        target = directory / name
        current = target.read_text() if target.exists() else ""
        if current != content:
            label = "generated" if target.exists() else "missing"
            problems.append("".join(difflib.unified_diff(
                current.splitlines(True), content.splitlines(True),
                f"{label}/{name}", f"derived/{name}")))
    if complete:
        for path in _generated_files(directory):
            name = path.relative_to(directory).as_posix()
            if name not in files:
                problems.append(f"generated/{name}: not produced by any derivation\n")
    return problems


def write(directory: Path, files: dict[str, str], *, complete: bool) -> list[str]:
    """Write changed files atomically; remove generated files no derivation produces."""
    changed = []
    for name, content in sorted(files.items()):
        target = directory / name
        if target.exists() and target.read_text() == content:
            continue
        target.parent.mkdir(exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".tmp")
        with os.fdopen(fd, "w") as handle:
            handle.write(content)
        os.replace(tmp, target)
        changed.append(name)
    if complete:
        for path in _generated_files(directory):
            name = path.relative_to(directory).as_posix()
            if name not in files:
                path.unlink()
                changed.append(f"{name} (removed)")
    return changed
