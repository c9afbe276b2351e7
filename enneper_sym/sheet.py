"""The aged Enneper sheet as a damped pendulum: physical parameters -> I, beta, k, f0, t_relax.

Every number is computed by the kernels generated from ``derive/energy.py`` and
``derive/dynamics.py`` (see ``generated/CLAIMS.md`` for how they compare with the paper's
printed forms); this module only validates parameters and calls them.

Conventions (those of the derivations): SI units; ``thickness`` is the full thickness h;
``aging`` is delta (0 = fresh non-Euclidean plate, 1 = shell); ``preferred_angle`` is the
Bonnet angle theta_bar of the prescribed curvature (it does not enter I, beta or k);
``inertia_aging`` is I_delta in I -> I + I_delta delta^2, which the model does not determine
(ledger row ``dynamics.aging.inertia``), default 0.

Default parameters: the paper's PVS sheet.

* ``c = 0.7``, ``R = 0.12 m``: Materials and Methods ("c = 0.7 and R = 12 cm").
* ``thickness = 3 mm``: the molds are 3 mm deep (Methods); the cured sheet's thickness after
  extraction is not given.
* ``density = 1.1e3 kg/m^3``: typical of addition-cure PVS impression materials
  (estimate, ~1.1-1.2 g/cm^3).
* ``young = 1 MPa``: Elite Double 32 is Shore A 32, which corresponds to roughly 1 MPa
  (estimate from the Shore A–modulus correlation; the paper's nanoindentation values are
  in the unpublished SI).
* ``poisson = 0.5``: incompressible elastomer.
* ``r_edge = 0.06 m = R/2``: estimate. The paper does not give the plate radius; R/2 gives a
  "gently curved" plate (the Methods' wording) whose lab-frame radius
  c (r - r^3/(3R^2)) = 3.85 cm makes it about 8 cm across, in line with a sample mounted on
  an optical post with a 4 cm magnet placed 4-7 cm from its edge.
* ``viscosity = 1.18e3 Pa s`` and ``aging = 0.42``: chosen (with the above) so that the
  derived f0 = 6.00 Hz and t_relax = 0.167 s, the paper's estimates for the aged sheet
  ("t_relax ~ 1/6 s and f0 ~ 6 Hz"). With these, I = 2.228e-6 kg m^2 (the O(h^3) part is
  0.29 %), int(-K) dA = 0.8 pi, k = 3.17e-3 J, beta = 1.33e-5 J s, omega0 t_relax = 6.29
  (underdamped), f_D = 5.92 Hz, delta_c = 1.06e-2.
* ``preferred_angle = 1.37``: the paper's fit of the parametric-resonance region.
"""

from __future__ import annotations

import dataclasses
import math
from numbers import Integral, Real

from .generated import dynamics as _dyn
from .generated import energy as _en

ORDERS = (1, 2)  # the orders whose inertia kernels are generated (derive/dynamics.ORDERS)


class ParameterError(ValueError):
    """An invalid sheet parameter; ``parameter`` names it."""

    def __init__(self, parameter: str, value, reason: str):
        self.parameter, self.value, self.reason = parameter, value, reason
        super().__init__(f"{parameter} = {value!r}: {reason}")


def _real(name, value):
    if isinstance(value, bool) or not isinstance(value, Real):
        raise ParameterError(name, value, "must be a real number")
    value = float(value)
    if not math.isfinite(value):
        raise ParameterError(name, value, "must be finite")
    return value


def _positive(name, value, unit):
    value = _real(name, value)
    if value <= 0:
        raise ParameterError(name, value, f"must be > 0 ({unit})")
    return value


@dataclasses.dataclass(frozen=True)
class Sheet:
    """An Enneper non-Euclidean plate reduced to its Bonnet pendulum (SI units)."""

    c: float = 0.7
    R: float = 0.12
    r_edge: float = 0.06
    thickness: float = 3e-3
    density: float = 1.1e3
    young: float = 1e6
    poisson: float = 0.5
    viscosity: float = 1.18e3
    aging: float = 0.42
    preferred_angle: float = 1.37
    order: int = 1
    inertia_aging: float = 0.0

    def __post_init__(self):
        checked = {
            "c": _positive("c", self.c, "dimensionless Enneper scale"),
            "R": _positive("R", self.R, "radius of curvature, m"),
            "r_edge": _positive("r_edge", self.r_edge, "plate radius on the reference disk, m"),
            "thickness": _positive("thickness", self.thickness, "m"),
            "density": _positive("density", self.density, "kg/m^3"),
            "young": _positive("young", self.young, "Young's modulus, Pa"),
            "poisson": _real("poisson", self.poisson),
            "viscosity": _real("viscosity", self.viscosity),
            "aging": _real("aging", self.aging),
            "preferred_angle": _real("preferred_angle", self.preferred_angle),
            "inertia_aging": _real("inertia_aging", self.inertia_aging),
        }
        if not -1.0 < checked["poisson"] <= 0.5:
            raise ParameterError("poisson", self.poisson,
                                 "must be in (-1, 0.5] (isotropic stability)")
        if checked["viscosity"] < 0:
            raise ParameterError("viscosity", self.viscosity,
                                 "must be >= 0 (shear viscosity, Pa s; 0 = undamped)")
        if not 0.0 <= checked["aging"] <= 1.0:
            raise ParameterError("aging", self.aging,
                                 "must be in [0, 1] (0 = non-Euclidean plate, 1 = shell)")
        if checked["inertia_aging"] < 0:
            raise ParameterError("inertia_aging", self.inertia_aging,
                                 "must be >= 0 (kg m^2; I_delta in I + I_delta delta^2)")
        if isinstance(self.order, bool) or not isinstance(self.order, Integral):
            raise ParameterError("order", self.order, "must be an integer")
        if self.order not in ORDERS:
            raise ParameterError("order", self.order,
                                 f"kernels are generated for orders {ORDERS} only")
        for name, value in checked.items():
            object.__setattr__(self, name, value)
        object.__setattr__(self, "order", int(self.order))

    def replace(self, **changes) -> "Sheet":
        """A copy with some parameters changed (validated again)."""
        return dataclasses.replace(self, **changes)

    # -- the generated kernels ----------------------------------------------------------
    @property
    def total_curvature(self) -> float:
        """int (-K) dA over the plate (dimensionless)."""
        return _en.total_curvature(self.r_edge, self.R, float(self.order))

    def _stiffness(self, aging: float) -> float:
        return _en.stiffness(self.r_edge, self.R, self.thickness, self.young, self.poisson,
                             aging, float(self.order))

    def _inertia(self, aging: float) -> tuple[float, float]:
        kernel = getattr(_dyn, f"inertia_n{self.order}")
        return kernel(self.c, self.R, self.r_edge, self.thickness, self.density, aging,
                      self.inertia_aging)

    @property
    def stiffness(self) -> float:
        """k in E_b = const + k (1 - cos theta) (J)."""
        return self._stiffness(self.aging)

    @property
    def inertia(self) -> float:
        """I + I_delta delta^2 (kg m^2), exact in h/R within Kirchhoff–Love kinematics."""
        return self._inertia(self.aging)[0]

    @property
    def inertia_leading(self) -> float:
        """The O(h) (membrane) part of I, rho h int |X_theta|^2 dA (kg m^2)."""
        return self._inertia(self.aging)[1]

    @property
    def damping(self) -> float:
        """beta in I theta'' + 2 beta theta' + k sin theta = 0 (J s)."""
        return _dyn.damping(self.r_edge, self.R, self.thickness, self.viscosity,
                            float(self.order))

    def _constants(self):
        """(f0, t_relax, f_D, omega0 t_relax); t_relax = inf when undamped."""
        inertia, beta, k = self.inertia, self.damping, self.stiffness
        if beta == 0.0:
            f0 = _dyn.pendulum_constants(inertia, 1.0, k)[0]  # f0 does not involve beta
            return f0, math.inf, f0, math.inf
        return _dyn.pendulum_constants(inertia, beta, k)

    @property
    def natural_frequency(self) -> float:
        """f0 = sqrt(k/I)/(2 pi) (Hz); 0 for the fresh plate (aging = 0)."""
        return self._constants()[0]

    @property
    def relaxation_time(self) -> float:
        """t_relax = I/beta (s): the envelope exp(-t/t_relax); inf when viscosity = 0."""
        return self._constants()[1]

    @property
    def damped_frequency(self) -> float:
        """f_D = sqrt(f0^2 - 1/(2 pi t_relax)^2) (Hz); NaN when overdamped or critical."""
        f_d = self._constants()[2]
        return f_d if f_d > 0 else math.nan

    @property
    def quality(self) -> float:
        """omega0 t_relax: > 1 underdamped, < 1 overdamped."""
        return self._constants()[3]

    @property
    def underdamped(self) -> bool:
        return self.quality > 1.0

    @property
    def critical_aging(self) -> float:
        """delta_c with omega0 t_relax = 1 (may exceed 1: then no transition in [0, 1]).

        For inertia_aging = 0 the generated closed form beta^2/(k_1 I); otherwise the root
        of omega0 t_relax (delta) = 1, evaluated with the kernels (it is unique: k_1 delta
        (I + I_delta delta^2) increases with delta).
        """
        beta = self.damping
        if beta == 0.0:
            return 0.0
        k1 = self._stiffness(1.0)
        if self.inertia_aging == 0.0:
            return _dyn.critical_aging(self._inertia(0.0)[0], beta, k1)
        from scipy.optimize import brentq

        def excess(aging):
            return _dyn.pendulum_constants(self._inertia(aging)[0], beta,
                                           self._stiffness(aging))[3] - 1.0

        upper = 1.0
        while excess(upper) < 0:
            upper *= 2.0
        return brentq(excess, 0.0, upper, xtol=1e-15, rtol=1e-14)

    def rhs(self):
        """The generated right-hand side bound to this sheet: f(t, y) for solve_ivp."""
        inertia, beta, k = self.inertia, self.damping, self.stiffness
        kernel = _dyn.pendulum_rhs

        def f(t, y):
            return kernel(y[0], y[1], inertia, beta, k)

        return f
