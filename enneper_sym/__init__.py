"""enneper-sym: the Bonnet zero mode of Enneper non-Euclidean plates as verified kernels.

Importing the package is cheap: submodules (``geometry``, ...) load their kernels on use.
"""

__version__ = "0.1.0"


def _numba_cache():
    import sys

    from ._cache_dir import ensure

    note = ensure()
    if note:
        print(f"enneper-sym: note: {note}", file=sys.stderr)


_numba_cache()
