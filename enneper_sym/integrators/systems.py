"""The systems the integrators are emitted for, as the Python front needs them.

Each :class:`System` names the module whose compiled loops integrate it (the template
itself for the toy system, ``generated/integrators/<name>.py`` for the others: see
``derive/integrators.py``), its state, its named events and how to check its ``args``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np


def _vector(size: int, names: tuple[str, ...]):
    def check(args):
        arr = np.ascontiguousarray(np.asarray(args, dtype=np.float64))
        if arr.shape != (size,):
            raise ValueError(f"args must be the {size} values {names}, got shape {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"args {names} must be finite, got {arr}")
        return arr
    return check


def _pendulum_check(args):
    from enneper_sym import equation

    return equation.check_effects(args)


def _pendulum_conservative(args):
    from enneper_sym import equation

    return equation.is_conservative(args)


@dataclass(frozen=True)
class System:
    """What `solve(..., system=name)` needs to know about a system."""

    name: str
    module: str
    state: tuple[str, ...]
    check: Callable[[Any], Any]
    conservative: Callable[[Any], bool] = lambda args: False
    events: dict = field(default_factory=dict)  # name -> (component, level, period)

    @property
    def size(self) -> int:
        return len(self.state)


_TOY = ("omega", "zeta", "a", "Omega")
_MATHIEU = ("eps_mu", "eps_gamma", "w", "phase_g", "eps_F", "phase_F")
_VARIATIONAL = ("eps_mu", "eps_gamma", "w", "phase_g")

SYSTEMS = {s.name: s for s in (
    System("toy", "enneper_sym.integrators.template", ("x", "v"), _vector(4, _TOY),
           lambda a: a[1] == 0.0 and a[2] == 0.0,
           {"v_zero": (1, 0.0, 0.0), "x_zero": (0, 0.0, 0.0)}),
    System("pendulum", "enneper_sym.generated.integrators.pendulum", ("theta", "omega"),
           _pendulum_check, _pendulum_conservative,
           # omega = 0: a turning point of theta; theta = (2j+1) pi: over the top
           {"omega_zero": (1, 0.0, 0.0), "over_top": (0, math.pi, 2.0 * math.pi)}),
    System("mathieu", "enneper_sym.generated.integrators.mathieu", ("x", "v"),
           _vector(6, _MATHIEU), lambda a: a[0] == a[1] == a[4] == 0.0,
           {"v_zero": (1, 0.0, 0.0), "over_top": (0, math.pi, 2.0 * math.pi)}),
    System("mathieu_variational", "enneper_sym.generated.integrators.mathieu_variational",
           ("phi_11", "phi_21", "phi_12", "phi_22"), _vector(4, _VARIATIONAL)),
)}
