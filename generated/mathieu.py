"""Small-angle forced Mathieu equation of the driven Bonnet pendulum and its 2:1 tongue.

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/mathieu.py derive()
Sources sha256: e6ae64410eccef4c (derive/__init__.py, derive/codegen.py, derive/geometry.py, derive/magnet.py, derive/mathieu.py, derive/phases.py, derive/record.py, derive/unit_phases.py)
SymPy 1.14.0; CodegenConfig(cse=True, cancellation_free=True, fastmath=False, contract=False, error_model='numpy', unit_phases=(), cycle_phases=(), sqrt_powers=False, array_loops='plain', parallel_min=16384, nonnegative=())
"""

import math

import numba

MATHIEU_SYSTEM_Y = ('x', 'v')
MATHIEU_SYSTEM_P = ('eps_mu', 'eps_gamma', 'w', 'phase_g', 'eps_F', 'phase_F')
MATHIEU_VARIATIONAL_Y = ('phi_11', 'phi_21', 'phi_12', 'phi_22')
MATHIEU_VARIATIONAL_P = ('eps_mu', 'eps_gamma', 'w', 'phase_g')
MATHIEU_SYSTEM_SIZE = 2
MATHIEU_VARIATIONAL_SIZE = 4


@numba.njit(cache=True, error_model="numpy")
def _mathieu_system_scalars(tbar, x, v, eps_mu, eps_gamma, w, phase_g, eps_F, phase_F):
    """mathieu_system on scalar arguments."""
    t0 = tbar*w
    return (v, eps_F*math.cos(phase_F + t0) - 2.0*eps_mu*v - x*(eps_gamma*math.cos(phase_g + t0) + 1.0),)


@numba.njit(cache=True, error_model="numpy", inline='always')
def mathieu_system(tbar, y, p, out):
    """Right-hand side (x', v') of the forced Mathieu equation in tbar = omega0 t. Writes (dx, dv) into out. 13 operations."""
    x = y[0]
    v = y[1]
    eps_mu = p[0]
    eps_gamma = p[1]
    w = p[2]
    phase_g = p[3]
    eps_F = p[4]
    phase_F = p[5]
    out[0], out[1] = _mathieu_system_scalars(tbar, x, v, eps_mu, eps_gamma, w, phase_g, eps_F, phase_F)


@numba.njit(cache=True, error_model="numpy")
def _mathieu_variational_scalars(tbar, phi_11, phi_21, phi_12, phi_22, eps_mu, eps_gamma, w, phase_g):
    """mathieu_variational on scalar arguments."""
    t0 = 2.0*eps_mu
    t1 = -eps_gamma*math.cos(phase_g + tbar*w) - 1.0
    return (phi_21, phi_11*t1 - phi_21*t0, phi_22, phi_12*t1 - phi_22*t0,)


@numba.njit(cache=True, error_model="numpy", inline='always')
def mathieu_variational(tbar, y, p, out):
    """Variational system Phi' = J(tbar) Phi of the Mathieu equation, Phi stored by columns (each column a solution (x, v)). Writes (dphi_11, dphi_21, dphi_12, dphi_22) into out. 13 operations."""
    phi_11 = y[0]
    phi_21 = y[1]
    phi_12 = y[2]
    phi_22 = y[3]
    eps_mu = p[0]
    eps_gamma = p[1]
    w = p[2]
    phase_g = p[3]
    out[0], out[1], out[2], out[3] = _mathieu_variational_scalars(tbar, phi_11, phi_21, phi_12, phi_22, eps_mu, eps_gamma, w, phase_g)


@numba.njit(cache=True, error_model="numpy")
def magnetic_derivatives(r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z):
    """A'(0), B'(0), A''(0), B''(0) (J) of U = A(theta) cos(omega t) + B(theta) sin(omega t). Returns (A1, B1, A2, B2). 469 operations."""
    t0 = 2.0*phi_m + theta_bar
    t1 = math.cos(t0)
    t2 = (t1*t1)
    t3 = (r_m*r_m*r_m*r_m)
    t4 = (R*R)
    t5 = (1.0/t4)
    t6 = (c*c)
    t7 = t5*t6
    t8 = t3*t7
    t9 = t2*t8
    t10 = math.sin(phi_m)
    t11 = c*r_m
    t12 = 2.0*theta_bar
    t13 = 3.0*phi_m + t12
    t14 = math.sin(t13)
    t15 = c*(r_m*r_m*r_m)
    t16 = t15*t5
    t17 = t14*t16
    t18 = t10*t11 + (0.3333333333333333)*t17
    t19 = -t18
    t20 = (r_m*r_m)
    t21 = 6.0*t20
    t22 = t21*t4
    t23 = (R*R*R*R)
    t24 = 9.0*t23 + t3
    t25 = math.sqrt(-t22*math.cos(4.0*phi_m + t12) + t24)
    t26 = t11*t5
    t27 = 3.0*t4/(c*r_m*t25)
    t28 = t27*(d + (0.3333333333333333)*t25*t26)
    t29 = t18 + t19*t28
    t30 = math.cos(phi_m)
    t31 = t11*t30
    t32 = math.cos(t13)
    t33 = t16*t32
    t34 = (0.3333333333333333)*t33
    t35 = t31 - t34
    t36 = t28*t35 - t31 + t34
    t37 = (t29*t29) + (t36*t36) + t9
    t38 = t37**-1.5
    t39 = phi_m + theta_bar
    t40 = math.cos(t39)
    t41 = R*t40
    t42 = t27*t35
    t43 = t19*t27
    t44 = a_h*t43 + a_t*t42
    t45 = m1/(t20 + t4)
    t46 = r_m*t45
    t47 = m2*t46
    t48 = 2.0*t47
    t49 = t44*t48
    t50 = math.sin(t39)
    t51 = R*t50
    t52 = a_h*t42 - a_t*t43
    t53 = t48*t52
    t54 = t37**-2.5
    t55 = math.sin(t0)
    t56 = t1*t55
    t57 = t56*t8
    t58 = t29*t33
    t59 = t17*t36
    t60 = 3.0*t57 - 2.0*t58 + 2.0*t59
    t61 = a_z*m2
    t62 = R + r_m
    t63 = R - r_m
    t64 = -t45*t62*t63
    t65 = (1.0/R)
    t66 = c*t20
    t67 = t65*t66
    t68 = t61*t67
    t69 = (0.6666666666666666)*m2
    t70 = t33*t69
    t71 = t17*t69
    t72 = 3.0*t65
    t73 = t1*t72
    t74 = t64*t66
    t75 = 6.0*t46
    t76 = t51*t75
    t77 = t41*t75
    t78 = t29*t76 + t36*t77 - t73*t74
    t79 = t54*t78
    t80 = m2*t29
    t81 = m2*t36
    t82 = -t1*t68 + t44*t80 + t52*t81
    t83 = 4.0*t32
    t84 = t50*t83
    t85 = c*t3*t45*t65
    t86 = 4.0*t14
    t87 = t40*t86
    t88 = t55*t72
    t89 = t54*(t29*t77 - t36*t76 + t74*t88 + t84*t85 - t85*t87)
    t90 = t78*(5.0*t57 - 3.3333333333333335*t58 + (3.3333333333333335)*t59)/t37**3.5
    t91 = (0.25)*mu0/math.pi
    t92 = b_h*t43 + b_t*t42
    t93 = t48*t92
    t94 = b_h*t42 - b_t*t43
    t95 = t48*t94
    t96 = b_z*m2
    t97 = t67*t96
    t98 = -t1*t97 + t80*t92 + t81*t94
    t99 = 3.0*t10
    t100 = t20*t5
    t101 = t100*t14 + t99
    t102 = 3.0*t30
    t103 = -t100*t32 + t102
    t104 = a_h*t101 - a_t*t103
    t105 = t104*t50
    t106 = a_h*t103 + a_t*t101
    t107 = t106*t40
    t108 = math.sqrt(-t22*math.cos(2.0*t0) + t24)
    t109 = (1.0/t108)
    t110 = 2.0*t109
    t111 = (R*R*R)*t110
    t112 = t109*t4
    t113 = t112*(3.0*d + t108*t26)
    t114 = -t101*t113 + t11*t99 + t17
    t115 = (t114*t114)
    t116 = -t102*t11 + t103*t113 + t33
    t117 = (t116*t116)
    t118 = t115 + t117 + 9.0*t9
    t119 = (1.0/t118)
    t120 = 9.0*t11
    t121 = 2.0*t114
    t122 = 2.0*t116
    t123 = t120*t56 - t121*t32 + t122*t14
    t124 = 12.0*R*t109*t119*t123*t15
    t125 = a_z*t72
    t126 = t1*t125
    t127 = r_m*t109
    t128 = t127*t83
    t129 = t127*t86
    t130 = t62*t63
    t131 = t11*t130
    t132 = t121*t51 + t122*t41 + t131*t73
    t133 = 3.0*t119
    t134 = t132*t133
    t135 = t134*t66
    t136 = r_m*t111
    t137 = a_z*t130 + t105*t136 - t107*t136
    t138 = (1.0/(t118*t118))
    t139 = r_m**5*t138
    t140 = (t123*t123)*t6/t23
    t141 = 15.0*t139*t140
    t142 = r_m*t110
    t143 = t14*t142
    t144 = t142*t32
    t145 = t104*t144 + t106*t143 - t125*t55
    t146 = t15*t65
    t147 = -t121*t41 + t122*t51 + t131*t88 - t146*t84 + t146*t87
    t148 = c*t119*t147*t21
    t149 = 4.0*t16
    t150 = -t114*t86 - t116*t83 - t120*t2 + t120*(t55*t55) + (t14*t14)*t149 + t149*(t32*t32)
    t151 = c*t100*t133*t150
    t152 = t112*t114
    t153 = t112*t116
    t154 = t104*t152 - t106*t153 + t126*t66
    t155 = t132*t154
    t156 = 30.0*t123
    t157 = t132*t139*t156*t7
    t158 = 105.0*r_m**6*t140/(t118*t118*t118)
    t159 = t138*t16
    t160 = t147*t156*t159
    t161 = 15.0*t150*t159
    t162 = t47*t91/((0.1111111111111111)*t115 + (0.1111111111111111)*t117 + t9)**1.5
    t163 = b_h*t101 - b_t*t103
    t164 = t163*t50
    t165 = b_h*t103 + b_t*t101
    t166 = t165*t40
    t167 = b_z*t72
    t168 = t1*t167
    t169 = b_z*t130 + t136*t164 - t136*t166
    t170 = t143*t165 + t144*t163 - t167*t55
    t171 = t152*t163 - t153*t165 + t168*t66
    t172 = t132*t171
    return (t91*(t38*(t41*t49 - t51*t53) + t54*t60*(t41*t53 + t49*t51 + t61*t64) - t79*(t44*t70 - t52*t71 + t55*t68) - t82*t89 - t82*t90), t91*(t38*(t41*t93 - t51*t95) + t54*t60*(t41*t95 + t51*t93 + t64*t96) - t79*(t55*t97 + t70*t92 - t71*t94) - t89*t98 - t90*t98), -t162*(-t111*(t105 - t107) + t124*(t104*t40 + t106*t50) + t133*t155 + t135*(t104*t129 - t106*t128 + t126) + t137*t141 - t137*t151 + t145*t148 - t145*t157 + t154*t160 - t155*t158 + t155*t161), -t162*(-t111*(t164 - t166) + t124*(t163*t40 + t165*t50) + t134*t171 + t135*(-t128*t165 + t129*t163 + t168) + t141*t169 + t148*t170 - t151*t169 - t157*t170 - t158*t172 + t160*t171 + t161*t172),)


@numba.njit(cache=True, error_model="numpy")
def mathieu_coefficients(f, r_m, phi_m, theta_bar, c, R, d, m1, m2, mu0, a_h, a_t, a_z, b_h, b_t, b_z, I, beta, k):
    """Forced-Mathieu coefficients of the dipole-driven pendulum (eps = r_m / R). Returns (eps, mu, gamma, F, phase_g, phase_F, w, omega0, eps_mu, eps_gamma, eps_F). 521 operations."""
    t0 = (1.0/R)
    t1 = r_m*t0
    t2 = math.sqrt(I)
    t3 = (1.0/t2)
    t4 = math.sqrt(k)
    t5 = (1.0/t4)
    t6 = beta*t3*t5
    t7 = (1.0/r_m)
    t8 = R*t7
    t9 = (1.0/k)
    t10 = phi_m + theta_bar
    t11 = math.sin(t10)
    t12 = math.sin(phi_m)
    t13 = 3.0*t12
    t14 = 2.0*theta_bar
    t15 = 3.0*phi_m + t14
    t16 = math.sin(t15)
    t17 = (R*R)
    t18 = (1.0/t17)
    t19 = (r_m*r_m)
    t20 = t18*t19
    t21 = t13 + t16*t20
    t22 = math.cos(phi_m)
    t23 = 3.0*t22
    t24 = math.cos(t15)
    t25 = -t20*t24 + t23
    t26 = a_h*t21 - a_t*t25
    t27 = t11*t26
    t28 = math.cos(t10)
    t29 = a_h*t25 + a_t*t21
    t30 = t28*t29
    t31 = 2.0*phi_m + theta_bar
    t32 = 6.0*t19
    t33 = t17*t32
    t34 = (r_m*r_m*r_m*r_m)
    t35 = (R*R*R*R)
    t36 = t34 + 9.0*t35
    t37 = math.sqrt(-t33*math.cos(2.0*t31) + t36)
    t38 = (1.0/t37)
    t39 = 2.0*t38
    t40 = (R*R*R)*t39
    t41 = math.cos(t31)
    t42 = (t41*t41)
    t43 = (c*c)
    t44 = t18*t43
    t45 = t34*t44
    t46 = t42*t45
    t47 = c*r_m
    t48 = c*(r_m*r_m*r_m)
    t49 = t18*t48
    t50 = t16*t49
    t51 = t18*t47
    t52 = t17*t38
    t53 = t52*(3.0*d + t37*t51)
    t54 = t13*t47 - t21*t53 + t50
    t55 = (t54*t54)
    t56 = t24*t49
    t57 = -t23*t47 + t25*t53 + t56
    t58 = (t57*t57)
    t59 = 9.0*t46 + t55 + t58
    t60 = (1.0/t59)
    t61 = 9.0*t47
    t62 = math.sin(t31)
    t63 = t41*t62
    t64 = 2.0*t54
    t65 = 2.0*t57
    t66 = t16*t65 - t24*t64 + t61*t63
    t67 = 12.0*R*t38*t48*t60*t66
    t68 = 3.0*t0
    t69 = a_z*t68
    t70 = t41*t69
    t71 = 4.0*t24
    t72 = r_m*t38
    t73 = t71*t72
    t74 = 4.0*t16
    t75 = t72*t74
    t76 = R + r_m
    t77 = R - r_m
    t78 = t76*t77
    t79 = 3.0*c*t1*t78
    t80 = R*t11
    t81 = R*t28
    t82 = t41*t79 + t64*t80 + t65*t81
    t83 = 3.0*t60
    t84 = t82*t83
    t85 = c*t19
    t86 = t84*t85
    t87 = r_m*t40
    t88 = a_z*t78 + t27*t87 - t30*t87
    t89 = (1.0/(t59*t59))
    t90 = r_m**5*t89
    t91 = t43*(t66*t66)/t35
    t92 = 15.0*t90*t91
    t93 = r_m*t39
    t94 = t16*t93
    t95 = t24*t93
    t96 = t26*t95 + t29*t94 - t62*t69
    t97 = t0*t48
    t98 = t11*t71
    t99 = t28*t74
    t100 = t62*t79 - t64*t81 + t65*t80 - t97*t98 + t97*t99
    t101 = c*t100*t32*t60
    t102 = 4.0*t49
    t103 = t102*(t16*t16) + t102*(t24*t24) - t42*t61 - t54*t74 - t57*t71 + t61*(t62*t62)
    t104 = c*t103*t20*t83
    t105 = t52*t54
    t106 = t52*t57
    t107 = t105*t26 - t106*t29 + t70*t85
    t108 = t107*t82
    t109 = 30.0*t66
    t110 = t109*t44*t82*t90
    t111 = 105.0*r_m**6*t91/(t59*t59*t59)
    t112 = t49*t89
    t113 = t100*t109*t112
    t114 = 15.0*t103*t112
    t115 = t101*t96 - t104*t88 + t107*t113 - t108*t111 + t108*t114 + t108*t83 - t110*t96 - t40*(t27 - t30) + t67*(t11*t29 + t26*t28) + t86*(t26*t75 - t29*t73 + t70) + t88*t92
    t116 = t17 + t19
    t117 = t46 + (0.1111111111111111)*t55 + (0.1111111111111111)*t58
    t118 = (0.0625)*(mu0*mu0)/(math.pi*math.pi)
    t119 = (m1*m1)*(m2*m2)*t118*t19/((t116*t116)*(t117*t117*t117))
    t120 = b_h*t21 - b_t*t25
    t121 = t11*t120
    t122 = b_h*t25 + b_t*t21
    t123 = t122*t28
    t124 = b_z*t68
    t125 = t124*t41
    t126 = b_z*t78 + t121*t87 - t123*t87
    t127 = t120*t95 + t122*t94 - t124*t62
    t128 = t105*t120 - t106*t122 + t125*t85
    t129 = t128*t82
    t130 = t101*t127 - t104*t126 - t110*t127 - t111*t129 + t113*t128 + t114*t129 + t126*t92 + t128*t84 - t40*(t121 - t123) + t67*(t11*t122 + t120*t28) + t86*(t120*t75 - t122*t73 + t125)
    t131 = t9*math.sqrt((t115*t115)*t119 + t119*(t130*t130))
    t132 = t12*t47 + (0.3333333333333333)*t50
    t133 = -t132
    t134 = math.sqrt(-t33*math.cos(4.0*phi_m + t14) + t36)
    t135 = 3.0*t17*t7/(c*t134)
    t136 = t135*(d + (0.3333333333333333)*t134*t51)
    t137 = t132 + t133*t136
    t138 = t22*t47
    t139 = (0.3333333333333333)*t56
    t140 = t138 - t139
    t141 = t136*t140 - t138 + t139
    t142 = (t137*t137) + (t141*t141) + t46
    t143 = t142**-1.5
    t144 = t135*t140
    t145 = t133*t135
    t146 = a_h*t145 + a_t*t144
    t147 = m1/t116
    t148 = r_m*t147
    t149 = m2*t148
    t150 = 2.0*t149
    t151 = t146*t150
    t152 = a_h*t144 - a_t*t145
    t153 = t150*t152
    t154 = t142**-2.5
    t155 = t45*t63
    t156 = t137*t56
    t157 = t141*t50
    t158 = 3.0*t155 - 2.0*t156 + 2.0*t157
    t159 = a_z*m2
    t160 = -t147*t76*t77
    t161 = t0*t85
    t162 = t159*t161
    t163 = (0.6666666666666666)*m2
    t164 = t163*t56
    t165 = t163*t50
    t166 = t160*t68*t85
    t167 = 6.0*t148
    t168 = t167*t80
    t169 = t167*t81
    t170 = t137*t168 + t141*t169 - t166*t41
    t171 = t154*t170
    t172 = m2*t137
    t173 = m2*t141
    t174 = t146*t172 + t152*t173 - t162*t41
    t175 = c*t0*t147*t34
    t176 = t154*(t137*t169 - t141*t168 + t166*t62 + t175*t98 - t175*t99)
    t177 = t170*(5.0*t155 - 3.3333333333333335*t156 + (3.3333333333333335)*t157)/t142**3.5
    t178 = t143*(t151*t81 - t153*t80) + t154*t158*(t151*t80 + t153*t81 + t159*t160) - t171*(t146*t164 - t152*t165 + t162*t62) - t174*t176 - t174*t177
    t179 = b_h*t145 + b_t*t144
    t180 = t150*t179
    t181 = b_h*t144 - b_t*t145
    t182 = t150*t181
    t183 = b_z*m2
    t184 = t161*t183
    t185 = t172*t179 + t173*t181 - t184*t41
    t186 = t143*(t180*t81 - t182*t80) + t154*t158*(t160*t183 + t180*t80 + t182*t81) - t171*(t164*t179 - t165*t181 + t184*t62) - t176*t185 - t177*t185
    t187 = t9*math.sqrt(t118*(t178*t178) + t118*(t186*t186))
    t188 = (0.25)*mu0/math.pi
    t189 = t149*t188/t117**1.5
    return (t1, t6*t8, t131*t8, t187*t8, math.atan2(t130*t189, -t115*t189), math.atan2(t186*t188, -t178*t188), 2.0*math.pi*f*t2*t5, t3*t4, t6, t131, t187,)


@numba.njit(cache=True, error_model="numpy")
def tongue_multiple_scales(epsilon, mu, gamma):
    """2:1 tongue by multiple scales: sigma_minus, sigma_plus, w_minus, w_plus, gamma_c (NaN edges below threshold). Returns (sigma_minus, sigma_plus, w_minus, w_plus, gamma_c). 12 operations."""
    t0 = (0.5)*math.sqrt((gamma*gamma) - 16.0*(mu*mu))
    t1 = epsilon*t0
    return (-t0, t0, 2.0 - t1, t1 + 2.0, 4.0*mu,)


@numba.njit(cache=True, error_model="numpy")
def growth_rate_multiple_scales(epsilon, mu, gamma, sigma):
    """Growth rate per unit tbar, eps (-mu + sqrt(gamma^2/16 - sigma^2/4)), w = 2 + eps sigma (NaN where the square root is imaginary). 9 operations."""
    return epsilon*(-mu + math.sqrt((0.0625)*(gamma*gamma) - 0.25*(sigma*sigma)))
