"""Sweeps of a scene over a grid of parameter values, with no Python per point.

A :class:`Plan` is built once from one validated scene: every value of every axis is
validated (the scene with that value; the grid's corners too), and a point's inputs (its
initial state, effects, solver and time settings: one row of numbers, :data:`COLUMNS`) are
the base row with each axis's columns replaced. That composition is exact when each axis
changes its own columns: a key that is copied into one column (:data:`DIRECT`: the state,
the magnet's placement and frequency, tolerances, times) may be swept with any number of
others and with at most one key whose effect is derived (a sheet parameter: its inertia,
stiffness, damping); any other grid builds and validates each point's scene (slow, still
correct). The points are cut into chunks (:func:`chunk_size`, from the number of points
only, so that a resumed sweep finds the same chunks), and a chunk is integrated and
classified in one compiled parallel loop (:mod:`enneper_sym.sweep_kernel`; with
``sweep.settle`` a label-only point also stops on a periodic orbit): its tables of
the drive (one per distinct drive geometry and tolerance) and its output times are built
per chunk. Chunks run in this process (``workers = 1``, the loop using every core), in
local processes, or as tasks on a dask.distributed cluster; each finished chunk goes into a
:class:`chunks.Store`, so an interrupted sweep keeps what finished and ``resume`` picks it
up. Results come back in point order whatever finishes first.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import analysis, chunks, engine, equation, integrators, machine, preflight
from . import scene as scenes
from .scene import SceneError

# The row of numbers a point is run from.
_LAYOUT = (("y0", 2), ("elastic", 2), ("damping", 1), ("drive", len(equation.DRIVE_PARAMETERS)),
           ("drive_tolerance", 1), ("rtol", 1), ("atol", 1), ("max_steps", 1),
           ("duration", 1), ("transient", 1), ("output_step", 1), ("dt", 1))
COLUMNS: dict[str, slice] = {}
for _name, _width in _LAYOUT:
    _start = sum(s.stop - s.start for s in COLUMNS.values())
    COLUMNS[_name] = slice(_start, _start + _width)
WIDTH = sum(w for _, w in _LAYOUT)
_DRIVE = COLUMNS["drive"].start
#: Keys whose value is copied into one column of a point's row, and nothing else.
DIRECT = {"state.theta": COLUMNS["y0"].start, "state.omega": COLUMNS["y0"].start + 1,
          **{f"effects.magnet.{n}": _DRIVE + i for i, n in enumerate(equation.TORQUE_PARAMETERS)
             if n in scenes.SCHEMA["magnet"]},
          **{f"{section}.{key}": COLUMNS[key].start for section, key in (
              ("effects.magnet", "drive_tolerance"), ("solver", "rtol"), ("solver", "atol"),
              ("solver", "dt"), ("time", "duration"), ("time", "transient"),
              ("time", "output_step"))}}
#: What the table of a tabulated drive depends on: the drive's entries but f, the tolerance.
_GEOMETRY = np.r_[_DRIVE + 1:COLUMNS["drive"].stop, COLUMNS["drive_tolerance"].start]
# Chunks: at least MIN_CHUNKS of them (a progress bar, Ctrl-C between them), at most
# MAX_CHUNK points each (~0.1-1 s of work).
MIN_CHUNKS = 16
MAX_CHUNK = 256
# Points integrated to estimate a long sweep's time, and below which nothing is estimated.
CALIBRATION_POINTS = 8
ESTIMATE_FROM = 512
# Bytes the parent holds per point: the results (6 words), the phase diagram's image (1),
# the CSV rows in flight (streamed in blocks), the plan's rows for a grid that builds every
# point (WIDTH words, counted apart).
BYTES_PER_POINT = 8 * 16
CSV_BLOCK = 65536
REGIMES = ("failed", "bounded", "spinning")
#: The methods whose points can settle (sweep.settle): paused at each drive period exactly.
SETTLING_METHODS = ("dopri5", "dop853")


def parse_over(spec: str, source: str = "--over") -> tuple[str, np.ndarray]:
    """``section.key=START:STOP:N`` (START/STOP in SI or with units) -> (key, values)."""
    if "=" not in spec:
        raise SceneError(source, spec, "expected KEY=START:STOP:N")
    key, span = (s.strip() for s in spec.split("=", 1))
    parts = span.split(":")
    if len(parts) != 3:
        raise SceneError(source, key, f"expected START:STOP:N, got {span!r}")
    field_ = _field(key, source)
    start, stop = (_number(p, field_, key, source) for p in parts[:2])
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
    field_ = schema[path[-1]]
    if field_.kind != "quantity":
        raise SceneError(source, key, "not a scene key that takes a number")
    return field_


def _number(text, field_, key, source):
    text = text.strip()
    try:
        return float(text)
    except ValueError:
        return scenes.to_si(text, field_.unit, key, source)


def row_of(sc: scenes.Scene) -> np.ndarray:
    """A scene's row of numbers (:data:`COLUMNS`): what its run is computed from."""
    row = np.zeros(WIDTH)
    row[COLUMNS["y0"]] = sc.state["theta"], sc.state["omega"]
    row[COLUMNS["elastic"]] = sc.sheet.inertia, sc.sheet.stiffness
    if "damping" in sc.effects:
        row[COLUMNS["damping"]] = sc.sheet.damping
    magnet = sc.effects.get("magnet")
    if magnet is not None:
        row[COLUMNS["drive"]] = equation.drive_parameters(magnet["moment"],
                                                          **engine.drive_parameters(sc))
        row[COLUMNS["drive_tolerance"]] = magnet["drive_tolerance"]
    for key in ("rtol", "atol", "max_steps"):
        row[COLUMNS[key]] = sc.solver[key]
    row[COLUMNS["dt"]] = np.nan if sc.solver["dt"] is None else sc.solver["dt"]
    for key in ("duration", "transient", "output_step"):
        row[COLUMNS[key]] = sc.time[key]
    return row


@dataclass(frozen=True)
class Axis:
    key: str
    values: np.ndarray
    columns: np.ndarray  # the columns of a point's row this axis sets
    rows: np.ndarray     # their values, one row per axis value


@dataclass
class Plan:
    """A validated grid: what each chunk of points is run from (picklable, small)."""

    name: str
    over: tuple
    overrides: tuple
    axes: list
    base: np.ndarray     # the base scene's row
    method: str
    locking: bool        # the locking ratio asked for: every point runs to its end
    damping: bool
    drive: bool
    tabulated: bool
    snapshots: tuple
    settle: float = 0.0  # rad: label-only points stop on a periodic orbit (sweep_kernel)
    rows: np.ndarray | None = None  # every point's row, for a grid that is not composed
    notes: list = field(default_factory=list)

    @property
    def shape(self) -> tuple:
        return tuple(a.values.size for a in self.axes)

    @property
    def size(self) -> int:
        return int(np.prod(self.shape))

    @property
    def keys(self) -> list:
        return [a.key for a in self.axes]

    @property
    def chunk(self) -> int:
        return chunk_size(self.size)

    @property
    def chunks(self) -> int:
        return -(-self.size // self.chunk)

    def span(self, k: int) -> tuple[int, int]:
        return k * self.chunk, min(self.size, (k + 1) * self.chunk)

    def point_rows(self, index: np.ndarray) -> np.ndarray:
        """The rows of the points ``index`` (flat, in grid order)."""
        if self.rows is not None:
            return self.rows[index]
        rows = np.tile(self.base, (index.size, 1))
        for axis, sub in zip(self.axes, np.unravel_index(index, self.shape)):
            rows[:, axis.columns] = axis.rows[sub]
        return rows

    def values(self, index: np.ndarray) -> list[np.ndarray]:
        """The swept values of the points ``index``, one array per axis."""
        return [a.values[s] for a, s in zip(self.axes, np.unravel_index(index, self.shape))]

    def digest(self) -> str:
        """What a chunk's results depend on: the grid, the inputs, the compiled code."""
        from . import drive_table, sweep_kernel

        h = hashlib.sha256(json.dumps([self.name, self.over, self.overrides, self.method,
                                       self.locking, self.chunk, self.snapshots,
                                       self.settle]).encode())
        for array in [self.base] + [a.rows for a in self.axes] + (
                [] if self.rows is None else [self.rows]):
            h.update(np.ascontiguousarray(array).tobytes())
        for module in (sweep_kernel, drive_table, equation, analysis):
            h.update(Path(module.__file__).read_bytes())
        h.update(Path(integrators.module_of("pendulum").__file__).read_bytes())
        return h.hexdigest()[:32]


def chunk_size(points: int) -> int:
    return max(1, min(MAX_CHUNK, -(-points // MIN_CHUNKS)))


def plan(base: str, over, overrides=(), source: str = "--over") -> Plan:
    """Validate the grid: every axis value (and the corners) as a scene, before anything
    runs. Refusals are SceneErrors naming the key and the value."""
    specs = [parse_over(spec, source) for spec in over]
    keys = [k for k, _ in specs]
    if len(set(keys)) != len(keys):
        raise SceneError(source, keys[0], "a key is swept twice")
    label, text = scenes.locate(base)
    import tomllib

    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SceneError(label, "(syntax)", str(err))
    overrides = tuple(overrides)

    def load(sets):
        return scenes.validate(scenes.apply_overrides(raw, overrides + tuple(sets)), label)

    base_scene = load(())
    method = engine.method_of(base_scene)
    _check_method(base_scene, method, label)
    row0 = row_of(base_scene)
    axes, derived = [], []
    for key, values in specs:
        rows = np.empty((values.size, WIDTH))
        for j, value in enumerate(values):
            sc = _point(load, {key: value}, method)
            rows[j] = row_of(sc)
        changed = np.flatnonzero(np.any(_differs(rows, row0), axis=0))
        direct = DIRECT.get(key)
        if direct is None or not set(changed) <= {direct} \
                or not np.array_equal(rows[:, direct], values):
            derived.append(key)
        axes.append(Axis(key, values, changed, rows[:, changed]))
    name = base_scene.name
    p = Plan(name, tuple(over), overrides, axes, row0, method,
             bool(base_scene.sweep["locking"]) and "magnet" in base_scene.effects,
             "damping" in base_scene.effects, "magnet" in base_scene.effects,
             "magnet" in base_scene.effects
             and base_scene.effects["magnet"]["drive_model"] == "tabulated",
             tuple(base_scene.observables["snapshots"]), _settle(base_scene, method, label))
    if p.locking and base_scene.sweep["settle"] > 0:
        p.notes.append("sweep.settle has no effect with sweep.locking: every point runs to "
                       "its end")
    columns = [set(a.columns) for a in axes]
    overlap = any(columns[i] & columns[j] for i in range(len(axes))
                  for j in range(i + 1, len(axes)))
    if len(derived) > 1 or overlap:
        p.notes.append(f"the swept keys {', '.join(derived or keys)} act on the same inputs: "
                       f"each of the {p.size} points is built and validated as a scene")
        p.rows = np.empty((p.size, WIDTH))
        for i, point in enumerate(itertools.product(*(a.values for a in axes))):
            p.rows[i] = row_of(_point(load, dict(zip(keys, point)), method))
    else:  # cross-key constraints (ranges, the magnets apart, ...) at the extremes
        for corner in itertools.product(*({a.values[0], a.values[-1]} for a in axes)):
            _point(load, dict(zip(keys, corner)), method)
    return p


def _settle(sc, method, label) -> float:
    """The settle tolerance of a label-only driven sweep (0 otherwise); refused for a method
    other than the explicit pairs, which pause exactly at each drive period."""
    settle = sc.sweep["settle"]
    if settle > 0 and method not in SETTLING_METHODS:
        raise SceneError(label, "sweep.settle", f"needs an explicit pair "
                         f"({', '.join(SETTLING_METHODS)}), not {method}: set solver.method "
                         "or sweep.settle = 0")
    if sc.sweep["locking"] or "magnet" not in sc.effects:
        return 0.0
    return settle


def _differs(rows, row0):
    both_nan = np.isnan(rows) & np.isnan(row0)
    return (rows != row0) & ~both_nan


def _point(load, values: dict, method: str):
    """The scene at one grid point, validated; refusals name the point."""
    sets = [f"{k}={float(v)!r}" for k, v in values.items()]
    try:
        sc = load(sets)
    except SceneError as err:
        at = ", ".join(f"{k} = {v:g}" for k, v in values.items())
        raise SceneError(err.source, err.key, f"{err.reason} (at the grid point {at})") \
            from None
    if engine.method_of(sc) != method:
        raise SceneError(sc.source, "solver.method", f"auto chooses {engine.method_of(sc)} "
                         f"at {', '.join(sets)} but {method} elsewhere: one grid runs one "
                         "method, set solver.method")
    return sc


def _check_method(sc, method, label):
    from . import sweep_kernel

    if method not in sweep_kernel.KERNELS:
        raise SceneError(label, "solver.method", f"{method}: SciPy's Radau is stepped from "
                         "Python, not in the sweep's compiled loop: use sdirk4 (compiled, "
                         "L-stable) for a stiff grid")


# ---- running chunks -------------------------------------------------------------------

_TABLES: dict = {}  # drive tables built in this process, by geometry and tolerance


def _tables(plan: Plan, rows: np.ndarray):
    """(flat tables, starts, table of each point) for the tabulated drive of ``rows``."""
    keys, table_of = np.unique(rows[:, _GEOMETRY], axis=0, return_inverse=True)
    parts = []
    for key in keys:
        tag = key.tobytes()
        if tag not in _TABLES:
            drive = np.r_[0.0, key[:-1]]
            _TABLES[tag] = engine.tabulate(drive, float(key[-1])).array
        parts.append(_TABLES[tag])
    starts = np.cumsum([0] + [t.size for t in parts]).astype(np.int64)
    return np.concatenate(parts), starts, table_of.astype(np.int64).ravel()


def _output_times(plan: Plan, rows: np.ndarray):
    """(flat output times after the transient, starts, set of each point) for the
    locking ratio: each point's are those of its single run (engine.output_times)."""
    cols = [COLUMNS["duration"].start, COLUMNS["output_step"].start,
            COLUMNS["transient"].start]
    keys, which = np.unique(rows[:, cols], axis=0, return_inverse=True)
    parts = []
    for duration, step, transient in keys:
        t = engine.times_of(duration, step, plan.snapshots)
        parts.append(t[t >= transient])
    starts = np.cumsum([0] + [t.size for t in parts]).astype(np.int64)
    return np.concatenate(parts), starts, which.astype(np.int64).ravel()


def integrate(plan: Plan, index: np.ndarray) -> dict:
    """Results (RESULTS_INT, RESULTS_FLOAT arrays) of the points ``index``, in one call of
    the compiled parallel loop."""
    from . import sweep_kernel

    rows = plan.point_rows(np.asarray(index))
    n = rows.shape[0]

    def col(name, dtype=np.float64):
        return np.ascontiguousarray(rows[:, COLUMNS[name]], dtype=dtype)

    drive = col("drive") if plan.drive and not plan.tabulated else None
    f = rows[:, _DRIVE].copy() if plan.drive else np.full(n, np.nan)
    tables, starts, table_of = (_tables(plan, rows) if plan.tabulated
                                else (None, np.empty(0, np.int64), np.empty(0, np.int64)))
    t_evals, t_starts, t_of = (_output_times(plan, rows) if plan.locking
                               else (np.empty(0), np.empty(0, np.int64),
                                     np.empty(0, np.int64)))
    spec = integrators.SYSTEMS["pendulum"].events[engine.REGIME_EVENT]
    ev = np.array(spec, dtype=np.float64).reshape(3, 1)
    stop = 0 if plan.locking else analysis.SPINNING_CROSSINGS
    out_i = np.zeros((n, len(sweep_kernel.RESULTS_INT)), dtype=np.int64)
    out_f = np.zeros((n, len(sweep_kernel.RESULTS_FLOAT)))
    points = (col("y0"), col("elastic"), col("damping") if plan.damping else None, drive,
              tables, starts, table_of, f, col("rtol").ravel(), col("atol").ravel(),
              col("max_steps", np.int64).ravel(), col("duration").ravel(),
              col("transient").ravel(), col("dt").ravel())
    setup = (stop, ev, t_evals, t_starts, t_of, plan.locking, float(plan.settle))
    sweep_kernel.KERNELS[plan.method](integrators.TABLEAUS[plan.method], points, setup, out_i,
                                      out_f)
    out = {name: out_i[:, k] for k, name in enumerate(sweep_kernel.RESULTS_INT)}
    out.update({name: out_f[:, k] for k, name in enumerate(sweep_kernel.RESULTS_FLOAT)})
    return out


def run_chunk(plan: Plan, k: int) -> tuple[int, dict]:
    """Chunk k's results; a failure of its inputs (a drive table) is recorded in its rows,
    not raised, so the sweep goes on."""
    start, stop = plan.span(k)
    try:
        return k, integrate(plan, np.arange(start, stop))
    except Exception as err:  # noqa: BLE001 (any failure of one chunk is its rows' failure)
        return k, {"error": f"{type(err).__name__}: {err}", "points": stop - start}


def run(plan: Plan, *, workers: int = 1, scheduler: str | None = None,
        store=None, resume: bool = False, progress: bool = True) -> "Result":
    """Run every chunk not already in the store (a :class:`chunks.Store`), in this process
    (``workers = 1``), in local processes or on a dask cluster; Ctrl-C raises
    :class:`chunks.Interrupted` after stopping the workers (what finished is in the store)."""
    from tqdm import tqdm

    finished = store.finished(resume) if store is not None else set()
    parts = {}
    try:
        if store is not None:
            store.start(resume)
        parts.update({k: store.load(k) for k in finished})
    except KeyboardInterrupt:
        raise chunks.Interrupted(len(parts), plan.chunks, store.folder) from None
    pending = [k for k in range(plan.chunks) if k not in finished]
    bar = tqdm(total=plan.size, disable=not progress, unit="point", desc="sweep",
               initial=sum(np.subtract(*plan.span(k)[::-1]) for k in finished))

    def done(k, part):
        parts[k] = part
        if store is not None:
            store.save(k, part)
        bar.update(np.subtract(*plan.span(k)[::-1]))

    try:
        chunks.execute(run_chunk, plan, pending, done, workers, scheduler)
    except KeyboardInterrupt:
        raise chunks.Interrupted(len(parts), plan.chunks, store and store.folder) from None
    finally:
        bar.close()
    return Result.of(plan, parts)


def estimate(plan: Plan, cores: int) -> tuple[float, int]:
    """(seconds, bytes) of the sweep: a few points spread over the grid timed on one core
    (after a first untimed pass: compiling or loading the loop, their drive tables), the
    drive tables the grid needs, the memory of the parent."""
    need = plan.size * BYTES_PER_POINT + (0 if plan.rows is None else plan.rows.nbytes)
    if plan.size < ESTIMATE_FROM:
        return 0.0, need
    import numba

    sample = np.unique(np.linspace(0, plan.size - 1, CALIBRATION_POINTS).astype(np.int64))
    integrate(plan, sample)
    threads = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        start = time.perf_counter()
        integrate(plan, sample)
        per_point = (time.perf_counter() - start) / sample.size
    finally:
        numba.set_num_threads(threads)
    seconds = plan.size * per_point / max(1, cores)
    if plan.tabulated:  # one table per distinct geometry, built serially in each chunk
        tables = int(np.prod([a.values.size for a in plan.axes
                              if set(a.columns) & set(_GEOMETRY.tolist())]))
        start = time.perf_counter()
        engine.tabulate(plan.base[COLUMNS["drive"]], plan.base[COLUMNS["drive_tolerance"]][0])
        seconds += tables * (time.perf_counter() - start)
    return seconds, need


def check_estimate(plan: Plan, cores: int) -> list[str]:
    """Refuse a sweep the machine cannot hold; a note with the time of a long one."""
    seconds, need = estimate(plan, cores)
    limit = machine.memory_limit()
    if need > limit:
        raise SceneError("--over", " ".join(plan.over), f"{plan.size:.3g} points, "
                         f"~{machine.gigabytes(need)} to hold, above the limit "
                         f"{machine.gigabytes(limit)} (half the memory available now): "
                         "fewer points")
    if seconds > preflight.LONG_RUN_S:
        return [f"estimated {preflight.duration_text(seconds)} for {plan.size:.3g} points "
                f"on {cores} core{'s' * (cores > 1)} (~{machine.gigabytes(need)}); Ctrl-C "
                "keeps the finished chunks, --resume continues"]
    return []


@dataclass
class Result:
    """Every point's results, in grid order."""

    plan: Plan
    status: np.ndarray
    nfev: np.ndarray
    nsteps: np.ndarray
    crossings: np.ndarray
    t_end: np.ndarray
    locking_ratio: np.ndarray
    errors: dict  # point index where a chunk's failure starts -> (points, message)

    @classmethod
    def of(cls, plan: Plan, parts: dict) -> "Result":
        n = plan.size
        out = dict(status=np.zeros(n, np.int64), nfev=np.zeros(n, np.int64),
                   nsteps=np.zeros(n, np.int64), crossings=np.zeros(n, np.int64),
                   t_end=np.full(n, np.nan), locking_ratio=np.full(n, np.nan))
        errors = {}
        for k, part in parts.items():
            start, stop = plan.span(k)
            if "error" in part:
                out["status"][start:stop] = CHUNK_FAILED
                errors[start] = (stop - start, part["error"])
                continue
            for name, values in out.items():
                values[start:stop] = part[name]
        return cls(plan, errors=errors, **out)

    @property
    def regime(self) -> np.ndarray:
        """0 failed, 1 bounded, 2 spinning (names in REGIMES)."""
        spinning = self.crossings >= analysis.SPINNING_CROSSINGS
        return np.where(self.status < 0, 0, np.where(spinning, 2, 1))

    @property
    def failed(self) -> int:
        return int(np.count_nonzero(self.status < 0))

    def note(self, i: int) -> str:
        status = int(self.status[i])
        if status == CHUNK_FAILED:
            start = max(s for s in self.errors if s <= i)
            return self.errors[start][1]
        if status < 0:
            return integrators.MESSAGES[status]
        if self.plan.locking and np.isnan(self.locking_ratio[i]):
            return (f"no locking ratio: fewer than {analysis.MIN_SAMPLES} samples after the "
                    "transient")
        return ""

    FIELDS = ("regime", "locking_ratio", "locking_fraction", "crossings", "t_end", "status",
              "nfev", "note")

    def rows(self, start: int = 0, stop: int | None = None) -> list[dict]:
        """Table rows (swept values, then FIELDS) of the points start..stop."""
        stop = self.plan.size if stop is None else stop
        index = np.arange(start, stop)
        values = self.plan.values(index)
        regime = self.regime
        out = []
        for j, i in enumerate(index):
            ratio = self.locking_ratio[i]
            row = {key: float(v[j]) for key, v in zip(self.plan.keys, values)}
            row.update(regime=REGIMES[regime[i]],
                       locking_ratio=None if np.isnan(ratio) else float(ratio),
                       locking_fraction=(None if np.isnan(ratio)
                                         else str(analysis.locking_fraction(ratio))),
                       crossings=int(self.crossings[i]), t_end=float(self.t_end[i]),
                       status=int(self.status[i]), nfev=int(self.nfev[i]), note=self.note(i))
            out.append(row)
        return out


#: The status of the points of a chunk whose inputs failed (see run_chunk).
CHUNK_FAILED = -100
