"""Bending energy of the aged plate along the Bonnet motion.

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/energy.py derive()
Derivation source sha256: 428ff2820cefaf28
SymPy 1.14.0, generator 2
"""

import math

import numba


@numba.njit(cache=True, error_model="numpy")
def total_curvature(r_edge, R, n):
    """int (-K) dA over the plate r <= r_edge, Weierstrass order n (dimensionless)."""
    t0 = (r_edge/R)**(2.0*n)
    return 4.0*math.pi*n*t0/(t0 + 1.0)


@numba.njit(cache=True, error_model="numpy")
def total_curvature_array(r_edge, R, n, out):
    """total_curvature over 1-D arrays of equal length n; out has shape (n,)."""
    for i in range(r_edge.shape[0]):
        out[i] = total_curvature(r_edge[i], R[i], n[i])


@numba.njit(cache=True, error_model="numpy")
def stiffness(r_edge, R, h, Y, nu, delta, n):
    """k = 2 delta h^3 Y/(12(1+nu)) int(-K)dA [J]: E_b = const + k (1 - cos theta)."""
    t0 = (r_edge/R)**(2.0*n)
    return 8.0*math.pi*Y*delta*(h*h*h)*n*t0/((12.0*nu + 12.0)*(t0 + 1.0))


@numba.njit(cache=True, error_model="numpy")
def stiffness_array(r_edge, R, h, Y, nu, delta, n, out):
    """stiffness over 1-D arrays of equal length n; out has shape (n,)."""
    for i in range(r_edge.shape[0]):
        out[i] = stiffness(r_edge[i], R[i], h[i], Y[i], nu[i], delta[i], n[i])


@numba.njit(cache=True, error_model="numpy")
def elastic_energy(theta, k):
    """theta-dependent elastic energy k (1 - cos theta) = 2 k sin(theta/2)^2 [J]."""
    return 2.0*k*(math.sin((0.5)*theta)*math.sin((0.5)*theta))


@numba.njit(cache=True, error_model="numpy")
def elastic_energy_array(theta, k, out):
    """elastic_energy over 1-D arrays of equal length n; out has shape (n,)."""
    for i in range(theta.shape[0]):
        out[i] = elastic_energy(theta[i], k[i])
