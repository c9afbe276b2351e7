"""Enneper associate family of order n = 1 and its constrained motion.

GENERATED FILE: DO NOT EDIT. Regenerate with `enneper-sym regenerate`.
Derivation: derive/geometry.py derive(order=1)
Sources sha256: 5232a590bf151605 (derive/codegen.py, derive/geometry.py, derive/phases.py, derive/record.py, derive/unit_phases.py)
SymPy 1.14.0; CodegenConfig(cse=True, cancellation_free=True, fastmath=False, contract=True, error_model='numpy', unit_phases=('phi', 'theta'), cycle_phases=(), sqrt_powers=False, array_loops='parallel', parallel_min=16384, nonnegative=('r',))
"""

import math

import numba

PARALLEL_MIN = 16384
PARALLEL_SPAN = 8192  # points per task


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


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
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


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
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


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _sincos_reduced(x):
    """(sin x, cos x) for |x| <= SINCOS_LIMIT, branch-free (LLVM vectorizes it); < 1 ulp."""
    fn, y0, y1 = _reduce_pio2(x)
    return _sincos_pio2(fn, y0, y1)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _sincos(x):
    """(sin x, cos x) for every x: _sincos_reduced within SINCOS_LIMIT, libm beyond."""
    if abs(x) <= SINCOS_LIMIT:
        return _sincos_reduced(x)
    return math.sin(x), math.cos(x)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _two_sum(x, y):
    """x + y = s + e exactly (Knuth's TwoSum)."""
    s = x + y
    b = s - x
    return s, (x - (s - b)) + (y - b)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _sincos_sum_pio2(s, e):
    """(sin, cos) of s + e, e the exact tail of s = fl(s + e), |s| <= SINCOS_LIMIT,
    branch-free: s reduced by pi/2, then e added exactly to the reduced head (near a multiple
    of pi/2 the two cancel: e added to the reduced tail instead would be rounded at |e| u,
    far more than the result's ulp) and the sum renormalized."""
    fn, y0, y1 = _reduce_pio2(s)
    h, l = _two_sum(y0, e)
    y0, y1 = _two_sum(h, l + y1)
    return _sincos_pio2(fn, y0, y1)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _sincos_sum_reduced(x, y):
    """(sin, cos) of the exact x + y for |x + y| <= SINCOS_LIMIT."""
    s, e = _two_sum(x, y)
    return _sincos_sum_pio2(s, e)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _sincos_sum(x, y):
    """(sin, cos) of the exact x + y for every x, y: _sincos_sum_pio2 within SINCOS_LIMIT;
    beyond, libm's of the head and the angle sum with the tail's."""
    s, e = _two_sum(x, y)
    if abs(s) <= SINCOS_LIMIT:
        return _sincos_sum_pio2(s, e)
    sin_e, cos_e = _sincos(e)
    sin_s, cos_s = math.sin(s), math.cos(s)
    return sin_s * cos_e + cos_s * sin_e, cos_s * cos_e - sin_s * sin_e


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _surface_bare_phases(r, cos_phi, sin_phi, cos_theta, sin_theta, c, R):
    """surface_bare of the unit phases e^(i angle) of phi, theta."""
    cos_phi_theta = cos_phi*cos_theta - sin_phi*sin_theta
    sin_phi_theta = cos_phi*sin_theta + cos_theta*sin_phi
    cos_2phi = (cos_phi*cos_phi) - (sin_phi*sin_phi)
    sin_2phi = 2.0*cos_phi*sin_phi
    cos_3phi = cos_2phi*cos_phi - sin_2phi*sin_phi
    sin_3phi = cos_2phi*sin_phi + cos_phi*sin_2phi
    cos_3phi_theta = cos_3phi*cos_theta - sin_3phi*sin_theta
    sin_3phi_theta = cos_3phi*sin_theta + cos_theta*sin_3phi
    cos_2phi_theta = cos_2phi*cos_theta - sin_2phi*sin_theta
    t0 = c*r
    t1 = (0.3333333333333333)*c*(r*r*r)/(R*R)
    return (-cos_3phi_theta*t1 + cos_phi_theta*t0, -sin_3phi_theta*t1 - sin_phi_theta*t0, c*cos_2phi_theta*(r*r)/R,)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def surface_bare(r, phi, theta, c, R):
    """X(theta) of the bare associate family. Returns (x, y, z). 43 operations."""
    sin_phi, cos_phi = _sincos(phi)
    sin_theta, cos_theta = _sincos(theta)
    return _surface_bare_phases(r, cos_phi, sin_phi, cos_theta, sin_theta, c, R)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _surface_bare_span(r, phi, theta, c, R, out):
    """surface_bare at each point of a span, a loop LLVM vectorizes; returns the counts of points with an angle beyond SINCOS_LIMIT and with r < 0."""
    flat = out.reshape(-1)
    far = 0
    negative = 0
    for i in range(r.shape[0]):
        sin_phi, cos_phi = _sincos_reduced(phi[i])
        sin_theta, cos_theta = _sincos_reduced(theta[i])
        v = _surface_bare_phases(r[i], cos_phi, sin_phi, cos_theta, sin_theta, c, R)
        flat[3 * i] = v[0]
        flat[3 * i + 1] = v[1]
        flat[3 * i + 2] = v[2]
        far += (not abs(phi[i]) <= SINCOS_LIMIT) | (not abs(theta[i]) <= SINCOS_LIMIT)
        negative += (r[i] < 0.0)
    return far, negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def surface_bare_array(r, phi, theta, c, R, out):
    """surface_bare over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 3), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar kernel. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        far, negative = _surface_bare_span(r, phi, theta, c, R, out)
    else:
        far = 0
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            far_k, negative_k = _surface_bare_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
            far += far_k
            negative += negative_k
    if far:
        for i in range(n):
            if not (abs(phi[i]) <= SINCOS_LIMIT and abs(theta[i]) <= SINCOS_LIMIT):
                v = surface_bare(r[i], phi[i], theta[i], c, R)
                out[i, 0] = v[0]
                out[i, 1] = v[1]
                out[i, 2] = v[2]
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _surface_rigid_phases(r, cos_phi, sin_phi, cos_theta, sin_theta, c, R):
    """surface_rigid of the unit phases e^(i angle) of phi, theta."""
    cos_2phi = (cos_phi*cos_phi) - (sin_phi*sin_phi)
    sin_2phi = 2.0*cos_phi*sin_phi
    cos_3phi = cos_2phi*cos_phi - sin_2phi*sin_phi
    sin_3phi = cos_2phi*sin_phi + cos_phi*sin_2phi
    cos_2theta = (cos_theta*cos_theta) - (sin_theta*sin_theta)
    sin_2theta = 2.0*cos_theta*sin_theta
    cos_3phi_2theta = cos_2theta*cos_3phi - sin_2theta*sin_3phi
    sin_3phi_2theta = cos_2theta*sin_3phi + cos_3phi*sin_2theta
    cos_2phi_theta = cos_2phi*cos_theta - sin_2phi*sin_theta
    t0 = c*r
    t1 = (0.3333333333333333)*c*(r*r*r)/(R*R)
    return (-cos_3phi_2theta*t1 + cos_phi*t0, -sin_3phi_2theta*t1 - sin_phi*t0, c*cos_2phi_theta*(r*r)/R,)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def surface_rigid(r, phi, theta, c, R):
    """R_z(theta) X(theta): the constrained motion (radial tangent at the origin fixed). Returns (x, y, z). 42 operations."""
    sin_phi, cos_phi = _sincos(phi)
    sin_theta, cos_theta = _sincos(theta)
    return _surface_rigid_phases(r, cos_phi, sin_phi, cos_theta, sin_theta, c, R)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _surface_rigid_span(r, phi, theta, c, R, out):
    """surface_rigid at each point of a span, a loop LLVM vectorizes; returns the counts of points with an angle beyond SINCOS_LIMIT and with r < 0."""
    flat = out.reshape(-1)
    far = 0
    negative = 0
    for i in range(r.shape[0]):
        sin_phi, cos_phi = _sincos_reduced(phi[i])
        sin_theta, cos_theta = _sincos_reduced(theta[i])
        v = _surface_rigid_phases(r[i], cos_phi, sin_phi, cos_theta, sin_theta, c, R)
        flat[3 * i] = v[0]
        flat[3 * i + 1] = v[1]
        flat[3 * i + 2] = v[2]
        far += (not abs(phi[i]) <= SINCOS_LIMIT) | (not abs(theta[i]) <= SINCOS_LIMIT)
        negative += (r[i] < 0.0)
    return far, negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def surface_rigid_array(r, phi, theta, c, R, out):
    """surface_rigid over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 3), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar kernel. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        far, negative = _surface_rigid_span(r, phi, theta, c, R, out)
    else:
        far = 0
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            far_k, negative_k = _surface_rigid_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
            far += far_k
            negative += negative_k
    if far:
        for i in range(n):
            if not (abs(phi[i]) <= SINCOS_LIMIT and abs(theta[i]) <= SINCOS_LIMIT):
                v = surface_rigid(r[i], phi[i], theta[i], c, R)
                out[i, 0] = v[0]
                out[i, 1] = v[1]
                out[i, 2] = v[2]
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _unit_normal_bare_phases(r, cos_phi, sin_phi, theta, c, R):
    """unit_normal_bare of the unit phases e^(i angle) of phi."""
    t0 = (1.0/((R*R) + (r*r)))
    t1 = 2.0*R*r*t0
    return (cos_phi*t1, sin_phi*t1, t0*(-R + r)*(R + r),)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def unit_normal_bare(r, phi, theta, c, R):
    """Unit normal of the bare family. Returns (x, y, z). 13 operations."""
    sin_phi, cos_phi = _sincos(phi)
    return _unit_normal_bare_phases(r, cos_phi, sin_phi, theta, c, R)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _unit_normal_bare_span(r, phi, theta, c, R, out):
    """unit_normal_bare at each point of a span, a loop LLVM vectorizes; returns the counts of points with an angle beyond SINCOS_LIMIT and with r < 0."""
    flat = out.reshape(-1)
    far = 0
    negative = 0
    for i in range(r.shape[0]):
        sin_phi, cos_phi = _sincos_reduced(phi[i])
        v = _unit_normal_bare_phases(r[i], cos_phi, sin_phi, theta[i], c, R)
        flat[3 * i] = v[0]
        flat[3 * i + 1] = v[1]
        flat[3 * i + 2] = v[2]
        far += (not abs(phi[i]) <= SINCOS_LIMIT)
        negative += (r[i] < 0.0)
    return far, negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def unit_normal_bare_array(r, phi, theta, c, R, out):
    """unit_normal_bare over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 3), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar kernel. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        far, negative = _unit_normal_bare_span(r, phi, theta, c, R, out)
    else:
        far = 0
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            far_k, negative_k = _unit_normal_bare_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
            far += far_k
            negative += negative_k
    if far:
        for i in range(n):
            if not (abs(phi[i]) <= SINCOS_LIMIT):
                v = unit_normal_bare(r[i], phi[i], theta[i], c, R)
                out[i, 0] = v[0]
                out[i, 1] = v[1]
                out[i, 2] = v[2]
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _unit_normal_rigid_phases(r, c, R, cos_phi_theta, sin_phi_theta):
    """unit_normal_rigid of the unit phases e^(i angle) of phi_theta."""
    t0 = (1.0/((R*R) + (r*r)))
    t1 = 2.0*R*r*t0
    return (cos_phi_theta*t1, sin_phi_theta*t1, t0*(-R + r)*(R + r),)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def unit_normal_rigid(r, phi, theta, c, R):
    """Unit normal of the constrained motion. Returns (x, y, z). 13 operations."""
    sin_phi_theta, cos_phi_theta = _sincos_sum(phi, theta)
    return _unit_normal_rigid_phases(r, c, R, cos_phi_theta, sin_phi_theta)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _unit_normal_rigid_span(r, phi, theta, c, R, out):
    """unit_normal_rigid at each point of a span, a loop LLVM vectorizes; returns the counts of points with an angle beyond SINCOS_LIMIT and with r < 0."""
    flat = out.reshape(-1)
    far = 0
    negative = 0
    for i in range(r.shape[0]):
        sin_phi_theta, cos_phi_theta = _sincos_sum_reduced(phi[i], theta[i])
        v = _unit_normal_rigid_phases(r[i], c, R, cos_phi_theta, sin_phi_theta)
        flat[3 * i] = v[0]
        flat[3 * i + 1] = v[1]
        flat[3 * i + 2] = v[2]
        far += (not abs(phi[i] + theta[i]) <= SINCOS_LIMIT)
        negative += (r[i] < 0.0)
    return far, negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def unit_normal_rigid_array(r, phi, theta, c, R, out):
    """unit_normal_rigid over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 3), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar kernel. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        far, negative = _unit_normal_rigid_span(r, phi, theta, c, R, out)
    else:
        far = 0
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            far_k, negative_k = _unit_normal_rigid_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
            far += far_k
            negative += negative_k
    if far:
        for i in range(n):
            if not (abs(phi[i] + theta[i]) <= SINCOS_LIMIT):
                v = unit_normal_rigid(r[i], phi[i], theta[i], c, R)
                out[i, 0] = v[0]
                out[i, 1] = v[1]
                out[i, 2] = v[2]
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _bonnet_velocity_rigid_phases(r, cos_phi, sin_phi, cos_theta, sin_theta, c, R):
    """bonnet_velocity_rigid of the unit phases e^(i angle) of phi, theta."""
    cos_2phi = (cos_phi*cos_phi) - (sin_phi*sin_phi)
    sin_2phi = 2.0*cos_phi*sin_phi
    sin_2phi_theta = cos_2phi*sin_theta + cos_theta*sin_2phi
    cos_3phi = cos_2phi*cos_phi - sin_2phi*sin_phi
    sin_3phi = cos_2phi*sin_phi + cos_phi*sin_2phi
    cos_2theta = (cos_theta*cos_theta) - (sin_theta*sin_theta)
    sin_2theta = 2.0*cos_theta*sin_theta
    cos_3phi_2theta = cos_2theta*cos_3phi - sin_2theta*sin_3phi
    sin_3phi_2theta = cos_2theta*sin_3phi + cos_3phi*sin_2theta
    t0 = (0.6666666666666666)*c*(r*r*r)/(R*R)
    return (sin_3phi_2theta*t0, -cos_3phi_2theta*t0, -c*(r*r)*sin_2phi_theta/R,)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def bonnet_velocity_rigid(r, phi, theta, c, R):
    """dX/dtheta of the constrained motion (the Bonnet tangent field). Returns (x, y, z). 39 operations."""
    sin_phi, cos_phi = _sincos(phi)
    sin_theta, cos_theta = _sincos(theta)
    return _bonnet_velocity_rigid_phases(r, cos_phi, sin_phi, cos_theta, sin_theta, c, R)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _bonnet_velocity_rigid_span(r, phi, theta, c, R, out):
    """bonnet_velocity_rigid at each point of a span, a loop LLVM vectorizes; returns the counts of points with an angle beyond SINCOS_LIMIT and with r < 0."""
    flat = out.reshape(-1)
    far = 0
    negative = 0
    for i in range(r.shape[0]):
        sin_phi, cos_phi = _sincos_reduced(phi[i])
        sin_theta, cos_theta = _sincos_reduced(theta[i])
        v = _bonnet_velocity_rigid_phases(r[i], cos_phi, sin_phi, cos_theta, sin_theta, c, R)
        flat[3 * i] = v[0]
        flat[3 * i + 1] = v[1]
        flat[3 * i + 2] = v[2]
        far += (not abs(phi[i]) <= SINCOS_LIMIT) | (not abs(theta[i]) <= SINCOS_LIMIT)
        negative += (r[i] < 0.0)
    return far, negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def bonnet_velocity_rigid_array(r, phi, theta, c, R, out):
    """bonnet_velocity_rigid over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 3), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar kernel. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        far, negative = _bonnet_velocity_rigid_span(r, phi, theta, c, R, out)
    else:
        far = 0
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            far_k, negative_k = _bonnet_velocity_rigid_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
            far += far_k
            negative += negative_k
    if far:
        for i in range(n):
            if not (abs(phi[i]) <= SINCOS_LIMIT and abs(theta[i]) <= SINCOS_LIMIT):
                v = bonnet_velocity_rigid(r[i], phi[i], theta[i], c, R)
                out[i, 0] = v[0]
                out[i, 1] = v[1]
                out[i, 2] = v[2]
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _tangents_rigid_phases(r, cos_phi, sin_phi, cos_theta, sin_theta, c, R):
    """tangents_rigid of the unit phases e^(i angle) of phi, theta."""
    cos_2phi = (cos_phi*cos_phi) - (sin_phi*sin_phi)
    sin_2phi = 2.0*cos_phi*sin_phi
    cos_2phi_theta = cos_2phi*cos_theta - sin_2phi*sin_theta
    sin_2phi_theta = cos_2phi*sin_theta + cos_theta*sin_2phi
    cos_3phi = cos_2phi*cos_phi - sin_2phi*sin_phi
    sin_3phi = cos_2phi*sin_phi + cos_phi*sin_2phi
    cos_2theta = (cos_theta*cos_theta) - (sin_theta*sin_theta)
    sin_2theta = 2.0*cos_theta*sin_theta
    cos_3phi_2theta = cos_2theta*cos_3phi - sin_2theta*sin_3phi
    sin_3phi_2theta = cos_2theta*sin_3phi + cos_3phi*sin_2theta
    t0 = c*cos_phi
    t1 = (r*r)
    t2 = (1.0/(R*R))
    t3 = c*t2
    t4 = t1*t3
    t5 = c*sin_phi
    t6 = 2.0*c/R
    t7 = (r*r*r)
    return (-cos_3phi_2theta*t4 + t0, -sin_3phi_2theta*t4 - t5, cos_2phi_theta*r*t6, c*sin_3phi_2theta*t2*t7 - r*t5, -cos_3phi_2theta*t3*t7 - r*t0, -sin_2phi_theta*t1*t6,)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def tangents_rigid(r, phi, theta, c, R):
    """X_r and X_phi of the constrained motion. Returns (x_r, y_r, z_r, x_phi, y_phi, z_phi). 58 operations."""
    sin_phi, cos_phi = _sincos(phi)
    sin_theta, cos_theta = _sincos(theta)
    return _tangents_rigid_phases(r, cos_phi, sin_phi, cos_theta, sin_theta, c, R)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _tangents_rigid_span(r, phi, theta, c, R, out):
    """tangents_rigid at each point of a span, a loop LLVM vectorizes; returns the counts of points with an angle beyond SINCOS_LIMIT and with r < 0."""
    flat = out.reshape(-1)
    far = 0
    negative = 0
    for i in range(r.shape[0]):
        sin_phi, cos_phi = _sincos_reduced(phi[i])
        sin_theta, cos_theta = _sincos_reduced(theta[i])
        v = _tangents_rigid_phases(r[i], cos_phi, sin_phi, cos_theta, sin_theta, c, R)
        flat[6 * i] = v[0]
        flat[6 * i + 1] = v[1]
        flat[6 * i + 2] = v[2]
        flat[6 * i + 3] = v[3]
        flat[6 * i + 4] = v[4]
        flat[6 * i + 5] = v[5]
        far += (not abs(phi[i]) <= SINCOS_LIMIT) | (not abs(theta[i]) <= SINCOS_LIMIT)
        negative += (r[i] < 0.0)
    return far, negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def tangents_rigid_array(r, phi, theta, c, R, out):
    """tangents_rigid over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 6), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar kernel. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        far, negative = _tangents_rigid_span(r, phi, theta, c, R, out)
    else:
        far = 0
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            far_k, negative_k = _tangents_rigid_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
            far += far_k
            negative += negative_k
    if far:
        for i in range(n):
            if not (abs(phi[i]) <= SINCOS_LIMIT and abs(theta[i]) <= SINCOS_LIMIT):
                v = tangents_rigid(r[i], phi[i], theta[i], c, R)
                out[i, 0] = v[0]
                out[i, 1] = v[1]
                out[i, 2] = v[2]
                out[i, 3] = v[3]
                out[i, 4] = v[4]
                out[i, 5] = v[5]
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def metric(r, phi, theta, c, R):
    """g_rr, g_rphi, g_phiphi (independent of theta). Returns (g_rr, g_rphi, g_phiphi). 8 operations."""
    t0 = (r*r)
    t1 = (c*c)*((1.0 + t0/(R*R))*(1.0 + t0/(R*R)))
    return (t1, 0.0, t0*t1,)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _metric_span(r, phi, theta, c, R, out):
    """metric at each point of a span, a loop LLVM vectorizes; returns the count of points with r < 0."""
    flat = out.reshape(-1)
    negative = 0
    for i in range(r.shape[0]):
        v = metric(r[i], phi[i], theta[i], c, R)
        flat[3 * i] = v[0]
        flat[3 * i + 1] = v[1]
        flat[3 * i + 2] = v[2]
        negative += (r[i] < 0.0)
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def metric_array(r, phi, theta, c, R, out):
    """metric over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 3), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        negative = _metric_span(r, phi, theta, c, R, out)
    else:
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            negative += _metric_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _second_fundamental_form_phases(r, c, R, cos_2phi_theta, sin_2phi_theta):
    """second_fundamental_form of the unit phases e^(i angle) of 2phi_theta."""
    t0 = 2.0*c/R
    t1 = cos_2phi_theta*t0
    return (-t1, r*sin_2phi_theta*t0, (r*r)*t1,)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def second_fundamental_form(r, phi, theta, c, R):
    """b_rr, b_rphi, b_phiphi in the paper's polar coordinates. Returns (b_rr, b_rphi, b_phiphi). 8 operations."""
    sin_2phi_theta, cos_2phi_theta = _sincos_sum(2.0 * phi, theta)
    return _second_fundamental_form_phases(r, c, R, cos_2phi_theta, sin_2phi_theta)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _second_fundamental_form_span(r, phi, theta, c, R, out):
    """second_fundamental_form at each point of a span, a loop LLVM vectorizes; returns the counts of points with an angle beyond SINCOS_LIMIT and with r < 0."""
    flat = out.reshape(-1)
    far = 0
    negative = 0
    for i in range(r.shape[0]):
        sin_2phi_theta, cos_2phi_theta = _sincos_sum_reduced(2.0 * phi[i], theta[i])
        v = _second_fundamental_form_phases(r[i], c, R, cos_2phi_theta, sin_2phi_theta)
        flat[3 * i] = v[0]
        flat[3 * i + 1] = v[1]
        flat[3 * i + 2] = v[2]
        far += (not abs(2.0 * phi[i] + theta[i]) <= SINCOS_LIMIT)
        negative += (r[i] < 0.0)
    return far, negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def second_fundamental_form_array(r, phi, theta, c, R, out):
    """second_fundamental_form over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 3), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar kernel. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        far, negative = _second_fundamental_form_span(r, phi, theta, c, R, out)
    else:
        far = 0
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            far_k, negative_k = _second_fundamental_form_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
            far += far_k
            negative += negative_k
    if far:
        for i in range(n):
            if not (abs(2.0 * phi[i] + theta[i]) <= SINCOS_LIMIT):
                v = second_fundamental_form(r[i], phi[i], theta[i], c, R)
                out[i, 0] = v[0]
                out[i, 1] = v[1]
                out[i, 2] = v[2]
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def curvatures(r, phi, theta, c, R):
    """H, K and the principal curvatures c_+ >= c_-. Returns (H, K, c_plus, c_minus). 11 operations."""
    t0 = 2.0/(R*c*((1.0 + (r*r)/(R*R))*(1.0 + (r*r)/(R*R))))
    return (0.0, -(t0*t0), t0, -t0,)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _curvatures_span(r, phi, theta, c, R, out):
    """curvatures at each point of a span, a loop LLVM vectorizes; returns the count of points with r < 0."""
    flat = out.reshape(-1)
    negative = 0
    for i in range(r.shape[0]):
        v = curvatures(r[i], phi[i], theta[i], c, R)
        flat[4 * i] = v[0]
        flat[4 * i + 1] = v[1]
        flat[4 * i + 2] = v[2]
        flat[4 * i + 3] = v[3]
        negative += (r[i] < 0.0)
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def curvatures_array(r, phi, theta, c, R, out):
    """curvatures over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n, 4), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        negative = _curvatures_span(r, phi, theta, c, R, out)
    else:
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            negative += _curvatures_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
    return negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, inline='always')
def _principal_direction_angle_phases(r, phi, cos_theta, sin_theta, c, R):
    """principal_direction_angle of the unit phases e^(i angle) of theta."""
    t0 = 2.0*c/R
    return (0.5)*math.atan2(sin_theta*t0, -cos_theta*t0)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def principal_direction_angle(r, phi, theta, c, R):
    """Angle of the maximum principal direction from the reference phi = 0 axis. 7 operations."""
    sin_theta, cos_theta = _sincos(theta)
    return _principal_direction_angle_phases(r, phi, cos_theta, sin_theta, c, R)


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"})
def _principal_direction_angle_span(r, phi, theta, c, R, out):
    """principal_direction_angle at each point of a span, a loop LLVM vectorizes; returns the counts of points with an angle beyond SINCOS_LIMIT and with r < 0."""
    far = 0
    negative = 0
    for i in range(r.shape[0]):
        sin_theta, cos_theta = _sincos_reduced(theta[i])
        out[i] = _principal_direction_angle_phases(r[i], phi[i], cos_theta, sin_theta, c, R)
        far += (not abs(theta[i]) <= SINCOS_LIMIT)
        negative += (r[i] < 0.0)
    return far, negative


@numba.njit(cache=True, error_model="numpy", fastmath={"contract"}, parallel=True)
def principal_direction_angle_array(r, phi, theta, c, R, out):
    """principal_direction_angle over 1-D arrays (r, phi, theta) of equal length n; c, R: one value for all points; out has shape (n,), C-contiguous. From PARALLEL_MIN points, spans of PARALLEL_SPAN points run on numba's threads. Points with an angle beyond SINCOS_LIMIT (or not finite) go through the scalar kernel. Returns the count of points with r < 0 (computed, to be refused by the caller)."""
    n = r.shape[0]
    if n < PARALLEL_MIN:
        far, negative = _principal_direction_angle_span(r, phi, theta, c, R, out)
    else:
        far = 0
        negative = 0
        for k in numba.prange((n + PARALLEL_SPAN - 1) // PARALLEL_SPAN):
            lo = k * PARALLEL_SPAN
            hi = min(n, lo + PARALLEL_SPAN)
            far_k, negative_k = _principal_direction_angle_span(r[lo:hi], phi[lo:hi], theta[lo:hi], c, R, out[lo:hi])
            far += far_k
            negative += negative_k
    if far:
        for i in range(n):
            if not (abs(theta[i]) <= SINCOS_LIMIT):
                out[i] = principal_direction_angle(r[i], phi[i], theta[i], c, R)
    return negative
