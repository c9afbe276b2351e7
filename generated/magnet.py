"""Point-dipole drive of the Bonnet angle (sheet moment along the local unit normal).

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/magnet.py derive()
Sources sha256: 48e1d414487acb2b (derive/__init__.py, derive/codegen.py, derive/geometry.py, derive/magnet.py, derive/phases.py, derive/record.py, derive/unit_phases.py)
SymPy 1.14.0; CodegenConfig(cse=True, cancellation_free=True, fastmath=False, error_model='numpy', unit_phases=(), array_loops='plain', parallel_min=16384)
"""

import math

import numba

DIPOLE_ENERGY_P = ('f', 'r_m', 'phi_m', 'theta_bar', 'c', 'R', 'd', 'm1', 'm2', 'mu0', 'a_h', 'a_t', 'a_z', 'b_h', 'b_t', 'b_z')
DIPOLE_TORQUE_P = ('f', 'r_m', 'phi_m', 'theta_bar', 'c', 'R', 'd', 'm1', 'm2', 'mu0', 'a_h', 'a_t', 'a_z', 'b_h', 'b_t', 'b_z')
DIPOLE_TORQUE_HARMONICS_P = ('f', 'r_m', 'phi_m', 'theta_bar', 'c', 'R', 'd', 'm1', 'm2', 'mu0', 'a_h', 'a_t', 'a_z', 'b_h', 'b_t', 'b_z')


@numba.njit(cache=True, error_model="numpy")
def _dipole_energy_scalars(theta, t, f, r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z):
    """dipole_energy on scalar arguments."""
    t0 = (R*R)
    t1 = (1.0/t0)
    t2 = (r_m*r_m*r_m*r_m)
    t3 = theta + theta_bar
    t4 = math.cos(2.0*phi_m + t3)
    t5 = c*r_m
    t6 = t5*math.sin(phi_m)
    t7 = 2.0*theta_bar
    t8 = 3.0*phi_m + t7
    t9 = t8 + 2.0*theta
    t10 = (0.3333333333333333)*t1
    t11 = c*(r_m*r_m*r_m)*t10
    t12 = -t11*math.sin(t8) - t6
    t13 = (r_m*r_m)
    t14 = math.sqrt(9.0*(R*R*R*R) - 6.0*t0*t13*math.cos(4.0*phi_m + t7) + t2)
    t15 = 3.0*t0/(c*r_m*t14)
    t16 = t15*(d + t10*t14*t5)
    t17 = t11*math.sin(t9) + t12*t16 + t6
    t18 = t5*math.cos(phi_m)
    t19 = -t11*math.cos(t8) + t18
    t20 = t11*math.cos(t9) + t16*t19 - t18
    t21 = (c*c)*t1*t2*(t4*t4) + (t17*t17) + (t20*t20)
    t22 = t21**-1.5
    t23 = a_z*m2
    t24 = m1/(t0 + t13)
    t25 = t24*(-R + r_m)*(R + r_m)
    t26 = t15*t19
    t27 = t12*t15
    t28 = a_h*t27 + a_t*t26
    t29 = phi_m + t3
    t30 = math.sin(t29)
    t31 = R*r_m*t24
    t32 = 2.0*m2*t31
    t33 = t30*t32
    t34 = a_h*t26 - a_t*t27
    t35 = math.cos(t29)
    t36 = t32*t35
    t37 = c*t13*t4/R
    t38 = m2*t17
    t39 = m2*t20
    t40 = 6.0*t31
    t41 = (t17*t30*t40 + t20*t35*t40 - 3.0*t25*t37)/t21**2.5
    t42 = 2.0*math.pi*f*t
    t43 = (0.25)*mu0/math.pi
    t44 = b_z*m2
    t45 = b_h*t27 + b_t*t26
    t46 = b_h*t26 - b_t*t27
    return t43*(t22*(t23*t25 + t28*t33 + t34*t36) - t41*(-t23*t37 + t28*t38 + t34*t39))*math.cos(t42) + t43*(t22*(t25*t44 + t33*t45 + t36*t46) - t41*(-t37*t44 + t38*t45 + t39*t46))*math.sin(t42)


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_energy(theta, t, p):
    """Point-dipole energy U(theta, t) (J) of the sheet and rotor magnets. 157 operations."""
    f = p[0]
    r_m = p[1]
    phi_m = p[2]
    theta_bar = p[3]
    c = p[4]
    R = p[5]
    d = p[6]
    m1 = p[7]
    m2 = p[8]
    mu0 = p[9]
    a_h = p[10]
    a_t = p[11]
    a_z = p[12]
    b_h = p[13]
    b_t = p[14]
    b_z = p[15]
    return _dipole_energy_scalars(theta, t, f, r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z)


@numba.njit(cache=True, error_model="numpy")
def _dipole_torque_scalars(theta, t, f, r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z):
    """dipole_torque on scalar arguments."""
    t0 = theta + theta_bar
    t1 = 2.0*phi_m + t0
    t2 = math.cos(t1)
    t3 = (R*R)
    t4 = (1.0/t3)
    t5 = (r_m*r_m*r_m*r_m)
    t6 = (c*c)*t4*t5
    t7 = c*r_m
    t8 = t7*math.sin(phi_m)
    t9 = 2.0*theta_bar
    t10 = 3.0*phi_m + t9
    t11 = t10 + 2.0*theta
    t12 = c*math.sin(t11)
    t13 = (r_m*r_m*r_m)
    t14 = (0.3333333333333333)*t4
    t15 = t13*t14
    t16 = c*t15
    t17 = -t16*math.sin(t10) - t8
    t18 = (r_m*r_m)
    t19 = math.sqrt(9.0*(R*R*R*R) - 6.0*t18*t3*math.cos(4.0*phi_m + t9) + t5)
    t20 = 3.0*t3/(c*r_m*t19)
    t21 = t20*(d + t14*t19*t7)
    t22 = t12*t15 + t17*t21 + t8
    t23 = t7*math.cos(phi_m)
    t24 = math.cos(t11)
    t25 = -t16*math.cos(t10) + t23
    t26 = t16*t24 + t21*t25 - t23
    t27 = (t2*t2)*t6 + (t22*t22) + (t26*t26)
    t28 = t27**-1.5
    t29 = phi_m + t0
    t30 = m1/(t18 + t3)
    t31 = t30*math.cos(t29)
    t32 = t20*t25
    t33 = t17*t20
    t34 = a_h*t33 + a_t*t32
    t35 = m2*t34
    t36 = R*r_m
    t37 = 2.0*t36
    t38 = t35*t37
    t39 = t30*math.sin(t29)
    t40 = a_h*t32 - a_t*t33
    t41 = m2*t40
    t42 = t37*t41
    t43 = t27**-2.5
    t44 = math.sin(t1)
    t45 = 3.0*t44
    t46 = t2*t6
    t47 = t13*t4
    t48 = 2.0*t47
    t49 = c*t24
    t50 = t22*t49
    t51 = t12*t26
    t52 = t45*t46 - t48*t50 + t48*t51
    t53 = a_z*m2
    t54 = t30*(-R + r_m)*(R + r_m)
    t55 = (1.0/R)
    t56 = c*t18*t55
    t57 = t53*t56
    t58 = (0.6666666666666666)*t47
    t59 = t49*t58
    t60 = t12*t58
    t61 = t54*t56
    t62 = 6.0*t36
    t63 = t39*t62
    t64 = t31*t62
    t65 = -3.0*t2*t61 + t22*t63 + t26*t64
    t66 = t43*t65
    t67 = m2*t22
    t68 = m2*t26
    t69 = -t2*t57 + t34*t67 + t40*t68
    t70 = 4.0*t5*t55
    t71 = t43*(-t12*t31*t70 + t22*t64 - t26*t63 + t39*t49*t70 + t45*t61)
    t72 = (3.3333333333333335)*t47
    t73 = t65*(5.0*t44*t46 - t50*t72 + t51*t72)/t27**3.5
    t74 = 2.0*math.pi*f*t
    t75 = (0.25)*mu0/math.pi
    t76 = b_h*t33 + b_t*t32
    t77 = m2*t76
    t78 = t37*t77
    t79 = b_h*t32 - b_t*t33
    t80 = m2*t79
    t81 = t37*t80
    t82 = b_z*m2
    t83 = t56*t82
    t84 = -t2*t83 + t67*t76 + t68*t79
    return -t75*(t28*(t31*t38 - t39*t42) + t43*t52*(t31*t42 + t38*t39 + t53*t54) - t66*(t35*t59 - t41*t60 + t44*t57) - t69*t71 - t69*t73)*math.cos(t74) - t75*(t28*(t31*t78 - t39*t81) + t43*t52*(t31*t81 + t39*t78 + t54*t82) - t66*(t44*t83 + t59*t77 - t60*t80) - t71*t84 - t73*t84)*math.sin(t74)


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_torque(theta, t, p):
    """Generalized torque Q = -dU/dtheta (N m) on the Bonnet angle. 242 operations."""
    f = p[0]
    r_m = p[1]
    phi_m = p[2]
    theta_bar = p[3]
    c = p[4]
    R = p[5]
    d = p[6]
    m1 = p[7]
    m2 = p[8]
    mu0 = p[9]
    a_h = p[10]
    a_t = p[11]
    a_z = p[12]
    b_h = p[13]
    b_t = p[14]
    b_z = p[15]
    return _dipole_torque_scalars(theta, t, f, r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z)


@numba.njit(cache=True, error_model="numpy")
def dipole_torque_array(theta, t, p, out):
    """dipole_torque over 1-D arrays of equal length n; out has shape (n,)."""
    for i in range(theta.shape[0]):
        out[i] = dipole_torque(theta[i], t[i], p)


@numba.njit(cache=True, error_model="numpy")
def _dipole_torque_harmonics_scalars(theta, f, r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z):
    """dipole_torque_harmonics on scalar arguments."""
    t0 = theta + theta_bar
    t1 = 2.0*phi_m + t0
    t2 = math.cos(t1)
    t3 = (R*R)
    t4 = (1.0/t3)
    t5 = (r_m*r_m*r_m*r_m)
    t6 = (c*c)*t4*t5
    t7 = c*r_m
    t8 = t7*math.sin(phi_m)
    t9 = 2.0*theta_bar
    t10 = 3.0*phi_m + t9
    t11 = t10 + 2.0*theta
    t12 = c*math.sin(t11)
    t13 = (r_m*r_m*r_m)
    t14 = (0.3333333333333333)*t4
    t15 = t13*t14
    t16 = c*t15
    t17 = -t16*math.sin(t10) - t8
    t18 = (r_m*r_m)
    t19 = math.sqrt(9.0*(R*R*R*R) - 6.0*t18*t3*math.cos(4.0*phi_m + t9) + t5)
    t20 = 3.0*t3/(c*r_m*t19)
    t21 = t20*(d + t14*t19*t7)
    t22 = t12*t15 + t17*t21 + t8
    t23 = t7*math.cos(phi_m)
    t24 = math.cos(t11)
    t25 = -t16*math.cos(t10) + t23
    t26 = t16*t24 + t21*t25 - t23
    t27 = (t2*t2)*t6 + (t22*t22) + (t26*t26)
    t28 = t27**-1.5
    t29 = phi_m + t0
    t30 = m1/(t18 + t3)
    t31 = t30*math.cos(t29)
    t32 = t20*t25
    t33 = t17*t20
    t34 = a_h*t33 + a_t*t32
    t35 = m2*t34
    t36 = R*r_m
    t37 = 2.0*t36
    t38 = t35*t37
    t39 = t30*math.sin(t29)
    t40 = a_h*t32 - a_t*t33
    t41 = m2*t40
    t42 = t37*t41
    t43 = t27**-2.5
    t44 = math.sin(t1)
    t45 = 3.0*t44
    t46 = t2*t6
    t47 = t13*t4
    t48 = 2.0*t47
    t49 = c*t24
    t50 = t22*t49
    t51 = t12*t26
    t52 = t45*t46 - t48*t50 + t48*t51
    t53 = a_z*m2
    t54 = t30*(-R + r_m)*(R + r_m)
    t55 = (1.0/R)
    t56 = c*t18*t55
    t57 = t53*t56
    t58 = (0.6666666666666666)*t47
    t59 = t49*t58
    t60 = t12*t58
    t61 = t54*t56
    t62 = 6.0*t36
    t63 = t39*t62
    t64 = t31*t62
    t65 = -3.0*t2*t61 + t22*t63 + t26*t64
    t66 = t43*t65
    t67 = m2*t22
    t68 = m2*t26
    t69 = -t2*t57 + t34*t67 + t40*t68
    t70 = 4.0*t5*t55
    t71 = t43*(-t12*t31*t70 + t22*t64 - t26*t63 + t39*t49*t70 + t45*t61)
    t72 = (3.3333333333333335)*t47
    t73 = t65*(5.0*t44*t46 - t50*t72 + t51*t72)/t27**3.5
    t74 = (0.25)*mu0/math.pi
    t75 = b_h*t33 + b_t*t32
    t76 = m2*t75
    t77 = t37*t76
    t78 = b_h*t32 - b_t*t33
    t79 = m2*t78
    t80 = t37*t79
    t81 = b_z*m2
    t82 = t56*t81
    t83 = -t2*t82 + t67*t75 + t68*t78
    return (-t74*(t28*(t31*t38 - t39*t42) + t43*t52*(t31*t42 + t38*t39 + t53*t54) - t66*(t35*t59 - t41*t60 + t44*t57) - t69*t71 - t69*t73), -t74*(t28*(t31*t77 - t39*t80) + t43*t52*(t31*t80 + t39*t77 + t54*t81) - t66*(t44*t82 + t59*t76 - t60*t79) - t71*t83 - t73*t83),)


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_torque_harmonics(theta, p):
    """The torque's harmonics (N m): Q(theta, t) = Qc cos(2 pi f t) + Qs sin(2 pi f t) with Qc = -dA/dtheta, Qs = -dB/dtheta (f is not used). Returns (Qc, Qs). 235 operations."""
    f = p[0]
    r_m = p[1]
    phi_m = p[2]
    theta_bar = p[3]
    c = p[4]
    R = p[5]
    d = p[6]
    m1 = p[7]
    m2 = p[8]
    mu0 = p[9]
    a_h = p[10]
    a_t = p[11]
    a_z = p[12]
    b_h = p[13]
    b_t = p[14]
    b_z = p[15]
    return _dipole_torque_harmonics_scalars(theta, f, r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z)


@numba.njit(cache=True, error_model="numpy")
def dipole_torque_harmonics_array(theta, p, out):
    """dipole_torque_harmonics over 1-D arrays of equal length n; out has shape (n, 2)."""
    for i in range(theta.shape[0]):
        v = dipole_torque_harmonics(theta[i], p)
        out[i, 0] = v[0]
        out[i, 1] = v[1]


@numba.njit(cache=True, error_model="numpy")
def torque_of_harmonics(t, f, Qc, Qs):
    """Q (N m) at time t from the harmonics Qc, Qs at the drive frequency f. 8 operations."""
    t0 = 2.0*math.pi*f*t
    return Qc*math.cos(t0) + Qs*math.sin(t0)


@numba.njit(cache=True, error_model="numpy")
def magnet_pose(theta, r_m, phi_m, theta_bar, c, R, d):
    """Sheet magnet position and moment direction, rotor centre and e_h (lab frame). Returns (Px, Py, Pz, nx, ny, nz, Sx, Sy, Sz, ehx, ehy, ehz). 76 operations."""
    t0 = c*r_m
    t1 = t0*math.cos(phi_m)
    t2 = 2.0*theta_bar
    t3 = 3.0*phi_m + t2
    t4 = t3 + 2.0*theta
    t5 = (R*R)
    t6 = (0.3333333333333333)/t5
    t7 = c*(r_m*r_m*r_m)*t6
    t8 = t0*math.sin(phi_m)
    t9 = (r_m*r_m)
    t10 = theta + theta_bar
    t11 = phi_m + t10
    t12 = (1.0/(t5 + t9))
    t13 = 2.0*R*r_m*t12
    t14 = math.sqrt(9.0*(R*R*R*R) + (r_m*r_m*r_m*r_m) - 6.0*t5*t9*math.cos(4.0*phi_m + t2))
    t15 = d + t0*t14*t6
    t16 = 3.0*t5/(c*r_m*t14)
    t17 = t16*(t1 - t7*math.cos(t3))
    t18 = t16*(-t7*math.sin(t3) - t8)
    return (t1 - t7*math.cos(t4), -t7*math.sin(t4) - t8, c*t9*math.cos(2.0*phi_m + t10)/R, t13*math.cos(t11), t13*math.sin(t11), t12*(-R + r_m)*(R + r_m), t15*t17, t15*t18, 0.0, t17, t18, 0.0,)
