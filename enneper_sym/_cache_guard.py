"""Invalidate Numba's on-disk cache when a compiled function's *callees* change.

Numba keys a cached function on its own source file's stamp only: when a function in another
file that it calls changes (a regenerated kernel in ``generated/``, a helper in another
module), the stale machine code is loaded anyway. The integrators and the equation of
motion call across modules, so each guarded group records a digest of every source it
depends on next to its cache files; on import, a different digest removes the group's
cache files (they are recompiled on first use). Errors (read-only cache) are ignored: the
cache then behaves as Numba's own.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

import numba


def _digest(sources) -> str:
    h = hashlib.sha256(numba.__version__.encode())
    for path in sorted(set(Path(p).resolve() for p in sources)):
        h.update(str(path.name).encode())
        try:
            h.update(path.read_bytes())
        except OSError:
            h.update(b"<missing>")
    return h.hexdigest()


#: module name -> the source files its guard watches (read by tests/test_layers.py).
GUARDED: dict[str, set[Path]] = {}


def guard(name: str, dispatchers, sources) -> None:
    """Drop the cache files of the modules of ``dispatchers`` if ``sources`` changed."""
    for disp in dispatchers:
        GUARDED.setdefault(disp.py_func.__module__, set()).update(
            Path(p).resolve() for p in sources)
    digest = _digest(sources)
    by_dir: dict[Path, set[str]] = {}
    for disp in dispatchers:
        cache = getattr(disp, "_cache", None)
        path = getattr(cache, "_cache_path", None)
        if path is None:
            continue
        stem = Path(disp.py_func.__code__.co_filename).stem
        by_dir.setdefault(Path(path), set()).add(stem)
    for directory, stems in by_dir.items():
        stamp = directory / f"enneper_sym-{name}.deps"
        try:
            if stamp.read_text() == digest:
                continue
        except OSError:
            pass
        try:
            if directory.is_dir():
                for f in directory.iterdir():
                    if f.suffix in (".nbi", ".nbc") and f.name.split(".", 1)[0] in stems:
                        f.unlink(missing_ok=True)
            directory.mkdir(parents=True, exist_ok=True)
            stamp.write_text(digest)
        except OSError:
            pass


def dispatchers_of(*modules):
    """Every Numba dispatcher defined in ``modules`` (module-level names)."""
    from numba.core.registry import CPUDispatcher

    out = []
    for mod in modules:
        for value in vars(mod).values():
            if isinstance(value, CPUDispatcher) and value.py_func.__module__ == mod.__name__:
                out.append(value)
    return out


def generated_sources():
    """Every generated module (kernels and integrators): what a guarded caller may reach."""
    import enneper_sym.generated as generated

    here = Path(generated.__file__).parent
    return [*sorted(here.glob("*.py")), *sorted((here / "integrators").glob("*.py"))]
