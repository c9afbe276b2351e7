"""Bending energy of the aged plate along the Bonnet motion.

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/energy.py derive()
Sources sha256: 0f7ee7c3d46db0c6 (derive/__init__.py, derive/codegen.py, derive/dimensions.py, derive/energy.py, derive/geometry.py, derive/phases.py, derive/record.py, derive/unit_phases.py)
SymPy 1.14.0; CodegenConfig(cse=True, cancellation_free=True, fastmath=False, contract=False, error_model='numpy', unit_phases=(), cycle_phases=(), sqrt_powers=False, array_loops='plain', parallel_min=16384, nonnegative=())
"""

import math

import numba


@numba.njit(cache=True, error_model="numpy")
def total_curvature(r_edge, R, n):
    """int (-K) dA over the plate r <= r_edge, Weierstrass order n (dimensionless). 8 operations."""
    t0 = (r_edge/R)**(2.0*n)
    return 4.0*math.pi*n*t0/(t0 + 1.0)


@numba.njit(cache=True, error_model="numpy")
def stiffness(r_edge, R, h, Y, nu, delta, n):
    """k = 2 delta h^3 Y/(12(1+nu)) int(-K)dA [J]: E_b = const + k (1 - cos theta). 15 operations."""
    t0 = (r_edge/R)**(2.0*n)
    return 8.0*math.pi*Y*delta*(h*h*h)*n*t0/((12.0*nu + 12.0)*(t0 + 1.0))


@numba.njit(cache=True, error_model="numpy")
def elastic_energy(theta, k):
    """theta-dependent elastic energy k (1 - cos theta) = 2 k sin(theta/2)^2 [J]. 5 operations."""
    return 2.0*k*(math.sin((0.5)*theta)*math.sin((0.5)*theta))
