"""The code generator's options on the geometry kernels: time and error of each emission.

The geometry derivation (order 1) is emitted with ``derive.codegen.module_source(...,
config)`` into a temporary directory, once per row of :data:`OPTIONS` (the shipped options
with some changed), each imported as a module; the array loops of a few kernels run on the
same random points into a preallocated output (no wrapper). Time is the minimum over
repeats (wall clock), the first call (compile) reported apart; the error is the max
|difference| from the shipped module (``generated/geometry_n1``) relative to max |value|.
"""

from __future__ import annotations

import importlib.util
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from enneper_sym.bench.workprecision import best_time

KERNELS = (("surface_rigid", 3), ("curvatures", 4), ("second_fundamental_form", 3))
QUICK_KERNELS = KERNELS[:1]  # the one the unit phases change most (each compile ~2-5 s)
#: (label, changes to the shipped CodegenConfig)
OPTIONS = (
    ("shipped: unit phases, parallel spans", {}),
    ("unit phases, parallel spans, no fused multiply-adds", dict(contract=False)),
    ("unit phases, spans on one thread", dict(array_loops="spans")),
    ("libm per angle combination, spans on one thread", dict(unit_phases=(),
                                                             array_loops="spans")),
    ("libm per angle combination, plain loop (the emission before)",
     dict(unit_phases=(), array_loops="plain")),
    ("plain loop, cse off", dict(unit_phases=(), array_loops="plain", cse=False)),
    ("plain loop, fastmath on", dict(unit_phases=(), array_loops="plain", fastmath=True,
                                     contract=False)),
)
QUICK_OPTIONS = (OPTIONS[0], OPTIONS[4])  # the shipped emission and the one before


def _import(path: Path, name: str):
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def run(points=10**6, repeats=3, seed=0, quick=False):
    from enneper_sym.derive import codegen
    from enneper_sym.derive import geometry as derivation
    from enneper_sym.generated import geometry_n1 as shipped

    from enneper_sym.bench.kernels import sample_points

    record = derivation.derive(1)
    kernels = QUICK_KERNELS if quick else KERNELS
    r, phi, theta, c, R = sample_points(points, seed)
    expected = {}
    for name, width in kernels:
        out = np.empty((points, width))
        getattr(shipped, f"{name}_array")(r, phi, theta, c, R, out)
        expected[name] = out
    rows = []
    with tempfile.TemporaryDirectory(prefix="enneper-codegen-") as tmp:
        for k, (label, changes) in enumerate(QUICK_OPTIONS if quick else OPTIONS):
            config = replace(codegen.config_for(record), **changes)
            modname = f"_bench_geometry_option{k}"
            source = codegen.module_source(record, "derive/geometry.py (bench)", {}, config)
            path = Path(tmp) / f"{modname}.py"
            path.write_text(source)
            module = _import(path, modname)
            try:
                for name, width in kernels:
                    out = np.empty((points, width))
                    fn = getattr(module, f"{name}_array")
                    first, best, _ = best_time(lambda: fn(r, phi, theta, c, R, out), repeats)
                    ref = expected[name]
                    err = float(np.max(np.abs(out - ref)) / np.max(np.abs(ref)))
                    rows.append(dict(options=label, config=str(config), kernel=name,
                                     points=points, first_s=first, time_s=best,
                                     compile_s=max(0.0, first - best), rel_err=err,
                                     source_chars=len(source)))
            finally:
                sys.modules.pop(modname, None)
    return rows
