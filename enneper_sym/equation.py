"""The equation of motion of the Bonnet angle, composed from the effects a scene calls for.

State ``y = (theta, omega)``, ``omega = dtheta/dt``. The equation is the paper's Eq. (3) with
a generalized force on the right:

    I theta'' + 2 beta theta' + k sin(theta) = Q_drive(theta, t)

Every formula is a generated kernel (``enneper_sym.generated``); this module only chooses
which ones run. The effects are passed as one tuple

    effects = (elastic, damping, drive, shaking, gravity)

whose entries are C-contiguous float64 arrays (the effect's parameters, layouts below) or
``None`` (the effect is not requested). :func:`rhs` branches ``if damping is not None`` on
its arguments; Numba prunes the dead branch at compile time, so an effect left out is not
compiled in. Each combination of present/absent effects compiles once and is cached on disk
(Numba caches specializations on ``None``, not on function-typed arguments).

Layouts (SI):

* ``elastic`` (always present; elastic restoring with aging): ``ELASTIC_PARAMETERS``
  = ``(I, k)``, inertia [kg m^2] and stiffness [J] (``k`` already contains the aging).
* ``damping``: ``DAMPING_PARAMETERS`` = ``(beta,)`` [J s].
* ``drive``: ``DRIVE_PARAMETERS`` = ``("moment",)`` followed by the arguments of the
  generated ``dipole_torque`` after ``(theta, t)``, in their order (rotor frequency,
  placement, moments, mu0, rotor plane). ``moment`` selects the sheet magnet's moment
  direction, i.e. which generated kernel runs: 0 along the local normal
  (``generated/magnet.py``), 1 along the radial material tangent
  (``generated/magnet_radial.py``); see :data:`MOMENTS`.
* ``shaking``: ``SHAKING_PARAMETERS`` = ``(amplitude, frequency, e_x, e_y, e_z)``.
* ``gravity``: ``GRAVITY_PARAMETERS`` = ``(g_x, g_y, g_z)``.

Shaking and gravity are accepted and never read: the derivation shows that their generalized
force on the Bonnet angle vanishes identically (ledger claim
``dynamics.coupling.translations``, verdict *matches*: the mode does not couple to
translations of the mount, and the centre of mass does not depend on theta). Their slots
exist so that a scene can call for them and the engine can say so.
"""

from __future__ import annotations

import inspect

import numba
import numpy as np

from enneper_sym.generated.dynamics import kinetic_energy, pendulum_rhs
from enneper_sym.generated.energy import elastic_energy

try:  # the drive derivation (derive/magnet.py) emits these modules
    from enneper_sym.generated.magnet import dipole_torque
    from enneper_sym.generated.magnet_radial import dipole_torque as dipole_torque_radial
except ImportError:  # pragma: no cover - depends on the state of generated/
    dipole_torque = dipole_torque_radial = None

HAVE_DRIVE = dipole_torque is not None

EFFECTS = ("elastic", "damping", "drive", "shaking", "gravity")
ELASTIC_PARAMETERS = ("I", "k")
DAMPING_PARAMETERS = ("beta",)
SHAKING_PARAMETERS = ("amplitude", "frequency", "e_x", "e_y", "e_z")
GRAVITY_PARAMETERS = ("g_x", "g_y", "g_z")
#: Effects whose generalized force on theta is derived to be zero, with the ledger claim.
DERIVED_ZERO = {"shaking": "dynamics.coupling.translations",
                "gravity": "dynamics.coupling.translations"}

#: Values of the drive's ``moment`` entry.
MOMENTS = {"normal": 0.0, "radial": 1.0, "tangent": 1.0}  # tangent: the scene's word for radial
if HAVE_DRIVE:
    TORQUE_PARAMETERS = tuple(inspect.signature(dipole_torque.py_func).parameters)[2:]
    if tuple(inspect.signature(dipole_torque_radial.py_func).parameters)[2:] != \
            TORQUE_PARAMETERS:  # pragma: no cover
        raise ImportError("generated magnet and magnet_radial torques differ in arguments")
    DRIVE_PARAMETERS = ("moment",) + TORQUE_PARAMETERS
else:  # pragma: no cover
    TORQUE_PARAMETERS = DRIVE_PARAMETERS = ()

PARAMETERS = {"elastic": ELASTIC_PARAMETERS, "damping": DAMPING_PARAMETERS,
              "drive": DRIVE_PARAMETERS, "shaking": SHAKING_PARAMETERS,
              "gravity": GRAVITY_PARAMETERS}


if HAVE_DRIVE:
    _N_TORQUE = len(TORQUE_PARAMETERS)
    if _N_TORQUE != 16:  # pragma: no cover - the call below spells out 16 arguments
        raise ImportError(
            f"generated dipole_torque takes {_N_TORQUE} parameters after (theta, t), "
            f"equation.py passes 16: update _drive_torque to {TORQUE_PARAMETERS}")

    @numba.njit(cache=True, error_model="numpy")
    def _drive_torque(theta, t, p):
        """Q_drive from the generated kernel, p laid out as DRIVE_PARAMETERS."""
        if p[0] == 0.0:
            return dipole_torque(theta, t, p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8],
                                 p[9], p[10], p[11], p[12], p[13], p[14], p[15], p[16])
        return dipole_torque_radial(theta, t, p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8],
                                    p[9], p[10], p[11], p[12], p[13], p[14], p[15], p[16])
else:  # pragma: no cover
    @numba.njit(cache=True, error_model="numpy")
    def _drive_torque(theta, t, p):
        """GAP: generated/magnet.py absent; solve() refuses a drive, so this never runs."""
        return np.nan


@numba.njit(cache=True, error_model="numpy")
def _compose(t, theta, omega, elastic, damping, drive, shaking, gravity, out):
    inertia = elastic[0]
    stiffness = elastic[1]
    beta = 0.0
    if damping is not None:
        beta = damping[0]
    # Elastic restoring (+ damping): I theta'' = -k sin(theta) - 2 beta theta'.
    dtheta, domega = pendulum_rhs(theta, omega, inertia, beta, stiffness)
    if drive is not None:
        # The drive is a generalized force on theta: it adds Q / I to theta''.
        domega += _drive_torque(theta, t, drive) / inertia
    # shaking, gravity: generalized force derived zero (dynamics.coupling.translations);
    # nothing is compiled in for them.
    out[0] = dtheta
    out[1] = domega


@numba.njit(cache=True, error_model="numpy")
def rhs(t, y, effects, out):
    """dy/dt at (t, y) into ``out`` (shape (2,)), for ``effects`` as in the module doc."""
    _compose(t, y[0], y[1], effects[0], effects[1], effects[2], effects[3], effects[4], out)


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
    expected = len(PARAMETERS[name])
    if name not in DERIVED_ZERO and arr.shape[0] != expected:
        raise ValueError(f"effect {name!r}: expected {expected} parameters "
                         f"{PARAMETERS[name]}, got {arr.shape[0]}")
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"effect {name!r}: parameters must be finite")
    if name == "drive" and arr[0] not in (0.0, 1.0):
        raise ValueError(f"effect 'drive': moment (entry 0) must be 0 (normal) or 1 (radial), "
                         f"got {arr[0]}")
    return arr


def make_effects(elastic, damping=None, drive=None, shaking=None, gravity=None):
    """The ``effects`` tuple: each entry a C-contiguous float64 array or None.

    ``elastic`` = (I, k) is required. ``drive`` needs generated/magnet.py.
    """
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
    if drive is not None and not HAVE_DRIVE:  # pragma: no cover
        raise NotImplementedError("the magnetic drive kernel (generated/magnet.py) has not been "
                                  "generated: register derive/magnet.py and regenerate")
    return tuple(_as_params(n, v) for n, v in zip(EFFECTS, (elastic, damping, drive, shaking,
                                                            gravity)))


def drive_parameters(moment="normal", **values):
    """A drive parameter array: ``moment`` in MOMENTS, the rest named as the kernel's."""
    if moment not in MOMENTS:
        raise ValueError(f"drive moment must be one of {tuple(MOMENTS)}, got {moment!r}")
    missing = [n for n in TORQUE_PARAMETERS if n not in values]
    extra = [n for n in values if n not in TORQUE_PARAMETERS]
    if missing or extra:
        raise ValueError(f"drive parameters: missing {missing}, unknown {extra}")
    return np.array([MOMENTS[moment]] + [float(values[n]) for n in TORQUE_PARAMETERS])


def evaluate(t, y, effects):
    """dy/dt at one point (Python convenience, compiled underneath)."""
    out = np.empty(2)
    rhs(float(t), np.ascontiguousarray(y, dtype=np.float64), effects, out)
    return out


def energy(y, elastic):
    """(kinetic, elastic) energies [J] for ``y`` of shape (2, n); returns shape (2, n)."""
    y = np.ascontiguousarray(np.asarray(y, dtype=np.float64).reshape(2, -1))
    out = np.empty_like(y)
    energies(y, np.ascontiguousarray(elastic, dtype=np.float64), out)
    return out


def _sources():
    """The source files the compiled functions here depend on (for the cache guard)."""
    from pathlib import Path

    import enneper_sym.generated as generated

    return [Path(__file__), *sorted(Path(generated.__file__).parent.glob("*.py"))]


def _guard_cache():
    import sys

    from enneper_sym import _cache_guard

    _cache_guard.guard("equation", _cache_guard.dispatchers_of(sys.modules[__name__]), _sources())


_guard_cache()
