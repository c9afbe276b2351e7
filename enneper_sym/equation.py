"""The equation of motion of the Bonnet angle, composed from the effects a scene calls for.

State ``y = (theta, omega)``, ``omega = dtheta/dt``. The equation is the paper's Eq. (3) with
a generalized force on the right:

    I theta'' + 2 beta theta' + k sin(theta) = Q_drive(theta, t)

Every formula is a generated kernel (``enneper_sym.generated``); this module only chooses
which ones run. The effects are passed as one tuple

    effects = (elastic, damping, drive, drive_table)

whose entries are C-contiguous float64 arrays (the effect's parameters, layouts below) or
``None`` (the effect is not requested). :func:`rhs` branches ``if damping is not None`` on
its arguments; Numba prunes the dead branch at compile time, so an effect left out is not
compiled in. Each combination of present/absent effects compiles once and is cached on disk
(Numba caches specializations on ``None``, not on function-typed arguments). :func:`rhs` is
the system the integrators are emitted for (``generated/integrators/pendulum.py``).

Layouts (SI):

* ``elastic`` (always present; elastic restoring with aging): ``ELASTIC_PARAMETERS``
  = ``(I, k)``, inertia [kg m^2] and stiffness [J] (``k`` already contains the aging).
* ``damping``: ``DAMPING_PARAMETERS`` = ``(beta,)`` [J s].
* ``drive``: ``DRIVE_PARAMETERS`` = the generated torque's parameter vector
  ``DIPOLE_TORQUE_P`` (rotor frequency, placement, moments, mu0, rotor plane) followed by
  ``"moment"``, which selects the sheet magnet's moment direction, i.e. which generated
  kernel runs: 0 along the local normal (``generated/magnet.py``), 1 along the radial
  material tangent (``generated/magnet_radial.py``); see :data:`MOMENTS`. The kernels read
  their vector's entries from the start, so the whole array is passed (no slice: a slice
  costs reference counting on every evaluation).
* ``drive_table``: the same drive from a per-scene Fourier table in theta
  (:mod:`enneper_sym.drive_table`: its layout, its measured error), several times cheaper
  per evaluation; a scene calls for one of ``drive`` and ``drive_table``
  (``effects.magnet.drive_model``).

Shaking and gravity have no slot: the derivation shows that their generalized force on the
Bonnet angle vanishes identically (ledger claim ``dynamics.coupling.translations``, verdict
*matches*: the mode does not couple to translations of the mount, and the centre of mass
does not depend on theta). A scene may call for them; the engine says so and compiles
nothing for them (:data:`DERIVED_ZERO`).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from enneper_sym.drive_table import DEGREE as TABLE_DEGREE
from enneper_sym.drive_table import HEAD as TABLE_HEAD
from enneper_sym.drive_table import table_size, tabulated_torque
from enneper_sym.generated.dynamics import kinetic_energy, pendulum_rhs
from enneper_sym.generated.energy import elastic_energy
from enneper_sym.generated.magnet import DIPOLE_TORQUE_P, dipole_torque
from enneper_sym.generated.magnet_radial import DIPOLE_TORQUE_P as _RADIAL_P
from enneper_sym.generated.magnet_radial import dipole_torque as dipole_torque_radial

#: The state: the Bonnet angle away from the preferred one and its rate.
STATE = ("theta", "omega")
N_STATE = len(STATE)
EFFECTS = ("elastic", "damping", "drive", "drive_table")
_FLOAT64 = np.dtype(np.float64)
ELASTIC_PARAMETERS = ("I", "k")
DAMPING_PARAMETERS = ("beta",)
#: Effects a scene may call for whose generalized force on theta is derived to be zero.
DERIVED_ZERO = {"shaking": "dynamics.coupling.translations",
                "gravity": "dynamics.coupling.translations"}

#: Values of the drive's ``moment`` entry.
MOMENTS = {"normal": 0.0, "radial": 1.0, "tangent": 1.0}  # tangent: the scene's word for radial
if _RADIAL_P != DIPOLE_TORQUE_P:  # both are emitted by derive/magnet.py
    raise ImportError("generated magnet and magnet_radial torques differ in parameters")
TORQUE_PARAMETERS = DIPOLE_TORQUE_P
DRIVE_PARAMETERS = TORQUE_PARAMETERS + ("moment",)
_MOMENT = len(TORQUE_PARAMETERS)  # index of the moment entry

PARAMETERS = {"elastic": ELASTIC_PARAMETERS, "damping": DAMPING_PARAMETERS,
              "drive": DRIVE_PARAMETERS}


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def drive_torque(theta, t, drive):
    """Q_drive from the generated kernel, ``drive`` laid out as DRIVE_PARAMETERS."""
    if drive[_MOMENT] == 0.0:
        return dipole_torque(theta, t, drive)
    return dipole_torque_radial(theta, t, drive)


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def _compose(t, theta, omega, elastic, damping, drive, table, out):
    # Numba prunes `is not None` branches on arguments only: the effects arrive as such.
    beta = 0.0
    if damping is not None:
        beta = damping[0]
    # Elastic restoring (+ damping): I theta'' = -k sin(theta) - 2 beta theta'.
    dtheta, domega = pendulum_rhs(theta, omega, elastic[0], beta, elastic[1])
    if drive is not None:
        # The drive is a generalized force on theta: it adds Q / I to theta''.
        domega += drive_torque(theta, t, drive) / elastic[0]
    if table is not None:
        domega += tabulated_torque(theta, t, table) / elastic[0]
    out[0] = dtheta
    out[1] = domega


@numba.njit(cache=True, error_model="numpy", _nrt=False)
def rhs(t, y, effects, out):
    """dy/dt at (t, y) into ``out`` (shape (2,)), for ``effects`` as in the module doc."""
    _compose(t, y[0], y[1], effects[0], effects[1], effects[2], effects[3], out)


@numba.njit(cache=True, error_model="numpy")
def energies(y, elastic, out):
    """Kinetic I omega^2/2 and elastic k (1 - cos theta) energy [J] along a trajectory.

    ``y`` has shape (2, n) (rows theta, omega), ``out`` shape (2, n).
    """
    inertia = elastic[0]
    stiffness = elastic[1]
    for i in range(y.shape[1]):
        out[0, i] = kinetic_energy(y[1, i], inertia)
        out[1, i] = elastic_energy(y[0, i], stiffness)


def _as_params(name, value):
    if value is None:
        return None
    arr = np.ascontiguousarray(np.asarray(value, dtype=np.float64))
    if arr.ndim != 1:
        raise ValueError(f"effect {name!r}: parameters must be a 1-D array, got shape {arr.shape}")
    if name == "drive_table":
        m, n = (arr[1], arr[2]) if arr.size >= TABLE_HEAD else (0.0, -1.0)
        if not (m >= 1 and m == 2 ** round(math.log2(m)) and n == TABLE_DEGREE
                and arr.size == table_size(int(m))):
            raise ValueError("effect 'drive_table': not a table (drive_table.build makes one)")
        if not np.all(np.isfinite(arr)):
            raise ValueError("effect 'drive_table': entries must be finite")
        return arr
    expected = len(PARAMETERS[name])
    if arr.shape[0] != expected:
        raise ValueError(f"effect {name!r}: expected {expected} parameters "
                         f"{PARAMETERS[name]}, got {arr.shape[0]}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"effect {name!r}: parameters must be finite")
    if name == "drive" and arr[_MOMENT] not in (0.0, 1.0):
        raise ValueError(f"effect 'drive': moment (entry {_MOMENT}) must be 0 (normal) or 1 "
                         f"(radial), got {arr[_MOMENT]}")
    return arr


def make_effects(elastic, damping=None, drive=None, drive_table=None):
    """The ``effects`` tuple: each entry a C-contiguous float64 array or None.

    ``elastic`` = (I, k) is required; ``drive`` (exact) and ``drive_table`` (tabulated)
    are the same drive: at most one.
    """
    if drive is not None and drive_table is not None:
        raise ValueError("effects 'drive' and 'drive_table' are the same drive: give one")
    if elastic is None:
        raise ValueError("effect 'elastic' is always on: give (I, k)")
    elastic = _as_params("elastic", elastic)
    if not (elastic[0] > 0 and elastic[1] >= 0):
        raise ValueError(f"effect 'elastic': need I > 0 and k >= 0, got I = {elastic[0]}, "
                         f"k = {elastic[1]}")
    if damping is not None:
        damping = _as_params("damping", damping)
        if not damping[0] >= 0:
            raise ValueError(f"effect 'damping': need beta >= 0, got {damping[0]}")
    return (elastic, damping, _as_params("drive", drive),
            _as_params("drive_table", drive_table))


def check_effects(effects):
    """``effects`` as :func:`make_effects` builds them, or ValueError (for the integrators)."""
    effects = tuple(effects)
    if len(effects) != len(EFFECTS):
        raise ValueError(f"effects must have {len(EFFECTS)} entries {EFFECTS}")
    for name, e in zip(EFFECTS, effects):
        # identity first: comparing a dtype to the type float64 costs a microsecond per entry
        if e is not None and not (isinstance(e, np.ndarray)
                                  and (e.dtype is _FLOAT64 or e.dtype == _FLOAT64)
                                  and e.ndim == 1 and e.flags.c_contiguous):
            raise ValueError(f"effect {name!r} must be None or a C-contiguous 1-D float64 "
                             f"array (use equation.make_effects)")
    if effects[0] is None:
        raise ValueError("effect 'elastic' is always on")
    return effects


def is_conservative(effects) -> bool:
    """No damping and no drive: theta'' depends on theta alone (symplectic methods apply)."""
    return effects[1] is None and effects[2] is None and effects[3] is None


def drive_parameters(moment="normal", **values):
    """A drive parameter array: ``moment`` in MOMENTS, the rest named as the kernel's."""
    if moment not in MOMENTS:
        raise ValueError(f"drive moment must be one of {tuple(MOMENTS)}, got {moment!r}")
    missing = [n for n in TORQUE_PARAMETERS if n not in values]
    extra = [n for n in values if n not in TORQUE_PARAMETERS]
    if missing or extra:
        raise ValueError(f"drive parameters: missing {missing}, unknown {extra}")
    return np.array([float(values[n]) for n in TORQUE_PARAMETERS] + [MOMENTS[moment]])


def evaluate(t, y, effects):
    """dy/dt at one point (Python convenience, compiled underneath)."""
    out = np.empty(N_STATE)
    rhs(float(t), np.ascontiguousarray(y, dtype=np.float64), effects, out)
    return out


def energy(y, elastic):
    """(kinetic, elastic) energies [J] for ``y`` of shape (2, n); returns shape (2, n)."""
    y = np.ascontiguousarray(np.asarray(y, dtype=np.float64).reshape(2, -1))
    out = np.empty_like(y)
    energies(y, np.ascontiguousarray(elastic, dtype=np.float64), out)
    return out


def _guard_cache():
    import sys

    from enneper_sym import _cache_guard

    from enneper_sym import drive_table

    _cache_guard.guard("equation", _cache_guard.dispatchers_of(sys.modules[__name__]),
                       [__file__, drive_table.__file__, *_cache_guard.generated_sources()])


_guard_cache()
