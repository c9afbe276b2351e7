"""The toy system the integrator template is bound to as it stands (and tested with).

A damped, harmonically driven linear oscillator, ``x'' + 2 zeta omega x' + omega^2 x =
a cos(Omega t)``, state ``y = (x, v)``: its closed-form solution makes every loop of the
template checkable on its own, without any model module. ``args`` = (omega, zeta, a,
Omega) as a float64 array.
"""

import math

import numba

N_STATE = 2
ARGS = ("omega", "zeta", "a", "Omega")


@numba.njit(cache=True, error_model="numpy")
def rhs(t, y, args, out):
    omega, zeta, a, drive = args[0], args[1], args[2], args[3]
    out[0] = y[1]
    out[1] = a * math.cos(drive * t) - 2.0 * zeta * omega * y[1] - omega * omega * y[0]
