"""One compiled integrator library for every generated system, and `solve`, its Python front.

The loops live once, in :mod:`.template` (bound there to a toy system); ``enneper-sym
regenerate`` emits one module per system into ``generated/integrators/`` (see
``derive/integrators.py``), and ``solve(method, y0, t_span, args, system=...)`` runs them.

Methods (``solve(method=...)``):

=============  ===========================================================  ===========
name           method                                                        dense order
=============  ===========================================================  ===========
``dopri5``     adaptive Dormand-Prince 5(4) (alias ``RK45``)                 4
``dop853``     adaptive Hairer DOP853, 8(5,3) (alias ``DOP853``)             7
``rk4``        classical RK4, fixed step ``dt``                              3 (Hermite)
``verlet``     velocity Verlet, symplectic, fixed step ``dt``                3 (Hermite)
``yoshida4``   Forest-Ruth / Yoshida 4th order, symplectic (``symplectic``)  3 (Hermite)
``sdirk4``     adaptive L-stable SDIRK 4(3), implicit, for stiff systems     3 (Hermite)
``radau``      SciPy's Radau IIA (order 5), implicit, stepped from Python    SciPy's
=============  ===========================================================  ===========

The symplectic methods are for conservative systems (acceleration from positions alone):
they refuse damping and the drive. ``SaveAt(interpolant="hermite")`` serves the outputs
and events of dopri5/dop853 from the cubic Hermite interpolant (no extra evaluations)
instead of their own continuous extension.

Each compiled loop is one module-level ``@numba.njit(cache=True)`` function per system
module; it compiles once per combination of argument types (for the pendulum: per
combination of present/absent effects, see :mod:`enneper_sym.equation`) and is loaded from
Numba's on-disk cache afterwards.
"""

from __future__ import annotations

import functools
import importlib
import math
from dataclasses import dataclass, field

import numba
import numpy as np

from . import _core
from ._tableaus import DOP853, DOPRI5, RK4, SDIRK4, VERLET, YOSHIDA4
from .systems import SYSTEMS

METHODS = ("dopri5", "dop853", "rk4", "verlet", "yoshida4", "sdirk4", "radau")
ALIASES = {"RK45": "dopri5", "DOP853": "dop853", "RK4": "rk4", "Radau": "radau",
           "symplectic": "yoshida4"}
ADAPTIVE = ("dopri5", "dop853", "sdirk4", "radau")
FIXED = ("rk4", "verlet", "yoshida4")
SYMPLECTIC = ("verlet", "yoshida4")
IMPLICIT = ("sdirk4", "radau")
TABLEAUS = {"dopri5": DOPRI5, "dop853": DOP853, "rk4": RK4, "sdirk4": SDIRK4,
            "verlet": VERLET, "yoshida4": YOSHIDA4}
INTERPOLANTS = ("native", "hermite")
_EMPTY = np.empty(0)
PAUSES = 100  # progress updates over a run

STATUS_SUCCESS = _core.STATUS_SUCCESS
STATUS_EVENT = _core.STATUS_EVENT
STATUS_MAX_STEPS = _core.STATUS_MAX_STEPS
STATUS_STEP_UNDERFLOW = _core.STATUS_STEP_UNDERFLOW
STATUS_NONFINITE = _core.STATUS_NONFINITE
STATUS_NEWTON = _core.STATUS_NEWTON
STATUS_SOLVER_FAILED = -5
MESSAGES = {
    STATUS_SUCCESS: "The solver successfully reached the end of the integration interval.",
    STATUS_EVENT: "A terminal event occurred: stopped there, before the end of the interval.",
    STATUS_MAX_STEPS: "Too many steps: max_steps reached before the end of the interval.",
    STATUS_STEP_UNDERFLOW: "Required step size is less than spacing between numbers.",
    STATUS_NONFINITE: "The state or its derivative became non-finite (inf or NaN).",
    STATUS_NEWTON: "The implicit stages' Newton iteration did not converge, even at "
                   "small steps.",
    STATUS_SOLVER_FAILED: "SciPy's Radau failed:",
}


def canonical(method: str) -> str:
    """The method's name in METHODS (aliases resolved), or ValueError."""
    name = ALIASES.get(method, method)
    if name not in METHODS:
        raise ValueError(f"unknown method {method!r}; choose one of {METHODS} "
                         f"(aliases {sorted(ALIASES)})")
    return name


@dataclass
class Solution:
    """Result in the spirit of scipy's ``OdeResult``.

    ``y`` has shape (N, n), one row per state component (``system.state``).
    ``t_events[i]`` / ``y_events[i]`` (shape (m, N)) / ``direction_events[i]`` belong to
    ``events[i]``. ``t_final``, ``y_final``: where the integration stopped (t1 on success,
    the terminal event with status 2).
    """

    t: np.ndarray
    y: np.ndarray
    status: int
    message: str
    nfev: int
    nsteps: int
    nrejected: int
    method: str
    events: tuple = ()
    t_events: list = field(default_factory=list)
    y_events: list = field(default_factory=list)
    direction_events: list = field(default_factory=list)
    t_final: float = np.nan
    y_final: np.ndarray | None = None
    njev: int = 0
    nlu: int = 0
    system: str = "pendulum"
    balance: dict = field(default_factory=dict)  # a scheme's energy-balance terms, if any

    @property
    def success(self) -> bool:
        return self.status >= 0

    def __getitem__(self, key):  # dict-like access, as OdeResult allows
        return getattr(self, key)


def _number(name, value, *, low=None, strict=False, allow_inf=False):
    try:
        value = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if math.isnan(value) or (math.isinf(value) and not allow_inf):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if low is not None and (value < low or (strict and value == low)):
        raise ValueError(f"{name} must be {'>' if strict else '>='} {low:g}, got {value!r}")
    return value


@dataclass(frozen=True)
class StepControl:
    """Step-size control of the adaptive methods (validated here, not in the loops)."""

    rtol: float = 1e-6
    atol: float = 1e-9
    first_step: float | None = None  # None: Hairer's HINIT chooses
    max_step: float = math.inf
    pi_beta: float = 0.0  # 0: SciPy's elementary controller; Hairer's DOPRI5 uses 0.04

    def __post_init__(self):
        _number("rtol", self.rtol, low=0, strict=True)
        _number("atol", self.atol, low=0)
        if self.first_step is not None:
            _number("first_step", self.first_step, low=0, strict=True)
        _number("max_step", self.max_step, low=0, strict=True, allow_inf=True)
        _number("pi_beta", self.pi_beta, low=0)

    def record(self, module, max_steps: int):
        return module.Control(float(self.rtol), float(self.atol), 0.0, float(self.max_step),
                              float(self.pi_beta), int(max_steps))


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _unsorted_or_nonfinite(t):
    """0 if ``t`` is finite and non-decreasing, 1 at a non-finite entry, 2 at a decrease:
    one compiled pass (validating a thousand output times in NumPy costs a short run's
    loop several microseconds in temporaries)."""
    for i in range(t.shape[0]):
        if not math.isfinite(t[i]):
            return 1
        if i > 0 and t[i] < t[i - 1]:
            return 2
    return 0


@functools.lru_cache(maxsize=256)
def _step_control(rtol, atol, first_step, max_step, pi_beta) -> StepControl:
    """The StepControl of solve's keywords (validated once per distinct set)."""
    given = dict(rtol=rtol, atol=atol, first_step=first_step, max_step=max_step,
                 pi_beta=pi_beta)
    return StepControl(**{k: v for k, v in given.items() if v is not None})


@dataclass(frozen=True)
class SaveAt:
    """What a run keeps: the state at times ``t`` (sorted), or every step (``t=None``);
    ``interpolant``: "native" (the method's own dense output) or "hermite" (cubic, from
    the step's end values and derivatives; no extra evaluations)."""

    t: np.ndarray | None = None
    interpolant: str = "native"

    def __post_init__(self):
        if self.interpolant not in INTERPOLANTS:
            raise ValueError(f"interpolant must be one of {INTERPOLANTS}, got "
                             f"{self.interpolant!r}")
        if self.t is not None:
            t = np.ascontiguousarray(self.t, dtype=np.float64)
            if t.ndim != 1:
                raise ValueError(f"t_eval must be 1-D, got shape {t.shape}")
            flaw = _unsorted_or_nonfinite(t)
            if flaw:
                raise ValueError("t_eval must be finite" if flaw == 1
                                 else "t_eval must be sorted and inside t_span")
            object.__setattr__(self, "t", t)

    def check_within(self, t0, t1):
        if self.t is not None and self.t.size and (self.t[0] < t0 or self.t[-1] > t1):
            raise ValueError("t_eval must be sorted and inside t_span")

    def record(self, module, after=None):
        """The loop's Save record; ``after``: keep only the times after it (a resumed run)."""
        if self.t is None:
            t = _EMPTY
        elif after is None:
            t = self.t
        else:
            t = np.ascontiguousarray(self.t[np.searchsorted(self.t, after, side="right"):])
        return module.Save(t, self.t is None, self.interpolant == "native")


_LOADED: dict = {}


def module_of(system: str):
    """The compiled module integrating ``system``, its Numba cache guarded on first use.

    Its loops call the system's right-hand side in another file: if that (or any
    generated module) changed since the cache was written, the cache is dropped.
    """
    if system not in SYSTEMS:
        raise ValueError(f"unknown system {system!r}; known: {sorted(SYSTEMS)}")
    if system not in _LOADED:
        import inspect
        from pathlib import Path

        from enneper_sym import _cache_guard

        module = importlib.import_module(SYSTEMS[system].module)
        here = Path(__file__).parent
        sources = [module.__file__, inspect.getfile(module.rhs.py_func), here / "_core.py",
                   here / "_tableaus.py", *_cache_guard.generated_sources()]
        _cache_guard.guard(f"integrators-{system}", _cache_guard.dispatchers_of(module),
                           sources)
        _LOADED[system] = module
    return _LOADED[system]


@dataclass(frozen=True)
class Terminal:
    """Stop the run at the ``count``-th occurrence of an event at a time >= ``after``
    (status 2, at the event). SciPy's ``terminal`` events are ``Terminal(1)``."""

    count: int = 1
    after: float = -math.inf

    def __post_init__(self):
        if isinstance(self.count, bool) or not isinstance(self.count, (int, np.integer)) \
                or self.count < 1:
            raise ValueError(f"a terminal event's count must be an integer >= 1, got "
                             f"{self.count!r}")
        _number("a terminal event's after", self.after, allow_inf=True)


_EVENTS: dict = {}


def events_record(module, spec, names, terminal=None, seen=None):
    """The loop's Events record for these event names of ``spec`` (a System).

    ``terminal``: {name: Terminal}; ``seen``: {name: occurrences at t >= after already
    counted} (a resumed run needs only the rest). Without terminal events the record is
    built once per system and names.
    """
    if not terminal:
        key = (spec.name, tuple(names))
        if key not in _EVENTS:
            _EVENTS[key] = _events(module, spec, names, {}, {})
        return _EVENTS[key]
    return _events(module, spec, names, terminal, seen or {})


def _events(module, spec, names, terminal, seen):
    unknown = [e for e in names if e not in spec.events]
    unknown += [e for e in terminal if e not in names]
    if unknown:
        raise ValueError(f"unknown events {unknown}; the {spec.name} system's events are "
                         f"{tuple(spec.events)} (a terminal event must be among `events`)")
    rows = [spec.events[e] for e in names]
    stops = [terminal.get(e) for e in names]
    return module.Events(
        np.array([r[0] for r in rows], dtype=np.int64),
        np.array([r[1] for r in rows], dtype=np.float64),
        np.array([r[2] for r in rows], dtype=np.float64),
        np.array([0 if s is None else s.count - seen.get(e, 0)
                  for e, s in zip(names, stops)], dtype=np.int64),
        np.array([-math.inf if s is None else float(s.after) for s in stops],
                 dtype=np.float64))


def solve(method, y0, t_span, args, *, system="pendulum", save=None, t_eval=None,
          control=None, rtol=None, atol=None, first_step=None, max_step=None, pi_beta=None,
          dt=None, events=(), terminal=None, max_steps=10_000_000,
          progress=False) -> Solution:
    """Integrate ``system`` with parameters ``args`` from y0 over t_span by ``method``.

    save: a :class:`SaveAt` (or ``t_eval``, the output times; neither: every accepted step
    with t0). control: a :class:`StepControl` for the adaptive methods (or its fields as
    keywords). dt: the largest step of the fixed-step methods (the interval is cut into
    ceil((t1 - t0)/dt) equal steps). events: names from the system's events. terminal:
    {event name: :class:`Terminal`}, the events that end the run (status 2). max_steps:
    the run stops with status -1 after that many accepted steps. progress: show a progress
    bar (simulated time) on the terminal.

    Invalid arguments raise ValueError before anything runs; failures during the run are
    returned as a negative ``status`` with a ``message``.
    """
    method = canonical(method)
    module = module_of(system)
    spec = SYSTEMS[system]
    args = spec.check(args)
    if method in SYMPLECTIC and not spec.conservative(args):
        raise ValueError(f"{method} is symplectic: it integrates conservative systems only "
                         "(no damping, no drive)")
    y0 = np.ascontiguousarray(np.asarray(y0, dtype=np.float64))
    if y0.shape != (spec.size,):
        raise ValueError(f"y0 must be {spec.state}, got shape {y0.shape}")
    t0, t1 = map(float, t_span)
    if not (math.isfinite(t0) and math.isfinite(t1) and t1 > t0):
        raise ValueError(f"t_span must be finite with t1 > t0, got {t_span}")
    if save is None:
        save = SaveAt(t=t_eval)
    elif t_eval is not None:
        raise ValueError("give save or t_eval, not both")
    save.check_within(t0, t1)
    names = tuple(events)
    terminal = dict(terminal) if terminal else {}
    if terminal and not all(isinstance(v, Terminal) for v in terminal.values()):
        raise ValueError("terminal must map event names to Terminal(count, after)")
    ev = events_record(module, spec, names, terminal)
    max_steps = int(max_steps)
    if max_steps < 1:
        raise ValueError("max_steps must be >= 1")
    keywords = (rtol, atol, first_step, max_step, pi_beta)
    if method in ADAPTIVE:
        if control is None:
            try:
                control = _step_control(*keywords)
            except TypeError:  # an unhashable keyword: StepControl says what is wrong
                control = _step_control.__wrapped__(*keywords)
        elif any(v is not None for v in keywords):
            raise ValueError("give control or its fields as keywords, not both")
    elif dt is None or not dt > 0 or not math.isfinite(dt):
        raise ValueError(f"{method} is a fixed-step method: give dt > 0")
    run = _Run(method, module, spec, args, y0, t0, t1, save, control, dt, ev, max_steps,
               names, terminal)
    if method == "radau":
        from .radau import solve_radau

        result, message = solve_radau(run, _bar(progress, t0, t1))
        return _solution(result, method, system, names, message)
    return _solution(run.compiled(progress), method, system, names)


@dataclass
class _Run:
    """One call of solve, resumable at pauses for a progress bar."""

    method: str
    module: object
    spec: object
    args: object
    y0: np.ndarray
    t0: float
    t1: float
    save: SaveAt
    control: StepControl | None
    dt: float | None
    events: object
    max_steps: int
    names: tuple = ()
    terminal: dict = field(default_factory=dict)

    def remaining(self, parts):
        """The Events record of a resumed segment: the terminal counts still to go."""
        if not self.terminal or not parts:
            return self.events
        seen = {}
        for k, name in enumerate(self.names):
            stop = self.terminal.get(name)
            if stop is not None:
                seen[name] = sum(int(np.count_nonzero((p.ev_kind == k)
                                                      & (p.ev_t >= stop.after)))
                                 for p in parts)
        return events_record(self.module, self.spec, self.names, self.terminal, seen)

    def compiled(self, progress):
        """Run the compiled loop, pausing PAUSES times to update a bar if asked."""
        if not progress and self.method not in FIXED:  # one segment: the loop, called once
            h = 0.0 if self.control.first_step is None else float(self.control.first_step)
            return self._adaptive(self.y0, self.t0, self.t1, h, 1e-4, self.max_steps,
                                  self.save.record(self.module), self.events)
        pauses = np.linspace(self.t0, self.t1, PAUSES + 1)[1:-1] if progress else []
        bar = _bar(progress, self.t0, self.t1)
        parts = []
        y, t, h, err_old, steps = self.y0, self.t0, 0.0, 1e-4, 0
        if self.method in FIXED:
            n = max(1, int(np.ceil((self.t1 - self.t0) / self.dt * (1 - 1e-12))))
            stops = [max(1, int(np.floor((p - self.t0) / (self.t1 - self.t0) * n)))
                     for p in pauses] + [n]
            i = 0
        else:
            h = 0.0 if self.control.first_step is None else float(self.control.first_step)
            stops = list(pauses) + [self.t1]
        for stop in stops:
            save = self.save.record(self.module, after=t if parts else None)
            events = self.remaining(parts)
            if self.method in FIXED:
                if stop <= i:
                    continue
                res = self._fixed(y, n, i, stop, self.max_steps - steps, save, events)
                i += res.nsteps
            else:
                if stop <= t:
                    continue
                res = self._adaptive(y, t, stop, h, err_old, self.max_steps - steps, save,
                                     events)
                h, err_old = res.h_next, res.err_old
            parts.append(res)
            steps += res.nsteps
            y, t = res.y_final, res.t_final
            if bar is not None:
                bar.update(t - self.t0 - bar.n)
            if res.status != _core.STATUS_PAUSED:
                break
        if bar is not None:
            bar.close()
        return _merge(parts, self.save.t is None)

    def _adaptive(self, y, t, stop, h, err_old, budget, save, events):
        loop = self.module.sdirk if self.method == "sdirk4" else self.module.adaptive_erk
        return loop(TABLEAUS[self.method], y, t, self.t1, stop, h, err_old,
                    self.control.record(self.module, budget), save, events, self.args)

    def _fixed(self, y, n, i, stop, budget, save, events):
        if self.method == "rk4":
            return self.module.fixed_erk(RK4, y, self.t0, self.t1, n, i, stop, budget, save,
                                         events, self.args)
        return self.module.splitting(TABLEAUS[self.method], y, self.t0, self.t1, n, i, stop,
                                     budget, save, events, self.args)


def _bar(progress, t0, t1):
    """A tqdm bar over simulated time (None without progress; off when not a terminal)."""
    if not progress:
        return None
    from tqdm import tqdm

    return tqdm(total=t1 - t0, disable=None, unit="s", desc="simulated",
                bar_format="{l_bar}{bar}| {n:.3g}/{total:.3g} s [{elapsed}<{remaining}]")


def _merge(parts, steps):
    """One result from the segments of a paused run (the first segment's t0 kept once)."""
    if len(parts) == 1:
        return parts[0]
    last = parts[-1]
    ts = [parts[0].t] + [p.t[1:] if steps else p.t for p in parts[1:]]
    ys = [parts[0].y] + [p.y[1:] if steps else p.y for p in parts[1:]]
    total = {k: sum(getattr(p, k) for p in parts) for k in ("nfev", "nsteps", "nrejected",
                                                             "njev", "nlu")}
    return last._replace(t=np.concatenate(ts), y=np.concatenate(ys),
                         ev_t=np.concatenate([p.ev_t for p in parts]),
                         ev_y=np.concatenate([p.ev_y for p in parts]),
                         ev_kind=np.concatenate([p.ev_kind for p in parts]),
                         ev_dir=np.concatenate([p.ev_dir for p in parts]), **total)


def _solution(res, method, system, names, message=None) -> Solution:
    status = int(res.status)
    t_events, y_events, d_events = [], [], []
    for k in range(len(names)):
        sel = res.ev_kind == k
        t_events.append(res.ev_t[sel])
        y_events.append(res.ev_y[sel])
        d_events.append(res.ev_dir[sel])
    return Solution(t=res.t, y=np.ascontiguousarray(res.y.T), status=status,
                    message=message or MESSAGES[status], nfev=int(res.nfev),
                    nsteps=int(res.nsteps), nrejected=int(res.nrejected), method=method,
                    events=names, t_events=t_events, y_events=y_events,
                    direction_events=d_events, t_final=float(res.t_final),
                    y_final=res.y_final, njev=int(res.njev), nlu=int(res.nlu), system=system)


__all__ = ["solve", "Solution", "StepControl", "SaveAt", "Terminal", "METHODS", "ALIASES",
           "SYSTEMS", "TABLEAUS", "canonical", "module_of", "events_record"]
