"""Compiled integrators of the Bonnet-angle equation, and `solve`, their Python front.

Methods (``solve(method=...)``):

=============  ========================================================  ===========
name           method                                                     dense order
=============  ========================================================  ===========
``dopri5``     adaptive Dormand-Prince 5(4) (alias ``RK45``)              4
``dop853``     adaptive Hairer DOP853, 8(5,3) (alias ``DOP853``)          7
``rk4``        classical RK4, fixed step ``dt``                           3 (Hermite)
``verlet``     velocity Verlet, symplectic, fixed step ``dt``             3 (Hermite)
``yoshida4``   Forest-Ruth / Yoshida 4th order, symplectic, fixed ``dt``  3 (Hermite)
=============  ========================================================  ===========

The symplectic methods are for conservative scenes: they refuse damping and the drive.

Each method is one module-level ``@numba.njit(cache=True)`` loop; it compiles once per
combination of present/absent effects (float64 C-contiguous arrays or None, see
:mod:`enneper_sym.equation`) and is loaded from Numba's on-disk cache afterwards.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from enneper_sym import equation

from . import _core
from .fixed import VERLET, YOSHIDA4, rk4, splitting
from .rk import dop853, dopri5

METHODS = ("dopri5", "dop853", "rk4", "verlet", "yoshida4")
ALIASES = {"RK45": "dopri5", "DOP853": "dop853", "RK4": "rk4"}
ADAPTIVE = ("dopri5", "dop853")
SYMPLECTIC = ("verlet", "yoshida4")
#: Built-in events, in the order of Solution.t_events.
EVENTS = ("omega_zero", "over_top")

MESSAGES = {
    _core.STATUS_SUCCESS: "The solver successfully reached the end of the integration interval.",
    _core.STATUS_MAX_STEPS: "Too many steps: max_steps reached before the end of the interval.",
    _core.STATUS_STEP_UNDERFLOW: "Required step size is less than spacing between numbers.",
    _core.STATUS_NONFINITE: "The state or its derivative became non-finite (inf or NaN).",
}


@dataclass
class Solution:
    """Result in the spirit of scipy's ``OdeResult``.

    ``y`` has shape (2, n), rows theta and omega. ``t_events[i]`` / ``y_events[i]`` (shape
    (m, 2)) / ``direction_events[i]`` belong to ``events[i]`` (names as in EVENTS).
    ``t_final``, ``y_final``: where the integration stopped (t1 on success).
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

    @property
    def success(self) -> bool:
        return self.status >= 0

    def __getitem__(self, key):  # dict-like access, as OdeResult allows
        return getattr(self, key)


def _float_array(name, value, ndim=1):
    arr = np.ascontiguousarray(np.asarray(value, dtype=np.float64))
    if arr.ndim != ndim:
        raise ValueError(f"{name} must be {ndim}-D, got shape {arr.shape}")
    return arr


def solve(method, y0, t_span, t_eval=None, effects=None, rtol=1e-6, atol=1e-9, dt=None,
          events=(), max_steps=10_000_000, first_step=None, max_step=np.inf, pi_beta=0.0):
    """Integrate theta'' for the effects given, from y0 = (theta0, omega0) over t_span.

    method: one of METHODS (or an alias). effects: the tuple of
    :func:`enneper_sym.equation.make_effects`. t_eval: sorted output times inside t_span;
    None outputs every accepted step (with t0). rtol, atol, first_step, max_step, pi_beta:
    adaptive methods only. dt: the largest step of the fixed-step methods (the interval is
    cut into ceil((t1 - t0)/dt) equal steps). events: names from EVENTS. max_steps: the run
    stops with status -1 after that many accepted steps.

    Invalid arguments raise ValueError before anything runs; failures during the run are
    returned as a negative ``status`` with a ``message``.
    """
    method = ALIASES.get(method, method)
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; choose one of {METHODS}")
    if effects is None:
        raise ValueError("effects is required (see enneper_sym.equation.make_effects)")
    effects = tuple(effects)
    if len(effects) != len(equation.EFFECTS):
        raise ValueError(f"effects must have {len(equation.EFFECTS)} entries {equation.EFFECTS}")
    for name, e in zip(equation.EFFECTS, effects):
        if e is not None and not (isinstance(e, np.ndarray) and e.dtype == np.float64
                                  and e.ndim == 1 and e.flags.c_contiguous):
            raise ValueError(f"effect {name!r} must be None or a C-contiguous 1-D float64 "
                             f"array (use equation.make_effects)")
    if effects[0] is None:
        raise ValueError("effect 'elastic' is always on")
    if method in SYMPLECTIC and (effects[1] is not None or effects[2] is not None):
        raise ValueError(f"{method} is symplectic: it integrates conservative scenes only "
                         "(no damping, no drive)")
    y0 = _float_array("y0", y0)
    if y0.shape != (2,):
        raise ValueError(f"y0 must be (theta0, omega0), got shape {y0.shape}")
    t0, t1 = (float(v) for v in t_span)
    if not (np.isfinite(t0) and np.isfinite(t1) and t1 > t0):
        raise ValueError(f"t_span must be finite with t1 > t0, got {t_span}")
    save_steps = t_eval is None
    t_eval = np.empty(0) if save_steps else _float_array("t_eval", t_eval)
    if t_eval.size and (np.any(np.diff(t_eval) < 0) or t_eval[0] < t0 or t_eval[-1] > t1):
        raise ValueError("t_eval must be sorted and inside t_span")
    events = tuple(events)
    unknown = [e for e in events if e not in EVENTS]
    if unknown:
        raise ValueError(f"unknown events {unknown}; built-in events are {EVENTS}")
    ev_omega, ev_top = "omega_zero" in events, "over_top" in events
    max_steps = int(max_steps)
    if max_steps < 1:
        raise ValueError("max_steps must be >= 1")

    if method in ADAPTIVE:
        if not (rtol > 0 and atol >= 0):
            raise ValueError("rtol must be > 0 and atol >= 0")
        h0 = 0.0 if first_step is None else float(first_step)
        if first_step is not None and not h0 > 0:
            raise ValueError("first_step must be > 0")
        if not max_step > 0:
            raise ValueError("max_step must be > 0")
        loop = dopri5 if method == "dopri5" else dop853
        out = loop(y0, t0, t1, t_eval, save_steps, effects, float(rtol), float(atol), h0,
                   float(max_step), max_steps, ev_omega, ev_top, float(pi_beta))
    else:
        if dt is None or not dt > 0:
            raise ValueError(f"{method} is a fixed-step method: give dt > 0")
        n = max(1, int(np.ceil((t1 - t0) / dt * (1 - 1e-12))))
        if method == "rk4":
            out = rk4(y0, t0, t1, n, t_eval, save_steps, effects, max_steps, ev_omega, ev_top)
        else:
            drift, kick = VERLET if method == "verlet" else YOSHIDA4
            out = splitting(y0, t0, t1, n, drift, kick, t_eval, save_steps, effects,
                            max_steps, ev_omega, ev_top)

    t_out, y_out, status, nfev, nsteps, nrej, t_fin, y_fin, ev_t, ev_y, ev_kind, ev_dir = out
    t_events, y_events, d_events = [], [], []
    for name in events:
        sel = ev_kind == EVENTS.index(name)
        t_events.append(ev_t[sel])
        y_events.append(ev_y[sel])
        d_events.append(ev_dir[sel])
    return Solution(t=t_out, y=np.ascontiguousarray(y_out.T), status=int(status),
                    message=MESSAGES[int(status)], nfev=int(nfev), nsteps=int(nsteps),
                    nrejected=int(nrej), method=method, events=events, t_events=t_events,
                    y_events=y_events, direction_events=d_events, t_final=float(t_fin),
                    y_final=y_fin)


def _guard_cache():
    from pathlib import Path

    from enneper_sym import _cache_guard

    from . import fixed, rk

    here = Path(__file__).parent
    sources = [*sorted(here.glob("*.py")), *equation._sources()]
    _cache_guard.guard("integrators", _cache_guard.dispatchers_of(_core, rk, fixed), sources)


_guard_cache()

__all__ = ["solve", "Solution", "METHODS", "EVENTS", "dopri5", "dop853", "rk4", "splitting"]
