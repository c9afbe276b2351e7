"""Point-dipole drive of the Bonnet angle (sheet moment along the radial material tangent).

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/magnet.py derive(moment='radial')
Sources sha256: e7639a644ceeb894 (derive/__init__.py, derive/codegen.py, derive/geometry.py, derive/magnet.py, derive/phases.py, derive/record.py, derive/unit_phases.py)
SymPy 1.14.0; CodegenConfig(cse=True, cancellation_free=True, fastmath=False, contract=False, error_model='numpy', unit_phases=('theta', 'phi_m', 'theta_bar'), cycle_phases=(('omega_D_t', 'f', 't'),), sqrt_powers=True, array_loops='plain', parallel_min=16384, nonnegative=())
"""

import math

import numba
import numpy

DIPOLE_ENERGY_P = ('f', 'r_m', 'phi_m', 'theta_bar', 'c', 'R', 'd', 'm1', 'm2', 'mu0', 'a_h', 'a_t', 'a_z', 'b_h', 'b_t', 'b_z')
DIPOLE_TORQUE_P = ('f', 'r_m', 'phi_m', 'theta_bar', 'c', 'R', 'd', 'm1', 'm2', 'mu0', 'a_h', 'a_t', 'a_z', 'b_h', 'b_t', 'b_z')
DIPOLE_TORQUE_HARMONICS_P = ('f', 'r_m', 'phi_m', 'theta_bar', 'c', 'R', 'd', 'm1', 'm2', 'mu0', 'a_h', 'a_t', 'a_z', 'b_h', 'b_t', 'b_z')


SINCOS_LIMIT = 1048576.0
INVPIO2 = 0.6366197723675814
PIO2_1 = 1.5707963267341256
PIO2_2 = 6.077100506303966e-11
PIO2_2T = 2.0222662487959506e-21
PIO2_3 = 2.0222662487111665e-21
PIO2_3T = 8.4784276603689e-32
S1 = -0.16666666666666632
S2 = 0.00833333333332249
S3 = -0.0001984126982985795
S4 = 2.7557313707070068e-06
S5 = -2.5050760253406863e-08
S6 = 1.58969099521155e-10
C1 = 0.0416666666666666
C2 = -0.001388888888887411
C3 = 2.480158728947673e-05
C4 = -2.7557314351390663e-07
C5 = 2.087572321298175e-09
C6 = -1.1359647557788195e-11


@numba.njit(cache=True, error_model="numpy", inline='always')
def _reduce_pio2(x):
    """x = fn pi/2 + y0 + y1 for |x| <= SINCOS_LIMIT, branch-free: (fn, y0, y1)."""
    fn = math.floor(x * INVPIO2 + 0.5)
    t = x - fn * PIO2_1
    w = fn * PIO2_2
    r = t - w
    w = fn * PIO2_2T - ((t - r) - w)
    y0 = r - w
    # third round, within 2^-50 |x| of a multiple of pi/2 (where t - w above was exact)
    w3 = fn * PIO2_3
    r3 = r - w3
    w3 = fn * PIO2_3T - ((r - r3) - w3)
    y3 = r3 - w3
    deep = abs(y0) < abs(x) * 8.881784197001252e-16
    r = r3 if deep else r
    w = w3 if deep else w
    y0 = y3 if deep else y0
    return fn, y0, (r - y0) - w


@numba.njit(cache=True, error_model="numpy", inline='always')
def _sincos_pio2(fn, y0, y1):
    """(sin, cos) of fn pi/2 + y0 + y1, |y0| <= pi/4 and |y1| <= ulp(y0)/2: fdlibm's kernels."""
    z = y0 * y0
    zz = z * z
    v = z * y0
    rs = S2 + z * (S3 + z * S4) + z * zz * (S5 + z * S6)
    s = y0 - ((z * (0.5 * y1 - v * rs) - y1) - v * S1)
    rc = z * (C1 + z * (C2 + z * C3)) + zz * zz * (C4 + z * (C5 + z * C6))
    hz = 0.5 * z
    u = 1.0 - hz
    c = u + (((1.0 - u) - hz) + (z * rc - y0 * y1))
    quadrant = int(fn) & 3
    odd = (quadrant & 1) == 1
    sin_x = c if odd else s
    cos_x = s if odd else c
    sin_x = -sin_x if quadrant >= 2 else sin_x
    cos_x = -cos_x if (quadrant == 1) | (quadrant == 2) else cos_x
    return sin_x, cos_x


@numba.njit(cache=True, error_model="numpy", inline='always')
def _sincos_reduced(x):
    """(sin x, cos x) for |x| <= SINCOS_LIMIT, branch-free (LLVM vectorizes it); < 1 ulp."""
    fn, y0, y1 = _reduce_pio2(x)
    return _sincos_pio2(fn, y0, y1)


@numba.njit(cache=True, error_model="numpy")
def _sincos(x):
    """(sin x, cos x) for every x: _sincos_reduced within SINCOS_LIMIT, libm beyond."""
    if abs(x) <= SINCOS_LIMIT:
        return _sincos_reduced(x)
    return math.sin(x), math.cos(x)


TWO_PI = 6.283185307179586
CYCLE_S3 = -0.16666666666666666
CYCLE_S5 = 0.008333333333333333
CYCLE_S7 = -0.0001984126984126984
CYCLE_C4 = 0.041666666666666664
CYCLE_C6 = -0.001388888888888889
CYCLE_C8 = 2.48015873015873e-05
CYCLE_SIN = numpy.array((0.0, 0.0980171403295606, 0.19509032201612828, 0.2902846772544624, 0.3826834323650898, 0.47139673682599764, 0.5555702330196022, 0.6343932841636455, 0.7071067811865476, 0.773010453362737, 0.8314696123025452, 0.881921264348355, 0.9238795325112867, 0.9569403357322088, 0.9807852804032304, 0.9951847266721969, 1.0, 0.9951847266721969, 0.9807852804032304, 0.9569403357322088, 0.9238795325112867, 0.881921264348355, 0.8314696123025452, 0.773010453362737, 0.7071067811865476, 0.6343932841636455, 0.5555702330196022, 0.47139673682599764, 0.3826834323650898, 0.2902846772544624, 0.19509032201612828, 0.0980171403295606, 0.0, -0.0980171403295606, -0.19509032201612828, -0.2902846772544624, -0.3826834323650898, -0.47139673682599764, -0.5555702330196022, -0.6343932841636455, -0.7071067811865476, -0.773010453362737, -0.8314696123025452, -0.881921264348355, -0.9238795325112867, -0.9569403357322088, -0.9807852804032304, -0.9951847266721969, -1.0, -0.9951847266721969, -0.9807852804032304, -0.9569403357322088, -0.9238795325112867, -0.881921264348355, -0.8314696123025452, -0.773010453362737, -0.7071067811865476, -0.6343932841636455, -0.5555702330196022, -0.47139673682599764, -0.3826834323650898, -0.2902846772544624, -0.19509032201612828, -0.0980171403295606))
CYCLE_COS = numpy.array((1.0, 0.9951847266721969, 0.9807852804032304, 0.9569403357322088, 0.9238795325112867, 0.881921264348355, 0.8314696123025452, 0.773010453362737, 0.7071067811865476, 0.6343932841636455, 0.5555702330196022, 0.47139673682599764, 0.3826834323650898, 0.2902846772544624, 0.19509032201612828, 0.0980171403295606, 0.0, -0.0980171403295606, -0.19509032201612828, -0.2902846772544624, -0.3826834323650898, -0.47139673682599764, -0.5555702330196022, -0.6343932841636455, -0.7071067811865476, -0.773010453362737, -0.8314696123025452, -0.881921264348355, -0.9238795325112867, -0.9569403357322088, -0.9807852804032304, -0.9951847266721969, -1.0, -0.9951847266721969, -0.9807852804032304, -0.9569403357322088, -0.9238795325112867, -0.881921264348355, -0.8314696123025452, -0.773010453362737, -0.7071067811865476, -0.6343932841636455, -0.5555702330196022, -0.47139673682599764, -0.3826834323650898, -0.2902846772544624, -0.19509032201612828, -0.0980171403295606, 0.0, 0.0980171403295606, 0.19509032201612828, 0.2902846772544624, 0.3826834323650898, 0.47139673682599764, 0.5555702330196022, 0.6343932841636455, 0.7071067811865476, 0.773010453362737, 0.8314696123025452, 0.881921264348355, 0.9238795325112867, 0.9569403357322088, 0.9807852804032304, 0.9951847266721969))


@numba.njit(cache=True, error_model="numpy", inline='always')
def _cycle_sincos(a, b):
    """(sin, cos) of 2 pi a b, reduced in whole cycles and 64ths of one, exactly: a b = p + e
    (Dekker's product, Numba's math has no fma), u = p - rint(p), r = u - k/64, so the angle
    2 pi (r + e), |.| <= pi/64, is within 2 u of the exact reduced one for any a b; Taylor's
    polynomials there, then the angle sum with the table's 2 pi k/64 (< 3 u)."""
    p = a * b
    x = 134217729.0 * a  # 2^27 + 1: splits a and b into 26-bit halves
    a_hi = x - (x - a)
    a_lo = a - a_hi
    x = 134217729.0 * b
    b_hi = x - (x - b)
    b_lo = b - b_hi
    e = ((a_hi * b_hi - p) + a_hi * b_lo + a_lo * b_hi) + a_lo * b_lo
    # nearest integers by rint: floor(p + 0.5) rounds p + 0.5 first (up, for p just below
    # 1/2), and the remainder is then 2^-54 of a cycle off exact
    u = p - numpy.rint(p)
    k = numpy.rint(64.0 * u)
    y = TWO_PI * ((u - k * 0.015625) + e)
    z = y * y
    s = y + (y * z) * (CYCLE_S3 + z * (CYCLE_S5 + z * CYCLE_S7))
    c = 1.0 + z * (-0.5 + z * (CYCLE_C4 + z * (CYCLE_C6 + z * CYCLE_C8)))
    j = int(k) & 63
    sin_k = CYCLE_SIN[j]
    cos_k = CYCLE_COS[j]
    return sin_k * c + cos_k * s, cos_k * c - sin_k * s


@numba.njit(cache=True, error_model="numpy")
def _dipole_energy_scalars(theta, t, f, r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z):
    """dipole_energy on scalar arguments."""
    sin_theta, cos_theta = _sincos(theta)
    sin_phi_m, cos_phi_m = _sincos(phi_m)
    sin_theta_bar, cos_theta_bar = _sincos(theta_bar)
    sin_omega_D_t, cos_omega_D_t = _cycle_sincos(f, t)
    cos_2phi_m = (cos_phi_m*cos_phi_m) - (sin_phi_m*sin_phi_m)
    sin_2phi_m = 2.0*cos_phi_m*sin_phi_m
    cos_3phi_m = cos_2phi_m*cos_phi_m - sin_2phi_m*sin_phi_m
    sin_3phi_m = cos_2phi_m*sin_phi_m + cos_phi_m*sin_2phi_m
    cos_2theta_bar = (cos_theta_bar*cos_theta_bar) - (sin_theta_bar*sin_theta_bar)
    sin_2theta_bar = 2.0*cos_theta_bar*sin_theta_bar
    cos_3phi_m_2theta_bar = cos_2theta_bar*cos_3phi_m - sin_2theta_bar*sin_3phi_m
    sin_3phi_m_2theta_bar = cos_2theta_bar*sin_3phi_m + cos_3phi_m*sin_2theta_bar
    cos_2theta = (cos_theta*cos_theta) - (sin_theta*sin_theta)
    sin_2theta = 2.0*cos_theta*sin_theta
    cos_2theta_3phi_m = cos_2theta*cos_3phi_m - sin_2theta*sin_3phi_m
    sin_2theta_3phi_m = cos_2theta*sin_3phi_m + cos_3phi_m*sin_2theta
    cos_2theta_3phi_m_2theta_bar = cos_2theta_3phi_m*cos_2theta_bar - sin_2theta_3phi_m*sin_2theta_bar
    sin_2theta_3phi_m_2theta_bar = cos_2theta_3phi_m*sin_2theta_bar + cos_2theta_bar*sin_2theta_3phi_m
    cos_4phi_m = cos_3phi_m*cos_phi_m - sin_3phi_m*sin_phi_m
    sin_4phi_m = cos_3phi_m*sin_phi_m + cos_phi_m*sin_3phi_m
    cos_4phi_m_2theta_bar = cos_2theta_bar*cos_4phi_m - sin_2theta_bar*sin_4phi_m
    cos_theta_2phi_m = cos_2phi_m*cos_theta - sin_2phi_m*sin_theta
    sin_theta_2phi_m = cos_2phi_m*sin_theta + cos_theta*sin_2phi_m
    cos_theta_2phi_m_theta_bar = cos_theta_2phi_m*cos_theta_bar - sin_theta_2phi_m*sin_theta_bar
    t0 = (r_m*r_m*r_m*r_m)
    t1 = (R*R)
    t2 = (1.0/t1)
    t3 = (cos_theta_2phi_m_theta_bar*cos_theta_2phi_m_theta_bar)*t2
    t4 = c*cos_phi_m
    t5 = r_m*t4
    t6 = c*(r_m*r_m*r_m)
    t7 = (0.3333333333333333)*t2
    t8 = t6*t7
    t9 = -cos_3phi_m_2theta_bar*t8 + t5
    t10 = (r_m*r_m)
    t11 = math.sqrt(9.0*(R*R*R*R) - 6.0*cos_4phi_m_2theta_bar*t1*t10 + t0)
    t12 = (1.0/c)
    t13 = 3.0*t1*t12/(r_m*t11)
    t14 = t13*(c*r_m*t11*t7 + d)
    t15 = cos_2theta_3phi_m_2theta_bar*t8 + t14*t9 - t5
    t16 = c*sin_phi_m
    t17 = r_m*t16
    t18 = -sin_3phi_m_2theta_bar*t8 - t17
    t19 = sin_2theta_3phi_m_2theta_bar*t8 + t14*t18 + t17
    t20 = (c*c)*t0*t3 + (t15*t15) + (t19*t19)
    t21 = (1.0/(t20*math.sqrt(t20)))
    t22 = cos_theta_2phi_m_theta_bar*m2/R
    t23 = a_z*t22
    t24 = t10*t2
    t25 = m1/(t24 + 1.0)
    t26 = 2.0*r_m*t25
    t27 = t13*t9
    t28 = t13*t18
    t29 = a_h*t27 - a_t*t28
    t30 = c*t24
    t31 = -cos_2theta_3phi_m_2theta_bar*t30 + t4
    t32 = t12*t25
    t33 = m2*t32
    t34 = t31*t33
    t35 = a_h*t28 + a_t*t27
    t36 = -sin_2theta_3phi_m_2theta_bar*t30 - t16
    t37 = t33*t36
    t38 = c*t10
    t39 = m2*t15
    t40 = m2*t19
    t41 = 3.0*t32
    t42 = (t15*t31*t41 + t19*t36*t41 - 6.0*t25*t3*t6)/((t20*t20)*math.sqrt(t20))
    t43 = (0.25)*mu0/math.pi
    t44 = b_z*t22
    t45 = b_h*t27 - b_t*t28
    t46 = b_h*t28 + b_t*t27
    return cos_omega_D_t*t43*(t21*(t23*t26 + t29*t34 + t35*t37) - t42*(-t23*t38 + t29*t39 + t35*t40)) + sin_omega_D_t*t43*(t21*(t26*t44 + t34*t45 + t37*t46) - t42*(-t38*t44 + t39*t45 + t40*t46))


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_energy(theta, t, p):
    """Point-dipole energy U(theta, t) (J) of the sheet and rotor magnets. 195 operations."""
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
    sin_theta, cos_theta = _sincos(theta)
    sin_phi_m, cos_phi_m = _sincos(phi_m)
    sin_theta_bar, cos_theta_bar = _sincos(theta_bar)
    sin_omega_D_t, cos_omega_D_t = _cycle_sincos(f, t)
    cos_2phi_m = (cos_phi_m*cos_phi_m) - (sin_phi_m*sin_phi_m)
    sin_2phi_m = 2.0*cos_phi_m*sin_phi_m
    cos_3phi_m = cos_2phi_m*cos_phi_m - sin_2phi_m*sin_phi_m
    sin_3phi_m = cos_2phi_m*sin_phi_m + cos_phi_m*sin_2phi_m
    cos_2theta_bar = (cos_theta_bar*cos_theta_bar) - (sin_theta_bar*sin_theta_bar)
    sin_2theta_bar = 2.0*cos_theta_bar*sin_theta_bar
    cos_3phi_m_2theta_bar = cos_2theta_bar*cos_3phi_m - sin_2theta_bar*sin_3phi_m
    sin_3phi_m_2theta_bar = cos_2theta_bar*sin_3phi_m + cos_3phi_m*sin_2theta_bar
    cos_theta_2phi_m = cos_2phi_m*cos_theta - sin_2phi_m*sin_theta
    sin_theta_2phi_m = cos_2phi_m*sin_theta + cos_theta*sin_2phi_m
    cos_theta_2phi_m_theta_bar = cos_theta_2phi_m*cos_theta_bar - sin_theta_2phi_m*sin_theta_bar
    sin_theta_2phi_m_theta_bar = cos_theta_2phi_m*sin_theta_bar + cos_theta_bar*sin_theta_2phi_m
    cos_2theta = (cos_theta*cos_theta) - (sin_theta*sin_theta)
    sin_2theta = 2.0*cos_theta*sin_theta
    cos_2theta_3phi_m = cos_2theta*cos_3phi_m - sin_2theta*sin_3phi_m
    sin_2theta_3phi_m = cos_2theta*sin_3phi_m + cos_3phi_m*sin_2theta
    cos_2theta_3phi_m_2theta_bar = cos_2theta_3phi_m*cos_2theta_bar - sin_2theta_3phi_m*sin_2theta_bar
    sin_2theta_3phi_m_2theta_bar = cos_2theta_3phi_m*sin_2theta_bar + cos_2theta_bar*sin_2theta_3phi_m
    cos_4phi_m = cos_3phi_m*cos_phi_m - sin_3phi_m*sin_phi_m
    sin_4phi_m = cos_3phi_m*sin_phi_m + cos_phi_m*sin_3phi_m
    cos_4phi_m_2theta_bar = cos_2theta_bar*cos_4phi_m - sin_2theta_bar*sin_4phi_m
    t0 = (R*R)
    t1 = (1.0/t0)
    t2 = (cos_theta_2phi_m_theta_bar*cos_theta_2phi_m_theta_bar)*t1
    t3 = (r_m*r_m*r_m*r_m)
    t4 = (c*c)*t3
    t5 = c*cos_phi_m
    t6 = r_m*t5
    t7 = (r_m*r_m*r_m)
    t8 = t1*t7
    t9 = (0.3333333333333333)*c
    t10 = t8*t9
    t11 = -cos_3phi_m_2theta_bar*t10 + t6
    t12 = (r_m*r_m)
    t13 = math.sqrt(9.0*(R*R*R*R) - 6.0*cos_4phi_m_2theta_bar*t0*t12 + t3)
    t14 = (1.0/c)
    t15 = 3.0*t0*t14/(r_m*t13)
    t16 = t15*(d + r_m*t1*t13*t9)
    t17 = cos_2theta_3phi_m_2theta_bar*t10 + t11*t16 - t6
    t18 = c*sin_phi_m
    t19 = r_m*t18
    t20 = sin_2theta_3phi_m_2theta_bar*t8
    t21 = -sin_3phi_m_2theta_bar*t10 - t19
    t22 = t16*t21 + t19 + t20*t9
    t23 = (t17*t17) + t2*t4 + (t22*t22)
    t24 = (1.0/(t23*math.sqrt(t23)))
    t25 = (1.0/R)
    t26 = a_z*t25
    t27 = t1*t12
    t28 = (1.0/(t27 + 1.0))
    t29 = m1*t28
    t30 = 2.0*t29
    t31 = m2*r_m*t30
    t32 = sin_theta_2phi_m_theta_bar*t31
    t33 = t11*t15
    t34 = t15*t21
    t35 = a_h*t34 + a_t*t33
    t36 = m2*t35
    t37 = cos_2theta_3phi_m_2theta_bar*t27*t30
    t38 = a_h*t33 - a_t*t34
    t39 = (1.0/((t23*t23)*math.sqrt(t23)))
    t40 = cos_theta_2phi_m_theta_bar*sin_theta_2phi_m_theta_bar
    t41 = t1*t4*t40
    t42 = 2.0*c
    t43 = cos_2theta_3phi_m_2theta_bar*t22
    t44 = t43*t8
    t45 = t17*t20
    t46 = 3.0*t41 - t42*t44 + t42*t45
    t47 = cos_theta_2phi_m_theta_bar*t26
    t48 = m2*t38
    t49 = c*t27
    t50 = -cos_2theta_3phi_m_2theta_bar*t49 + t5
    t51 = t14*t29
    t52 = t50*t51
    t53 = -sin_2theta_3phi_m_2theta_bar*t49 - t18
    t54 = t51*t53
    t55 = c*m2
    t56 = t12*t55
    t57 = sin_theta_2phi_m_theta_bar*t56
    t58 = cos_2theta_3phi_m_2theta_bar*t8
    t59 = (0.6666666666666666)*c
    t60 = 6.0*t29
    t61 = -c*t2*t60*t7 + 3.0*t17*t52 + 3.0*t22*t54
    t62 = t39*t61
    t63 = m2*t17
    t64 = m2*t22
    t65 = t35*t64 + t38*t63 - t47*t56
    t66 = t27*t60
    t67 = t39*(12.0*c*t29*t40*t8 + sin_2theta_3phi_m_2theta_bar*t17*t66 - t20*t30*t50 + t30*t53*t58 - t43*t66)
    t68 = (3.3333333333333335)*c
    t69 = t61*(5.0*t41 - t44*t68 + t45*t68)/((t23*t23*t23)*math.sqrt(t23))
    t70 = (0.25)*mu0/math.pi
    t71 = b_z*t25
    t72 = b_h*t34 + b_t*t33
    t73 = m2*t72
    t74 = b_h*t33 - b_t*t34
    t75 = cos_theta_2phi_m_theta_bar*t71
    t76 = (0.6666666666666666)*t55
    t77 = -t56*t75 + t63*t74 + t64*t72
    return -cos_omega_D_t*t70*(t24*(2.0*m1*m2*sin_2theta_3phi_m_2theta_bar*t1*t12*t28*t38 - t26*t32 - t36*t37) + t39*t46*(t31*t47 + t36*t54 + t48*t52) - t62*(-t20*t48*t59 + t26*t57 + t36*t58*t59) - t65*t67 - t65*t69) - sin_omega_D_t*t70*(t24*(2.0*m1*m2*sin_2theta_3phi_m_2theta_bar*t1*t12*t28*t74 - t32*t71 - t37*t73) + t39*t46*(m2*t52*t74 + t31*t75 + t54*t73) - t62*(-t20*t74*t76 + t57*t71 + t58*t72*t76) - t67*t77 - t69*t77)


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_torque(theta, t, p):
    """Generalized torque Q = -dU/dtheta (N m) on the Bonnet angle. 307 operations."""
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
    sin_theta, cos_theta = _sincos(theta)
    sin_phi_m, cos_phi_m = _sincos(phi_m)
    sin_theta_bar, cos_theta_bar = _sincos(theta_bar)
    cos_2phi_m = (cos_phi_m*cos_phi_m) - (sin_phi_m*sin_phi_m)
    sin_2phi_m = 2.0*cos_phi_m*sin_phi_m
    cos_3phi_m = cos_2phi_m*cos_phi_m - sin_2phi_m*sin_phi_m
    sin_3phi_m = cos_2phi_m*sin_phi_m + cos_phi_m*sin_2phi_m
    cos_2theta_bar = (cos_theta_bar*cos_theta_bar) - (sin_theta_bar*sin_theta_bar)
    sin_2theta_bar = 2.0*cos_theta_bar*sin_theta_bar
    cos_3phi_m_2theta_bar = cos_2theta_bar*cos_3phi_m - sin_2theta_bar*sin_3phi_m
    sin_3phi_m_2theta_bar = cos_2theta_bar*sin_3phi_m + cos_3phi_m*sin_2theta_bar
    cos_theta_2phi_m = cos_2phi_m*cos_theta - sin_2phi_m*sin_theta
    sin_theta_2phi_m = cos_2phi_m*sin_theta + cos_theta*sin_2phi_m
    cos_theta_2phi_m_theta_bar = cos_theta_2phi_m*cos_theta_bar - sin_theta_2phi_m*sin_theta_bar
    sin_theta_2phi_m_theta_bar = cos_theta_2phi_m*sin_theta_bar + cos_theta_bar*sin_theta_2phi_m
    cos_2theta = (cos_theta*cos_theta) - (sin_theta*sin_theta)
    sin_2theta = 2.0*cos_theta*sin_theta
    cos_2theta_3phi_m = cos_2theta*cos_3phi_m - sin_2theta*sin_3phi_m
    sin_2theta_3phi_m = cos_2theta*sin_3phi_m + cos_3phi_m*sin_2theta
    cos_2theta_3phi_m_2theta_bar = cos_2theta_3phi_m*cos_2theta_bar - sin_2theta_3phi_m*sin_2theta_bar
    sin_2theta_3phi_m_2theta_bar = cos_2theta_3phi_m*sin_2theta_bar + cos_2theta_bar*sin_2theta_3phi_m
    cos_4phi_m = cos_3phi_m*cos_phi_m - sin_3phi_m*sin_phi_m
    sin_4phi_m = cos_3phi_m*sin_phi_m + cos_phi_m*sin_3phi_m
    cos_4phi_m_2theta_bar = cos_2theta_bar*cos_4phi_m - sin_2theta_bar*sin_4phi_m
    t0 = (R*R)
    t1 = (1.0/t0)
    t2 = (cos_theta_2phi_m_theta_bar*cos_theta_2phi_m_theta_bar)*t1
    t3 = (r_m*r_m*r_m*r_m)
    t4 = (c*c)*t3
    t5 = c*cos_phi_m
    t6 = r_m*t5
    t7 = (r_m*r_m*r_m)
    t8 = t1*t7
    t9 = (0.3333333333333333)*c
    t10 = t8*t9
    t11 = -cos_3phi_m_2theta_bar*t10 + t6
    t12 = (r_m*r_m)
    t13 = math.sqrt(9.0*(R*R*R*R) - 6.0*cos_4phi_m_2theta_bar*t0*t12 + t3)
    t14 = (1.0/c)
    t15 = 3.0*t0*t14/(r_m*t13)
    t16 = t15*(d + r_m*t1*t13*t9)
    t17 = cos_2theta_3phi_m_2theta_bar*t10 + t11*t16 - t6
    t18 = c*sin_phi_m
    t19 = r_m*t18
    t20 = sin_2theta_3phi_m_2theta_bar*t8
    t21 = -sin_3phi_m_2theta_bar*t10 - t19
    t22 = t16*t21 + t19 + t20*t9
    t23 = (t17*t17) + t2*t4 + (t22*t22)
    t24 = (1.0/(t23*math.sqrt(t23)))
    t25 = (1.0/R)
    t26 = a_z*t25
    t27 = t1*t12
    t28 = (1.0/(t27 + 1.0))
    t29 = m1*t28
    t30 = 2.0*t29
    t31 = m2*r_m*t30
    t32 = sin_theta_2phi_m_theta_bar*t31
    t33 = t11*t15
    t34 = t15*t21
    t35 = a_h*t34 + a_t*t33
    t36 = m2*t35
    t37 = cos_2theta_3phi_m_2theta_bar*t27*t30
    t38 = a_h*t33 - a_t*t34
    t39 = (1.0/((t23*t23)*math.sqrt(t23)))
    t40 = cos_theta_2phi_m_theta_bar*sin_theta_2phi_m_theta_bar
    t41 = t1*t4*t40
    t42 = 2.0*c
    t43 = cos_2theta_3phi_m_2theta_bar*t22
    t44 = t43*t8
    t45 = t17*t20
    t46 = 3.0*t41 - t42*t44 + t42*t45
    t47 = cos_theta_2phi_m_theta_bar*t26
    t48 = m2*t38
    t49 = c*t27
    t50 = -cos_2theta_3phi_m_2theta_bar*t49 + t5
    t51 = t14*t29
    t52 = t50*t51
    t53 = -sin_2theta_3phi_m_2theta_bar*t49 - t18
    t54 = t51*t53
    t55 = c*m2
    t56 = t12*t55
    t57 = sin_theta_2phi_m_theta_bar*t56
    t58 = cos_2theta_3phi_m_2theta_bar*t8
    t59 = (0.6666666666666666)*c
    t60 = 6.0*t29
    t61 = -c*t2*t60*t7 + 3.0*t17*t52 + 3.0*t22*t54
    t62 = t39*t61
    t63 = m2*t17
    t64 = m2*t22
    t65 = t35*t64 + t38*t63 - t47*t56
    t66 = t27*t60
    t67 = t39*(12.0*c*t29*t40*t8 + sin_2theta_3phi_m_2theta_bar*t17*t66 - t20*t30*t50 + t30*t53*t58 - t43*t66)
    t68 = (3.3333333333333335)*c
    t69 = t61*(5.0*t41 - t44*t68 + t45*t68)/((t23*t23*t23)*math.sqrt(t23))
    t70 = (0.25)*mu0/math.pi
    t71 = b_z*t25
    t72 = b_h*t34 + b_t*t33
    t73 = m2*t72
    t74 = b_h*t33 - b_t*t34
    t75 = cos_theta_2phi_m_theta_bar*t71
    t76 = (0.6666666666666666)*t55
    t77 = -t56*t75 + t63*t74 + t64*t72
    return (-t70*(t24*(2.0*m1*m2*sin_2theta_3phi_m_2theta_bar*t1*t12*t28*t38 - t26*t32 - t36*t37) + t39*t46*(t31*t47 + t36*t54 + t48*t52) - t62*(-t20*t48*t59 + t26*t57 + t36*t58*t59) - t65*t67 - t65*t69), -t70*(t24*(2.0*m1*m2*sin_2theta_3phi_m_2theta_bar*t1*t12*t28*t74 - t32*t71 - t37*t73) + t39*t46*(m2*t52*t74 + t31*t75 + t54*t73) - t62*(-t20*t74*t76 + t57*t71 + t58*t72*t76) - t67*t77 - t69*t77),)


@numba.njit(cache=True, error_model="numpy", inline='always')
def dipole_torque_harmonics(theta, p):
    """The torque's harmonics (N m): Q(theta, t) = Qc cos(2 pi f t) + Qs sin(2 pi f t) with Qc = -dA/dtheta, Qs = -dB/dtheta (f is not used). Returns (Qc, Qs). 305 operations."""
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


@numba.njit(cache=True, error_model="numpy", inline='always')
def _torque_of_harmonics_phases(t, f, Qc, Qs, cos_omega_D_t, sin_omega_D_t):
    """torque_of_harmonics of the unit phases e^(i angle) of omega_D_t."""
    return Qc*cos_omega_D_t + Qs*sin_omega_D_t


@numba.njit(cache=True, error_model="numpy")
def torque_of_harmonics(t, f, Qc, Qs):
    """Q (N m) at time t from the harmonics Qc, Qs at the drive frequency f. 3 operations."""
    sin_omega_D_t, cos_omega_D_t = _cycle_sincos(f, t)
    return _torque_of_harmonics_phases(t, f, Qc, Qs, cos_omega_D_t, sin_omega_D_t)


@numba.njit(cache=True, error_model="numpy", inline='always')
def _magnet_pose_phases(cos_theta, sin_theta, r_m, cos_phi_m, sin_phi_m, cos_theta_bar, sin_theta_bar, c, R, d):
    """magnet_pose of the unit phases e^(i angle) of theta, phi_m, theta_bar."""
    cos_2phi_m = (cos_phi_m*cos_phi_m) - (sin_phi_m*sin_phi_m)
    sin_2phi_m = 2.0*cos_phi_m*sin_phi_m
    cos_3phi_m = cos_2phi_m*cos_phi_m - sin_2phi_m*sin_phi_m
    sin_3phi_m = cos_2phi_m*sin_phi_m + cos_phi_m*sin_2phi_m
    cos_2theta_bar = (cos_theta_bar*cos_theta_bar) - (sin_theta_bar*sin_theta_bar)
    sin_2theta_bar = 2.0*cos_theta_bar*sin_theta_bar
    cos_3phi_m_2theta_bar = cos_2theta_bar*cos_3phi_m - sin_2theta_bar*sin_3phi_m
    sin_3phi_m_2theta_bar = cos_2theta_bar*sin_3phi_m + cos_3phi_m*sin_2theta_bar
    cos_2theta = (cos_theta*cos_theta) - (sin_theta*sin_theta)
    sin_2theta = 2.0*cos_theta*sin_theta
    cos_2theta_3phi_m = cos_2theta*cos_3phi_m - sin_2theta*sin_3phi_m
    sin_2theta_3phi_m = cos_2theta*sin_3phi_m + cos_3phi_m*sin_2theta
    cos_2theta_3phi_m_2theta_bar = cos_2theta_3phi_m*cos_2theta_bar - sin_2theta_3phi_m*sin_2theta_bar
    sin_2theta_3phi_m_2theta_bar = cos_2theta_3phi_m*sin_2theta_bar + cos_2theta_bar*sin_2theta_3phi_m
    cos_4phi_m = cos_3phi_m*cos_phi_m - sin_3phi_m*sin_phi_m
    sin_4phi_m = cos_3phi_m*sin_phi_m + cos_phi_m*sin_3phi_m
    cos_4phi_m_2theta_bar = cos_2theta_bar*cos_4phi_m - sin_2theta_bar*sin_4phi_m
    cos_theta_2phi_m = cos_2phi_m*cos_theta - sin_2phi_m*sin_theta
    sin_theta_2phi_m = cos_2phi_m*sin_theta + cos_theta*sin_2phi_m
    cos_theta_2phi_m_theta_bar = cos_theta_2phi_m*cos_theta_bar - sin_theta_2phi_m*sin_theta_bar
    t0 = c*cos_phi_m
    t1 = r_m*t0
    t2 = (R*R)
    t3 = (1.0/t2)
    t4 = (0.3333333333333333)*c*t3
    t5 = (r_m*r_m*r_m)*t4
    t6 = c*sin_phi_m
    t7 = r_m*t6
    t8 = (r_m*r_m)
    t9 = cos_theta_2phi_m_theta_bar/R
    t10 = t3*t8
    t11 = c*t10
    t12 = (1.0/c)
    t13 = (1.0/(t10 + 1.0))
    t14 = t12*t13
    t15 = math.sqrt(9.0*(R*R*R*R) - 6.0*cos_4phi_m_2theta_bar*t2*t8 + (r_m*r_m*r_m*r_m))
    t16 = d + r_m*t15*t4
    t17 = 3.0*t12*t2/(r_m*t15)
    t18 = t17*(-cos_3phi_m_2theta_bar*t5 + t1)
    t19 = t17*(-sin_3phi_m_2theta_bar*t5 - t7)
    return (-cos_2theta_3phi_m_2theta_bar*t5 + t1, -sin_2theta_3phi_m_2theta_bar*t5 - t7, c*t8*t9, t14*(-cos_2theta_3phi_m_2theta_bar*t11 + t0), t14*(-sin_2theta_3phi_m_2theta_bar*t11 - t6), 2.0*r_m*t13*t9, t16*t18, t16*t19, 0.0, t18, t19, 0.0,)


@numba.njit(cache=True, error_model="numpy")
def magnet_pose(theta, r_m, phi_m, theta_bar, c, R, d):
    """Sheet magnet position and moment direction, rotor centre and e_h (lab frame). Returns (Px, Py, Pz, nx, ny, nz, Sx, Sy, Sz, ehx, ehy, ehz). 118 operations."""
    sin_theta, cos_theta = _sincos(theta)
    sin_phi_m, cos_phi_m = _sincos(phi_m)
    sin_theta_bar, cos_theta_bar = _sincos(theta_bar)
    return _magnet_pose_phases(cos_theta, sin_theta, r_m, cos_phi_m, sin_phi_m, cos_theta_bar, sin_theta_bar, c, R, d)
