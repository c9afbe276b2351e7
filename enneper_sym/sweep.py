"""Sweeps of a scene over a grid of parameter values, in parallel.

Every point's scene is built and validated before anything runs. Points are cut into
chunks; chunks run in local processes, or as tasks on a dask.distributed cluster with
``scheduler``. Rows come back in point order whatever finishes first, so a table does not
depend on how it was computed.
"""

from __future__ import annotations

import itertools
import os

import numpy as np

from . import scene as scenes
from .scene import SceneError


def parse_over(spec: str, source: str = "--over") -> tuple[str, np.ndarray]:
    """``section.key=START:STOP:N`` (START/STOP in SI or with units) -> (key, values)."""
    if "=" not in spec:
        raise SceneError(source, spec, "expected KEY=START:STOP:N")
    key, span = (s.strip() for s in spec.split("=", 1))
    parts = span.split(":")
    if len(parts) != 3:
        raise SceneError(source, key, f"expected START:STOP:N, got {span!r}")
    field = _field(key, source)
    start, stop = (_number(p, field, key, source) for p in parts[:2])
    try:
        n = int(parts[2])
    except ValueError:
        n = 0
    if n < 1:
        raise SceneError(source, key, f"N must be a positive integer, got {parts[2]!r}")
    return key, _decimal_grid(start, stop, n)


def _decimal_grid(start: float, stop: float, n: int) -> np.ndarray:
    """N points from START to STOP, each the float nearest the decimal grid point asked for
    (computed in decimal from the endpoints' shortest representations: 4 cm:7 cm:7 gives
    0.055, where float arithmetic gives 0.05500000000000001)."""
    from decimal import Decimal

    a, b = Decimal(repr(start)), Decimal(repr(stop))
    if n == 1:
        return np.array([start])
    return np.array([float(a + (b - a) * i / (n - 1)) for i in range(n)])


def _field(key: str, source: str):
    path = key.split(".")
    section = path[1] if path[0] == "effects" and len(path) == 3 else path[0]
    schema = scenes.SCHEMA.get(section)
    if schema is None or path[-1] not in schema or len(path) not in (2, 3):
        raise SceneError(source, key, "not a scene key that takes a number")
    field = schema[path[-1]]
    if field.kind != "quantity":
        raise SceneError(source, key, "not a scene key that takes a number")
    return field


def _number(text, field, key, source):
    text = text.strip()
    try:
        return float(text)
    except ValueError:
        return scenes.to_si(text, field.unit, key, source)


def grid(base: str, over: list[str], overrides=()) -> tuple[list[str], list[dict], list]:
    """(swept keys, one dict of values a point, one validated Scene a point)."""
    axes = [parse_over(spec) for spec in over]
    keys = [k for k, _ in axes]
    if len(set(keys)) != len(keys):
        raise SceneError("--over", keys[0], "a key is swept twice")
    points, built = [], []
    source, text = scenes.locate(base)
    for values in itertools.product(*(v for _, v in axes)):
        point = dict(zip(keys, (float(v) for v in values)))
        sets = list(overrides) + [f"{k}={v!r}" for k, v in point.items()]
        points.append(point)
        built.append(scenes.load(base, sets))
    return keys, points, built


def run_chunk(chunk):
    """Simulate a list of (index, Scene); return [(index, result fields)]."""
    from . import engine

    rows = []
    for index, scene in chunk:
        run = engine.simulate(scene)
        summary = run.summary()
        rows.append((index, {
            "regime": summary["regime"] if run.solution.success else "failed",
            "locking_ratio": summary["locking_ratio"],
            "max_abs_theta": summary["max_abs_theta"],
            "final_theta": summary["final_theta"],
            "status": run.solution.status,
        }))
    return rows


def _chunks(built, size):
    indexed = list(enumerate(built))
    return [indexed[i:i + size] for i in range(0, len(indexed), size)]


def run(keys, points, built, *, workers=None, scheduler=None, progress=True):
    """Rows (swept values + results) in point order."""
    from tqdm import tqdm

    workers = workers or os.cpu_count() or 1
    chunks = _chunks(built, max(1, len(built) // (8 * workers)))
    results = {}
    bar = tqdm(total=len(built), disable=not progress, unit="point", desc="sweep")
    if scheduler is not None:
        from distributed import Client, as_completed

        with Client(scheduler) as client:
            for future in as_completed(client.map(run_chunk, chunks, pure=False)):
                part = future.result()
                results.update(part)
                bar.update(len(part))
    elif workers == 1:
        for chunk in chunks:
            part = run_chunk(chunk)
            results.update(part)
            bar.update(len(part))
    else:
        import multiprocessing
        from concurrent.futures import ProcessPoolExecutor, as_completed

        context = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(workers, mp_context=context) as pool:
            for future in as_completed([pool.submit(run_chunk, c) for c in chunks]):
                part = future.result()
                results.update(part)
                bar.update(len(part))
    bar.close()
    return [{**points[i], **results[i]} for i in range(len(points))]
