"""Point-dipole drive of the Bonnet angle (sheet moment along the radial material tangent).

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/magnet.py derive(moment='radial')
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
    t0 = (r_m*r_m*r_m*r_m)
    t1 = (R*R)
    t2 = (1.0/t1)
    t3 = math.cos(2.0*phi_m + theta + theta_bar)
    t4 = t2*(t3*t3)
    t5 = c*math.sin(phi_m)
    t6 = r_m*t5
    t7 = 2.0*theta_bar
    t8 = 3.0*phi_m + t7
    t9 = t8 + 2.0*theta
    t10 = math.sin(t9)
    t11 = c*(r_m*r_m*r_m)
    t12 = (0.3333333333333333)*t2
    t13 = t11*t12
    t14 = -t13*math.sin(t8) - t6
    t15 = (r_m*r_m)
    t16 = math.sqrt(9.0*(R*R*R*R) + t0 - 6.0*t1*t15*math.cos(4.0*phi_m + t7))
    t17 = (1.0/c)
    t18 = 3.0*t1*t17/(r_m*t16)
    t19 = t18*(c*r_m*t12*t16 + d)
    t20 = t10*t13 + t14*t19 + t6
    t21 = c*math.cos(phi_m)
    t22 = r_m*t21
    t23 = math.cos(t9)
    t24 = -t13*math.cos(t8) + t22
    t25 = t13*t23 + t19*t24 - t22
    t26 = (c*c)*t0*t4 + (t20*t20) + (t25*t25)
    t27 = t26**-1.5
    t28 = m2*t3/R
    t29 = a_z*t28
    t30 = t15*t2
    t31 = m1/(t30 + 1.0)
    t32 = 2.0*r_m*t31
    t33 = t18*t24
    t34 = t14*t18
    t35 = a_h*t33 - a_t*t34
    t36 = c*t30
    t37 = t21 - t23*t36
    t38 = t17*t31
    t39 = m2*t38
    t40 = t37*t39
    t41 = a_h*t34 + a_t*t33
    t42 = -t10*t36 - t5
    t43 = t39*t42
    t44 = c*t15
    t45 = m2*t20
    t46 = m2*t25
    t47 = 3.0*t38
    t48 = (-6.0*t11*t31*t4 + t20*t42*t47 + t25*t37*t47)/t26**2.5
    t49 = 2.0*math.pi*f*t
    t50 = (0.25)*mu0/math.pi
    t51 = b_z*t28
    t52 = b_h*t33 - b_t*t34
    t53 = b_h*t34 + b_t*t33
    return t50*(t27*(t29*t32 + t35*t40 + t41*t43) - t48*(-t29*t44 + t35*t46 + t41*t45))*math.cos(t49) + t50*(t27*(t32*t51 + t40*t52 + t43*t53) - t48*(-t44*t51 + t45*t53 + t46*t52))*math.sin(t49)


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_energy(theta, t, p):
    """Point-dipole energy U(theta, t) (J) of the sheet and rotor magnets. 161 operations."""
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
    t0 = (R*R)
    t1 = (1.0/t0)
    t2 = 2.0*phi_m + theta + theta_bar
    t3 = math.cos(t2)
    t4 = t1*(t3*t3)
    t5 = (r_m*r_m*r_m*r_m)
    t6 = (c*c)*t5
    t7 = c*math.sin(phi_m)
    t8 = r_m*t7
    t9 = (0.3333333333333333)*c
    t10 = 2.0*theta_bar
    t11 = 3.0*phi_m + t10
    t12 = t11 + 2.0*theta
    t13 = math.sin(t12)
    t14 = (r_m*r_m*r_m)
    t15 = t1*t14
    t16 = t13*t15
    t17 = t15*t9
    t18 = -t17*math.sin(t11) - t8
    t19 = (r_m*r_m)
    t20 = math.sqrt(9.0*(R*R*R*R) - 6.0*t0*t19*math.cos(4.0*phi_m + t10) + t5)
    t21 = (1.0/c)
    t22 = 3.0*t0*t21/(r_m*t20)
    t23 = t22*(d + r_m*t1*t20*t9)
    t24 = t16*t9 + t18*t23 + t8
    t25 = c*math.cos(phi_m)
    t26 = r_m*t25
    t27 = math.cos(t12)
    t28 = -t17*math.cos(t11) + t26
    t29 = t17*t27 + t23*t28 - t26
    t30 = (t24*t24) + (t29*t29) + t4*t6
    t31 = t30**-1.5
    t32 = (1.0/R)
    t33 = a_z*t32
    t34 = math.sin(t2)
    t35 = t1*t19
    t36 = (1.0/(t35 + 1.0))
    t37 = m1*t36
    t38 = 2.0*t37
    t39 = m2*r_m*t38
    t40 = t34*t39
    t41 = t22*t28
    t42 = t18*t22
    t43 = a_h*t42 + a_t*t41
    t44 = m2*t43
    t45 = t27*t35*t38
    t46 = a_h*t41 - a_t*t42
    t47 = c*m2
    t48 = t19*t47
    t49 = t34*t48
    t50 = t15*t27
    t51 = (0.6666666666666666)*c
    t52 = m2*t46
    t53 = t30**-2.5
    t54 = 6.0*t37
    t55 = c*t35
    t56 = t25 - t27*t55
    t57 = t21*t37
    t58 = t56*t57
    t59 = -t13*t55 - t7
    t60 = t57*t59
    t61 = -c*t14*t4*t54 + 3.0*t24*t60 + 3.0*t29*t58
    t62 = t53*t61
    t63 = t3*t34
    t64 = t1*t6*t63
    t65 = 2.0*c
    t66 = t24*t27
    t67 = t15*t66
    t68 = t16*t29
    t69 = 3.0*t64 - t65*t67 + t65*t68
    t70 = t3*t33
    t71 = m2*t24
    t72 = m2*t29
    t73 = t43*t71 + t46*t72 - t48*t70
    t74 = t35*t54
    t75 = t53*(12.0*c*t15*t37*t63 + t13*t29*t74 - t16*t38*t56 + t38*t50*t59 - t66*t74)
    t76 = (3.3333333333333335)*c
    t77 = t61*(5.0*t64 - t67*t76 + t68*t76)/t30**3.5
    t78 = 2.0*math.pi*f*t
    t79 = (0.25)*mu0/math.pi
    t80 = b_z*t32
    t81 = b_h*t42 + b_t*t41
    t82 = m2*t81
    t83 = b_h*t41 - b_t*t42
    t84 = (0.6666666666666666)*t47
    t85 = t3*t80
    t86 = -t48*t85 + t71*t81 + t72*t83
    return -t79*(t31*(2.0*m1*m2*t1*t13*t19*t36*t46 - t33*t40 - t44*t45) + t53*t69*(t39*t70 + t44*t60 + t52*t58) - t62*(-t16*t51*t52 + t33*t49 + t44*t50*t51) - t73*t75 - t73*t77)*math.cos(t78) - t79*(t31*(2.0*m1*m2*t1*t13*t19*t36*t83 - t40*t80 - t45*t82) + t53*t69*(m2*t58*t83 + t39*t85 + t60*t82) - t62*(-t16*t83*t84 + t49*t80 + t50*t81*t84) - t75*t86 - t77*t86)*math.sin(t78)


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_torque(theta, t, p):
    """Generalized torque Q = -dU/dtheta (N m) on the Bonnet angle. 271 operations."""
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
    t0 = (R*R)
    t1 = (1.0/t0)
    t2 = 2.0*phi_m + theta + theta_bar
    t3 = math.cos(t2)
    t4 = t1*(t3*t3)
    t5 = (r_m*r_m*r_m*r_m)
    t6 = (c*c)*t5
    t7 = c*math.sin(phi_m)
    t8 = r_m*t7
    t9 = (0.3333333333333333)*c
    t10 = 2.0*theta_bar
    t11 = 3.0*phi_m + t10
    t12 = t11 + 2.0*theta
    t13 = math.sin(t12)
    t14 = (r_m*r_m*r_m)
    t15 = t1*t14
    t16 = t13*t15
    t17 = t15*t9
    t18 = -t17*math.sin(t11) - t8
    t19 = (r_m*r_m)
    t20 = math.sqrt(9.0*(R*R*R*R) - 6.0*t0*t19*math.cos(4.0*phi_m + t10) + t5)
    t21 = (1.0/c)
    t22 = 3.0*t0*t21/(r_m*t20)
    t23 = t22*(d + r_m*t1*t20*t9)
    t24 = t16*t9 + t18*t23 + t8
    t25 = c*math.cos(phi_m)
    t26 = r_m*t25
    t27 = math.cos(t12)
    t28 = -t17*math.cos(t11) + t26
    t29 = t17*t27 + t23*t28 - t26
    t30 = (t24*t24) + (t29*t29) + t4*t6
    t31 = t30**-1.5
    t32 = (1.0/R)
    t33 = a_z*t32
    t34 = math.sin(t2)
    t35 = t1*t19
    t36 = (1.0/(t35 + 1.0))
    t37 = m1*t36
    t38 = 2.0*t37
    t39 = m2*r_m*t38
    t40 = t34*t39
    t41 = t22*t28
    t42 = t18*t22
    t43 = a_h*t42 + a_t*t41
    t44 = m2*t43
    t45 = t27*t35*t38
    t46 = a_h*t41 - a_t*t42
    t47 = c*m2
    t48 = t19*t47
    t49 = t34*t48
    t50 = t15*t27
    t51 = (0.6666666666666666)*c
    t52 = m2*t46
    t53 = t30**-2.5
    t54 = 6.0*t37
    t55 = c*t35
    t56 = t25 - t27*t55
    t57 = t21*t37
    t58 = t56*t57
    t59 = -t13*t55 - t7
    t60 = t57*t59
    t61 = -c*t14*t4*t54 + 3.0*t24*t60 + 3.0*t29*t58
    t62 = t53*t61
    t63 = t3*t34
    t64 = t1*t6*t63
    t65 = 2.0*c
    t66 = t24*t27
    t67 = t15*t66
    t68 = t16*t29
    t69 = 3.0*t64 - t65*t67 + t65*t68
    t70 = t3*t33
    t71 = m2*t24
    t72 = m2*t29
    t73 = t43*t71 + t46*t72 - t48*t70
    t74 = t35*t54
    t75 = t53*(12.0*c*t15*t37*t63 + t13*t29*t74 - t16*t38*t56 + t38*t50*t59 - t66*t74)
    t76 = (3.3333333333333335)*c
    t77 = t61*(5.0*t64 - t67*t76 + t68*t76)/t30**3.5
    t78 = (0.25)*mu0/math.pi
    t79 = b_z*t32
    t80 = b_h*t42 + b_t*t41
    t81 = m2*t80
    t82 = b_h*t41 - b_t*t42
    t83 = (0.6666666666666666)*t47
    t84 = t3*t79
    t85 = -t48*t84 + t71*t80 + t72*t82
    return (-t78*(t31*(2.0*m1*m2*t1*t13*t19*t36*t46 - t33*t40 - t44*t45) + t53*t69*(t39*t70 + t44*t60 + t52*t58) - t62*(-t16*t51*t52 + t33*t49 + t44*t50*t51) - t73*t75 - t73*t77), -t78*(t31*(2.0*m1*m2*t1*t13*t19*t36*t82 - t40*t79 - t45*t81) + t53*t69*(m2*t58*t82 + t39*t84 + t60*t81) - t62*(-t16*t82*t83 + t49*t79 + t50*t80*t83) - t75*t85 - t77*t85),)


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_torque_harmonics(theta, p):
    """The torque's harmonics (N m): Q(theta, t) = Qc cos(2 pi f t) + Qs sin(2 pi f t) with Qc = -dA/dtheta, Qs = -dB/dtheta (f is not used). Returns (Qc, Qs). 264 operations."""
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
    """Sheet magnet position and moment direction, rotor centre and e_h (lab frame). Returns (Px, Py, Pz, nx, ny, nz, Sx, Sy, Sz, ehx, ehy, ehz). 79 operations."""
    t0 = c*math.cos(phi_m)
    t1 = r_m*t0
    t2 = 2.0*theta_bar
    t3 = 3.0*phi_m + t2
    t4 = t3 + 2.0*theta
    t5 = math.cos(t4)
    t6 = (R*R)
    t7 = (1.0/t6)
    t8 = (0.3333333333333333)*c*t7
    t9 = (r_m*r_m*r_m)*t8
    t10 = c*math.sin(phi_m)
    t11 = r_m*t10
    t12 = math.sin(t4)
    t13 = (r_m*r_m)
    t14 = math.cos(2.0*phi_m + theta + theta_bar)/R
    t15 = t13*t7
    t16 = c*t15
    t17 = (1.0/c)
    t18 = (1.0/(t15 + 1.0))
    t19 = t17*t18
    t20 = math.sqrt(9.0*(R*R*R*R) + (r_m*r_m*r_m*r_m) - 6.0*t13*t6*math.cos(4.0*phi_m + t2))
    t21 = d + r_m*t20*t8
    t22 = 3.0*t17*t6/(r_m*t20)
    t23 = t22*(t1 - t9*math.cos(t3))
    t24 = t22*(-t11 - t9*math.sin(t3))
    return (t1 - t5*t9, -t11 - t12*t9, c*t13*t14, t19*(t0 - t16*t5), t19*(-t10 - t12*t16), 2.0*r_m*t14*t18, t21*t23, t21*t24, 0.0, t23, t24, 0.0,)
