"""The unit-phase emission keeps its accuracy where it is hard.

The geometry kernels are emitted through the unit phases (one sincos of phi and of theta,
their powers and products as complex multiplications, or one sincos of an exact sum such as
2 phi + theta where it is the kernel's only combination, see derive/unit_phases.py) and run as
vectorized, threaded array loops. Here, against mpmath at 40 digits on the same double
inputs: the branch-free sincos (< 1 ulp, also next to multiples of pi/2 and at 2^20), and
every geometry kernel of both orders, evaluated from its derivation record (the trig form),
near r = 0, at large r/R, within ulps of theta = m pi, at angles of 1e5 and beyond the
sincos's range (where the loops recompute through libm). The bound is a multiple of the unit
roundoff u times the expression with every sum taken in absolute value, the scale of a
floating-point evaluation's forward error. The references are SymPy's lambdify to mpmath
with its common-subexpression elimination (exact algebra; ~30x fewer mpmath operations).
Outputs that vanish at theta = m pi, phi = 0 keep their relative accuracy next to it.
"""

from __future__ import annotations

import importlib
import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from enneper_sym import geometry
from enneper_sym.derive import geometry as derivation
from enneper_sym.derive.unit_phases import SINCOS_LIMIT

U = 2.0**-53
C, R = 0.7, 0.12


def _module(order):
    return importlib.import_module(f"enneper_sym.generated.geometry_n{order}")


def _ulp(x: float) -> float:
    return math.ulp(x) if x != 0 else 5e-324


def _sincos_points():
    rng = np.random.default_rng(3)
    near = []
    for k in [*range(1, 400), *rng.integers(400, int(SINCOS_LIMIT / (np.pi / 2)), 300)]:
        x = float(mpmath.mpf(int(k)) * mpmath.pi / 2)  # the double nearest k pi/2
        near += [x, math.nextafter(x, 0), math.nextafter(x, math.inf)]
    spread = np.concatenate([rng.uniform(-10, 10, 500),
                             np.exp(rng.uniform(-40, math.log(SINCOS_LIMIT), 500))])
    tiny = [0.0, -0.0, 5e-324, 1e-300, 1e-8, math.pi / 4, -math.pi / 4]
    beyond = [SINCOS_LIMIT, math.nextafter(SINCOS_LIMIT, math.inf), 3e7, -1e15]
    return [*near, *(-x for x in near), *spread, *(-spread), *tiny, *beyond]


def test_sincos_is_within_one_ulp():
    sincos = _module(1)._sincos
    mpmath.mp.dps = 40
    worst = 0.0
    for x in _sincos_points():
        s, c = sincos(x)
        exact_s, exact_c = mpmath.sin(mpmath.mpf(x)), mpmath.cos(mpmath.mpf(x))
        for got, exact in ((s, exact_s), (c, exact_c)):
            worst = max(worst, float(abs(mpmath.mpf(got) - exact)) / _ulp(float(exact)))
    assert worst <= 1.0, worst
    s, c = sincos(math.inf)
    assert math.isnan(s) and math.isnan(c)


def _sum_points():
    """Pairs (x, y) whose exact sum sits next to k pi/2 (its rounded sum does not: the tail
    decides the small result), spread pairs, and sums at and beyond the sincos's range."""
    rng = np.random.default_rng(7)
    pairs = []
    for k in [*range(1, 200), *rng.integers(200, int(SINCOS_LIMIT / np.pi), 200)]:
        y = float(rng.uniform(-1, 1))
        x = float(mpmath.mpf(int(k)) * mpmath.pi / 2 - y)  # x + y = k pi/2 to 2^-53 |x|
        pairs += [(x, y), (math.nextafter(x, 0), y), (math.nextafter(x, math.inf), y)]
    pairs += [tuple(p) for p in rng.uniform(-10, 10, (500, 2))]
    return pairs + [(1e5 + 0.3, 1e5 + 0.25), (1e5, -1e5 + 1e-12), (SINCOS_LIMIT, 0.5),
                    (3e7, 0.4), (-1e15, 3.0)]


def test_sincos_of_a_sum_is_within_one_ulp_of_the_exact_sum():
    """sin, cos of x + y taken exactly (the head reduced by pi/2, the tail added to it) for
    the kernels whose angles enter as one sum (cos(2 phi + theta) alone): within one ulp of
    the result, also where the exact sum is next to a multiple of pi/2 and the result is
    tiny (a tail added to the reduced tail instead: 113 ulp there), and beyond the range."""
    module = _module(1)
    mpmath.mp.dps = 50
    worst = 0.0
    for x, y in _sum_points():
        exact = mpmath.mpf(x) + mpmath.mpf(y)
        results = [module._sincos_sum(x, y)]
        if abs(x + y) <= SINCOS_LIMIT:
            results.append(module._sincos_sum_reduced(x, y))
        for s, c in results:
            for got, want in ((s, mpmath.sin(exact)), (c, mpmath.cos(exact))):
                err = abs(mpmath.mpf(got) - want)
                worst = max(worst, float(err) / _ulp(float(want)))
    assert worst <= 1.0, worst  # observed 0.71


def test_kernels_of_one_sum_take_one_sincos():
    """A kernel whose trig is of one combination with power-of-two coefficients (the normal:
    phi + theta; the second form: 2 phi + theta) takes the sincos of that exact sum, once."""
    from enneper_sym.derive.unit_phases import common_sum, unit_phase_form

    phi, theta = sp.symbols("phi theta", real=True)
    assert common_sum([(1, 1), (2, 2), (-3, -3)]) == (1, 1)
    assert common_sum([(2, 1)]) == (2, 1)
    assert common_sum([(-1, 2)]) == (1, -2)
    for combos in ([(1, 1), (2, 1)], [(3, 1)], [(1, 0), (2, 0)], []):
        assert common_sum(combos) is None, combos
    form = unit_phase_form([sp.cos(2 * phi + theta) * sp.sin(4 * phi + 2 * theta)],
                           (phi, theta))
    (summed, terms), = form.sums
    assert form.angles == (summed,) and terms == ((phi, 2), (theta, 1))
    source = open(_module(1).__file__).read()
    for kernel, call in (("unit_normal_rigid", "_sincos_sum(phi, theta)"),
                         ("second_fundamental_form", "_sincos_sum(2.0 * phi, theta)")):
        body = source.split(f"def {kernel}(")[1].split("\n\n\n")[0]
        assert call in body and "_sincos(" not in body, kernel


def _absolute(expr):
    """The expression with every sum and product of absolute values, |sin|, |cos| -> 1."""
    expr = sp.sympify(expr)
    if expr.is_Add or expr.is_Mul:
        return expr.func(*(_absolute(a) for a in expr.args))
    if isinstance(expr, (sp.sin, sp.cos)):
        return sp.Integer(1)
    return sp.Abs(expr)


def _hard_points():
    pis = [float(mpmath.mpf(m) * mpmath.pi) for m in range(-3, 4)]
    thetas = sorted({*pis, *(math.nextafter(x, math.inf) for x in pis),
                     *(math.nextafter(math.nextafter(x, -math.inf), -math.inf) for x in pis),
                     0.4, -2.2, 1e5 + 0.25, -2.5e7})
    phis = [0.0, 0.7, math.pi / 2, 2.5, -3.0, 1e5 + 0.3, 3e7]
    radii = [0.0, 1e-9 * R, 0.3 * R, R, 7 * R, 1e3 * R]
    grid = np.array([(r, p, t) for r in radii for p in phis for t in thetas]).T
    return grid


@pytest.mark.parametrize("order", [1, 2])
def test_every_geometry_kernel_at_hard_points_against_mpmath(order):
    record = derivation.derive(order)
    module = _module(order)
    r, phi, theta = _hard_points()
    mpmath.mp.dps = 40
    for kernel in record.kernels:
        width = len(kernel.outputs)
        out = np.empty((r.size, width) if width > 1 else r.size)
        getattr(module, f"{kernel.name}_array")(r, phi, theta, C, R, out)
        got = out.reshape(r.size, width)
        # the vectorized loop and the scalar kernel are both held to mpmath: with fused
        # multiply-adds (CodegenConfig.contract) LLVM fuses a vectorized branch-free loop
        # and a scalar kernel with branches differently, so they need not agree bit for bit
        scalar = np.array([getattr(module, kernel.name)(*p, C, R) for p in zip(r, phi, theta)])
        assert np.array_equal(np.isnan(got), np.isnan(scalar.reshape(got.shape))), kernel.name
        exact = sp.lambdify(kernel.args, list(kernel.outputs), "mpmath", cse=True)
        scale = sp.lambdify(kernel.args, [_absolute(e) for e in kernel.outputs], "mpmath",
                            cse=True)
        both = (got, scalar.reshape(got.shape))
        worst = [0.0, 0.0]  # the loop's, the scalar kernel's: one mpmath reference for both
        for i, point in enumerate(zip(r, phi, theta)):
            args = [mpmath.mpf(float(v)) for v in (*point, C, R)]
            for k, (want, size) in enumerate(zip(exact(*args), scale(*args))):
                for j, values in enumerate(both):
                    err = abs(mpmath.mpf(values[i, k]) - want)
                    worst[j] = max(worst[j], float(err / (size * U)) if size else float(err))
        assert max(worst) <= 16, (kernel.name, worst)  # observed <= 8 (libm of a rounded 3 phi + 2 theta: 1e8)


@pytest.mark.parametrize("order", [1, 2])
def test_outputs_vanishing_at_theta_m_pi_keep_relative_accuracy(order):
    """phi = 0 and theta within ulps of m pi: an output that is zero at exactly m pi is
    small next to it, and it comes out with a small relative error (the recurrence
    Im q^k = Im q^(k-1) cos + Re q^(k-1) sin adds terms of one sign)."""
    record = derivation.derive(order)
    module = _module(order)
    mpmath.mp.dps = 40
    checked = 0
    for m in (-2, 1, 3):
        centre = float(mpmath.mpf(m) * mpmath.pi)
        thetas = [centre, math.nextafter(centre, math.inf), math.nextafter(centre, -math.inf)]
        for kernel in record.kernels:
            at_m_pi = {derivation.phi: 0, derivation.theta: m * sp.pi}
            vanishing = [k for k, e in enumerate(map(sp.sympify, kernel.outputs))
                         if e.has(derivation.theta) and sp.simplify(e.subs(at_m_pi)) == 0]
            exact = sp.lambdify(kernel.args, list(kernel.outputs), "mpmath", cse=True)
            for theta in thetas:
                got = np.atleast_1d(getattr(module, kernel.name)(0.5 * R, 0.0, theta, C, R))
                want = exact(*(mpmath.mpf(v) for v in (0.5 * R, 0.0, theta, C, R)))
                for k in vanishing:
                    assert want[k] != 0
                    rel = float(abs(mpmath.mpf(got[k]) - want[k]) / abs(want[k]))
                    assert rel <= 16 * U, (kernel.name, k, theta, rel)
                    checked += 1
    assert checked >= 9


@pytest.mark.parametrize("kernel", ["surface_rigid", "unit_normal_rigid"])
def test_threaded_loop_equals_the_one_thread_loop_and_far_points_the_scalar_kernel(kernel):
    """From PARALLEL_MIN points the loop runs in spans on numba's threads: every point as
    the loop on one thread (pieces below PARALLEL_MIN) gives it, bit for bit; points beyond
    the sincos's range (an angle, or the sum phi + theta the normal takes) are recomputed
    after it by the scalar kernel, bit for bit."""
    module = _module(1)
    array, scalar_kernel = getattr(module, f"{kernel}_array"), getattr(module, kernel)
    n = module.PARALLEL_MIN + 1001
    rng = np.random.default_rng(5)
    r, phi, theta = rng.uniform(0, 2 * R, n), rng.uniform(-7, 7, n), rng.uniform(-4, 4, n)
    phi[::997] = 4e7
    theta[5] = np.nan
    out = np.empty((n, 3))
    array(r, phi, theta, C, R, out)
    one_thread = np.empty((n, 3))
    for lo in range(0, n, module.PARALLEL_MIN // 3):
        hi = min(n, lo + module.PARALLEL_MIN // 3)
        array(r[lo:hi], phi[lo:hi], theta[lo:hi], C, R, one_thread[lo:hi])
    assert np.array_equal(out, one_thread, equal_nan=True)
    far = np.flatnonzero(phi == 4e7)
    scalar = np.array([scalar_kernel(r[i], phi[i], theta[i], C, R) for i in far])
    assert far.size > 10 and np.array_equal(out[far], scalar)
    # theta = NaN: NaN where theta enters (the normal's z does not depend on it)
    assert np.isnan(out[5, :2]).all() and np.isfinite(np.delete(out, 5, axis=0)).all()


def test_several_scale_values_run_once_per_pair():
    """The loops take one (c, R) for all points; arrays of them give each point its own."""
    rng = np.random.default_rng(6)
    r, phi, theta = rng.uniform(0, 0.2, 40), rng.uniform(-3, 3, 40), rng.uniform(-3, 3, 40)
    c = np.where(np.arange(40) % 3 == 0, 0.5, 0.7)
    R_ = np.array([0.1, 0.12])[np.arange(40) % 2]
    got = geometry.surface(r, phi, theta, c, R_)
    each = np.array([geometry.surface(*p) for p in zip(r, phi, theta, c, R_)])
    assert np.array_equal(got, each)
    assert geometry.curvatures(r[:, None], 0.0, 0.0, c[None, :3], 0.12).shape == (40, 3, 4)


def test_unit_phase_form_replaces_integer_combinations_only():
    """cos/sin of integer combinations become products of powers of the phases (any sign,
    any mix); a half angle is left to libm; the result equals the trig form."""
    from enneper_sym.derive.unit_phases import cos_sin, unit_phase_form

    phi, theta, a = sp.symbols("phi theta a", real=True)
    exprs = [a * sp.cos(3 * phi - 2 * theta) + sp.sin(theta - phi), sp.sin(phi / 2) ** 2,
             sp.cos(2 * theta) * sp.sin(-4 * phi)]
    form = unit_phase_form(exprs, (phi, theta))
    assert form.angles == (phi, theta)
    assert not form.expressions[0].has(sp.cos, sp.sin)
    assert form.expressions[1] == exprs[1]
    values = {phi: 0.37, theta: -2.9, a: 1.7}
    for angle in (phi, theta):
        c, s = cos_sin(angle)
        values.update({c: math.cos(values[angle]), s: math.sin(values[angle])})
    for symbol, value in form.lines:
        values[symbol] = float(value.subs(values))
    for got, want in zip(form.expressions, exprs):
        assert float(got.subs(values)) == pytest.approx(float(want.subs(values)), abs=1e-15)


def test_config_refuses_fastmath_with_unit_phases_and_unknown_loops():
    from enneper_sym.derive import codegen

    with pytest.raises(ValueError, match="fastmath"):
        codegen.CodegenConfig(fastmath=True, unit_phases=("phi",))
    with pytest.raises(ValueError, match="array_loops"):
        codegen.CodegenConfig(array_loops="simd")
    with pytest.raises(ValueError, match="contract"):  # Dekker's split needs rounded products
        codegen.CodegenConfig(contract=True, cycle_phases=(("omega_D_t", "f", "t"),))


def _torque_points():
    """(theta, t) next to multiples of pi/2 in theta and in 2 pi f t, at large t, at a large
    theta and beyond the sincos's range in theta (libm there)."""
    halves = [float(mpmath.mpf(m) * mpmath.pi / 2) for m in range(-4, 5)]
    thetas = sorted({*halves, *(math.nextafter(x, math.inf) for x in halves),
                     *(math.nextafter(x, -math.inf) for x in halves), 0.4, 1e3 + 0.1,
                     2 * SINCOS_LIMIT + 0.5})
    quarters = [k / (4 * F) for k in (0, 1, 2, 3, 5, 40, 4 * 10**5 + 1)]  # 2 pi f t = k pi/2
    times = sorted({*quarters, *(math.nextafter(x, math.inf) for x in quarters),
                    *(math.nextafter(x, -math.inf) for x in quarters if x), 0.0123, 9.87,
                    1e4 + 0.0371, 3.3e6 + 0.0177, 7e8 + 0.09})
    return [(th, t) for th in thetas for t in times]


F = 4.0  # Hz: 2 pi f t = k pi / 2 at t = k / (4 f), exactly in doubles
# (phi_m, theta_bar, rotor plane a, b): on the axes and off them
PLACEMENTS = [(0.0, 0.0, (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)),
              (float(mpmath.pi / 2), -0.3, (1.0, 0.0, 0.0), (0.0, 1.0, 0.0)),
              (2.5, 1.1, (0.6, 0.0, 0.8), (0.0, 1.0, 0.0))]


@pytest.mark.parametrize("moment", ["normal", "radial"])
def test_dipole_torque_at_hard_points_against_mpmath(moment):
    """The torque kernel (packed parameters, unit phases of theta, phi_m, theta_bar and the
    rotor phase 2 pi f t reduced in cycles) within a few u of the torque -dU/dtheta of the
    drive's model at 40 digits, on the same double inputs, where its trig arguments sit next
    to multiples of pi/2 and where t is large (a rounded 2 pi f t is |2 pi f t| u off)."""
    from enneper_sym.derive import magnet

    module = importlib.import_module("enneper_sym.generated."
                                     + ("magnet" if moment == "normal" else "magnet_radial"))
    torque = -sp.diff(magnet.model(moment)["U"], magnet.theta)
    symbols = (magnet.theta, magnet.t, magnet.f, *magnet.PLACEMENT, magnet.m1, magnet.m2,
               magnet.mu0, *magnet.PLANE)
    assert module.DIPOLE_TORQUE_P == tuple(str(s) for s in symbols[2:])
    exact = sp.lambdify(symbols, torque, "mpmath", cse=True)
    scale = sp.lambdify(symbols, _absolute(torque), "mpmath", cse=True)
    mpmath.mp.dps = 40
    worst = 0.0
    for phi_m, theta_bar, a, b in PLACEMENTS:
        p = np.array((F, 0.1, phi_m, theta_bar, 0.9, 0.1, 0.05, 0.18, 32.0, 4e-7 * math.pi,
                      *a, *b))
        for theta, t in _torque_points():
            got = module.dipole_torque(theta, t, p)
            args = [mpmath.mpf(float(v)) for v in (theta, t, *p)]
            err = abs(mpmath.mpf(got) - exact(*args))
            worst = max(worst, float(err / (scale(*args) * U)))
    assert worst <= 16, worst  # observed 1e-3 (normal); libm of a rounded 2 pi f t: 1.6e6


def test_cycle_sincos_is_within_three_u():
    """The rotor's sin, cos(2 pi f t) reduced in cycles and 64ths of one (derive/
    unit_phases.py) within 3 u of sin, cos of the exact 2 pi f t of the same doubles: next to
    each 64th of a cycle (where the table entry changes), next to whole cycles, at large t,
    and spread."""
    from enneper_sym.generated import magnet

    rng = np.random.default_rng(5)
    points = []
    for f in (1.0, 4.0, 3.7, 5.99):
        for k in [*range(-70, 130), *rng.integers(0, 10**9, 60)]:
            t = float(k) / (64 * f)
            points += [(f, t), (f, math.nextafter(t, 0)), (f, math.nextafter(t, math.inf)),
                       (f, (k + 0.5) / (64 * f))]
    points += [(float(f), float(t)) for f, t in zip(rng.uniform(0.1, 60, 2000),
                                                     np.exp(rng.uniform(-30, 22, 2000)))]
    mpmath.mp.dps = 40
    worst = 0.0
    for f, t in points:
        s, c = magnet._cycle_sincos(f, t)
        x = 2 * mpmath.pi * mpmath.mpf(f) * mpmath.mpf(t)
        worst = max(worst, float(abs(s - mpmath.sin(x))) / U, float(abs(c - mpmath.cos(x))) / U)
    assert worst <= 3, worst  # observed 1.5; the reduction it replaced: pi (below p = 1/2)
