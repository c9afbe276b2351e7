"""Kirchhoff–Love Kelvin–Voigt sheet reduced to the Bonnet pendulum.

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/dynamics.py derive()
Sources sha256: 102be90583ad57ba (derive/__init__.py, derive/codegen.py, derive/dimensions.py, derive/dynamics.py, derive/energy.py, derive/geometry.py, derive/phases.py, derive/record.py, derive/unit_phases.py)
SymPy 1.14.0; CodegenConfig(cse=True, cancellation_free=True, fastmath=False, contract=False, error_model='numpy', unit_phases=(), cycle_phases=(), sqrt_powers=False, array_loops='plain', parallel_min=16384, nonnegative=())
"""

import math

import numba


@numba.njit(cache=True, error_model="numpy")
def pendulum_rhs(theta, omega, I, beta, k):
    """Right-hand side of I theta'' + 2 beta theta' + k sin(theta) = 0 as a first-order system in (theta, omega). Returns (dtheta, domega). 7 operations."""
    return (omega, -(2.0*beta*omega + k*math.sin(theta))/I,)


@numba.njit(cache=True, error_model="numpy")
def kinetic_energy(omega, I):
    """T = I omega^2 / 2 [J]. 3 operations."""
    return (0.5)*I*(omega*omega)


@numba.njit(cache=True, error_model="numpy")
def dissipation_rate(omega, beta):
    """Rate of energy loss 2 D = 2 beta omega^2 [W]. 3 operations."""
    return 2.0*beta*(omega*omega)


@numba.njit(cache=True, error_model="numpy")
def damping(r_edge, R, h, tau, n):
    """beta = (tau h^3/6) int(-K) dA [J s] (order n). 12 operations."""
    t0 = (r_edge/R)**(2.0*n)
    return (0.6666666666666666)*math.pi*(h*h*h)*n*t0*tau/(t0 + 1.0)


@numba.njit(cache=True, error_model="numpy")
def inertia_n1(c, R, r_edge, h, rho, delta, I_delta):
    """Moment of inertia of the Bonnet mode, order n = 1, exact in h/R within KL kinematics, plus the aging term I_delta delta^2 [kg m^2]; and its leading (membrane, O(h)) part. Returns (I, I_leading). 68 operations."""
    t0 = (r_edge*r_edge*r_edge*r_edge)
    t1 = (R*R)
    t2 = (1.0/t1)
    t3 = math.pi*rho
    t4 = t2*t3
    t5 = (c*c)*(h*h*h)
    t6 = (r_edge*r_edge)*t2
    t7 = t6 + 1.0
    t8 = t0/(R*R*R*R)
    t9 = r_edge**6
    t10 = (0.009259259259259259)*(c*c*c*c)*h*t4*t9
    t11 = t9/R**6
    t12 = 6.0*math.log(t7)
    return (I_delta*(delta*delta) - 0.03333333333333333*h**5*t3*t8*(t6 + 3.0)/(t7*t7*t7) + (0.16666666666666666)*t0*t4*t5 - 0.018518518518518517*t1*t3*t5*(4.0*t11 + t12*t6 + t12 - 6.0*t6 - 3.0*t8)/t7 + t10*(2.0*t6 + 3.0)*(9.0*t6 + 4.0*t8 + 6.0), t10*(8.0*t11 + 39.0*t6 + 30.0*t8 + 18.0),)


@numba.njit(cache=True, error_model="numpy")
def inertia_n2(c, R, r_edge, h, rho, delta, I_delta):
    """Moment of inertia of the Bonnet mode, order n = 2, exact in h/R within KL kinematics, plus the aging term I_delta delta^2 [kg m^2]; and its leading (membrane, O(h)) part. Returns (I, I_leading). 70 operations."""
    t0 = r_edge**6
    t1 = (1.0/(R*R*R*R))
    t2 = math.pi*rho
    t3 = t1*t2
    t4 = (c*c)*(h*h*h)
    t5 = (r_edge*r_edge*r_edge*r_edge)*t1
    t6 = t5 + 1.0
    t7 = r_edge**8
    t8 = t7/R**8
    t9 = (7.407407407407407e-05)*(c*c*c*c)*h*t3*t7*(1360.0*t5 + 915.0*t8 + 750.0 + 216.0*r_edge**12/R**12)
    t10 = (R*R)
    t11 = (r_edge*r_edge)/t10
    t12 = 15.0*math.atan(t11)
    return (I_delta*(delta*delta) - 0.06666666666666667*h**5*t2*t8*(t5 + 3.0)/(t6*t6*t6) + (0.1111111111111111)*t0*t3*t4 - 0.005925925925925926*t10*t2*t4*(-15.0*t11 + t12*t5 + t12 - 10.0*t0/R**6 + 12.0*r_edge**10/R**10)/t6 + t9, t9,)


@numba.njit(cache=True, error_model="numpy")
def pendulum_constants(I, beta, k):
    """f0 [Hz], t_relax = I/beta [s], f_D [Hz] (NaN when overdamped, k I < beta^2), and omega0 t_relax (> 1: underdamped). Returns (f0, t_relax, f_D, omega0_t_relax). 19 operations."""
    t0 = math.sqrt(k)
    t1 = math.sqrt(I)
    t2 = (0.5)/math.pi
    t3 = (1.0/beta)
    return (t0*t2/t1, I*t3, t2*math.sqrt(I*k - (beta*beta))/I, t0*t1*t3,)


@numba.njit(cache=True, error_model="numpy")
def critical_aging(I, beta, k_1):
    """delta_c = beta^2/(k_1 I) at omega0 t_relax = 1 for I_delta = 0 (k = delta k_1). 3 operations."""
    return (beta*beta)/(I*k_1)


@numba.njit(cache=True, error_model="numpy")
def pendulum_per_inertia(f0, t_relax):
    """beta/I [1/s] and k/I [1/s^2] of a free decay with natural frequency f0 [Hz] and relaxation time t_relax [s]. Returns (beta_per_I, k_per_I). 5 operations."""
    return ((1.0/t_relax), 4.0*(math.pi*math.pi)*(f0*f0),)
