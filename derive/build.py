"""Run the derivations and compare or update ``generated/`` (SymForce's compare_or_update)."""

from __future__ import annotations

import difflib
import importlib
import multiprocessing
import os
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from . import codegen
from .registry import DERIVATIONS, SCHEDULE

LEDGER = "CLAIMS.md"
PACKAGE_INIT = '"""Kernels and the claims ledger emitted by `enneper-sym regenerate`. Do not edit."""\n'


def derivation_source(module_name: str) -> tuple[str, str]:
    module = importlib.import_module(f"{__package__}.{module_name}")
    path = Path(module.__file__)
    return f"derive/{path.name}", path.read_text()


def _run(name: str):
    """One derivation: (its module text or None, its claims, seconds, kernel count)."""
    module_name, kwargs = DERIVATIONS[name]
    start = time.perf_counter()
    origin, text = derivation_source(module_name)
    module = importlib.import_module(f"{__package__}.{module_name}")
    record = module.derive(**kwargs)
    args = ", ".join(f"{k}={v!r}" for k, v in sorted(kwargs.items()))
    source = None
    if record.kernels:  # a derivation of claims alone emits no module
        source = codegen.module_source(record, f"{origin} derive({args})",
                                       codegen.source_hash(text))
    return source, record.claims, time.perf_counter() - start, len(record.kernels)


def build(only: list[str] | None = None, report=print, workers: int | None = None) -> dict[str, str]:
    """Run the derivations (in parallel processes); return {file in generated/: content}.

    Results are assembled in registry order, so the output does not depend on which
    process finishes first. With ``only``, just those derivations' modules (the ledger
    needs every derivation and is left out).
    """
    unknown = sorted(set(only or ()) - set(DERIVATIONS))
    if unknown:
        raise KeyError(f"unknown derivation(s): {', '.join(unknown)}; "
                       f"known: {', '.join(DERIVATIONS)}")
    names = [n for n in DERIVATIONS if not only or n in only]
    order = sorted(names, key=lambda n: SCHEDULE.index(n) if n in SCHEDULE else len(SCHEDULE))
    workers = min(len(names), workers or os.cpu_count() or 1)
    if workers > 1:
        context = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(workers, mp_context=context) as pool:
            results = dict(zip(order, pool.map(_run, order)))
    else:
        results = {name: _run(name) for name in names}
    files: dict[str, str] = {}
    claims = []
    for name in names:
        source, record_claims, seconds, kernels = results[name]
        if source is not None:
            files[f"{name}.py"] = source
        claims += record_claims
        report(f"{name:<16} {seconds:6.2f} s  {kernels} kernels, {len(record_claims)} claims")
    if not only:
        files["__init__.py"] = PACKAGE_INIT
        files[LEDGER] = codegen.ledger_source(claims)
    return files


def _is_generated(path: Path) -> bool:
    return path.suffix in (".py", ".md") and path.is_file()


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
        for path in sorted(directory.iterdir()):
            if _is_generated(path) and path.name not in files:
                problems.append(f"generated/{path.name}: not produced by any derivation\n")
    return problems


def write(directory: Path, files: dict[str, str], *, complete: bool) -> list[str]:
    """Write changed files atomically; remove generated files no derivation produces."""
    changed = []
    for name, content in sorted(files.items()):
        target = directory / name
        if target.exists() and target.read_text() == content:
            continue
        fd, tmp = tempfile.mkstemp(dir=directory, prefix=f".{name}.", suffix=".tmp")
        with os.fdopen(fd, "w") as handle:
            handle.write(content)
        os.replace(tmp, target)
        changed.append(name)
    if complete:
        for path in sorted(directory.iterdir()):
            if _is_generated(path) and path.name not in files:
                path.unlink()
                changed.append(f"{path.name} (removed)")
    return changed
