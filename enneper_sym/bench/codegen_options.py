"""The code generator's options, CSE on/off and fastmath on/off: time and error.

The geometry derivation (order 1) is emitted four times into a temporary directory with
``derive.codegen.module_source(..., CodegenConfig(cse=..., fastmath=...))``, each imported as
a module; the
array loops of a few kernels run on the same random points. Time is the minimum over
repeats, the first call (compile) reported apart; the error is the max |difference| from the
shipped module (``generated/geometry_n1``, CSE on, fastmath off) relative to max |value|.
"""

from __future__ import annotations

import importlib.util
import sys
import tempfile
from pathlib import Path

import numpy as np

from enneper_sym.bench.workprecision import best_time

KERNELS = (("surface_rigid", 3), ("curvatures", 4), ("second_fundamental_form", 3))
OPTIONS = tuple((cse, fm) for cse in (True, False) for fm in (False, True))


def _import(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def run(points=10**6, repeats=3, seed=0):
    from enneper_sym.derive import codegen
    from enneper_sym.derive import geometry as derivation
    from enneper_sym.generated import geometry_n1 as shipped

    from enneper_sym.bench.kernels import sample_points

    record = derivation.derive(1)
    r, phi, theta, c, R = sample_points(points, seed)
    cc, RR = np.full(points, c), np.full(points, R)
    expected = {}
    for name, width in KERNELS:
        out = np.empty((points, width))
        getattr(shipped, f"{name}_array")(r, phi, theta, cc, RR, out)
        expected[name] = out
    rows = []
    with tempfile.TemporaryDirectory(prefix="enneper-codegen-") as tmp:
        for cse, fastmath in OPTIONS:
            label = f"cse={'on' if cse else 'off'}, fastmath={'on' if fastmath else 'off'}"
            modname = f"_bench_geometry_cse{int(cse)}_fm{int(fastmath)}"
            source = codegen.module_source(record, "derive/geometry.py (bench)", {},
                                           codegen.CodegenConfig(cse=cse, fastmath=fastmath))
            path = Path(tmp) / f"{modname}.py"
            path.write_text(source)
            module = _import(path, modname)
            try:
                for name, width in KERNELS:
                    out = np.empty((points, width))
                    fn = getattr(module, f"{name}_array")
                    first, best, _ = best_time(lambda: fn(r, phi, theta, cc, RR, out), repeats)
                    ref = expected[name]
                    err = float(np.max(np.abs(out - ref)) / np.max(np.abs(ref)))
                    rows.append(dict(options=label, cse=cse, fastmath=fastmath, kernel=name,
                                     points=points, first_s=first, time_s=best,
                                     compile_s=max(0.0, first - best), rel_err=err,
                                     source_chars=len(source)))
            finally:
                sys.modules.pop(modname, None)
    return rows
