"""The integrator template on its own toy system, and the emitted modules it generates.

The toy system (enneper_sym.integrators.toy) is x'' + 2 zeta omega x' + omega^2 x =
a cos(Omega t), whose closed form (homogeneous part + steady state) is the reference. The
SDIRK4 tableau is checked against the order conditions; its stiffness against the exact
decay of a stiff linear oscillator; pausing (for a progress bar) against a run that does not
pause, bit for bit; the integrator modules against the template's text.
"""

import math

import numpy as np
import pytest

from enneper_sym import integrators
from enneper_sym.integrators import SaveAt, StepControl, solve
from enneper_sym.integrators import _tableaus as T

OMEGA, ZETA, AMP, DRIVE = 1.3, 0.08, 0.7, 2.1
TOY = np.array([OMEGA, ZETA, AMP, DRIVE])


def toy_exact(t, x0, v0, omega=OMEGA, zeta=ZETA, a=AMP, drive=DRIVE):
    """Closed form of the damped driven oscillator (underdamped, zeta < 1)."""
    t = np.asarray(t, dtype=float)
    denom = (omega**2 - drive**2) ** 2 + (2 * zeta * omega * drive) ** 2
    ca = a * (omega**2 - drive**2) / denom  # steady state ca cos + sa sin
    sa = a * 2 * zeta * omega * drive / denom
    wd = omega * math.sqrt(1 - zeta**2)
    g = zeta * omega
    x_h0, v_h0 = x0 - ca, v0 - sa * drive
    c1, c2 = x_h0, (v_h0 + g * x_h0) / wd
    e = np.exp(-g * t)
    x = e * (c1 * np.cos(wd * t) + c2 * np.sin(wd * t)) + ca * np.cos(drive * t) + sa * np.sin(drive * t)
    v = (e * (-g * (c1 * np.cos(wd * t) + c2 * np.sin(wd * t))
              + wd * (-c1 * np.sin(wd * t) + c2 * np.cos(wd * t)))
         - ca * drive * np.sin(drive * t) + sa * drive * np.cos(drive * t))
    return np.array([x, v])


@pytest.mark.parametrize("method, opts, tol", [
    ("dopri5", dict(rtol=1e-11, atol=1e-13), 1e-9),
    ("dop853", dict(rtol=1e-12, atol=1e-14), 1e-10),
    ("sdirk4", dict(rtol=1e-9, atol=1e-11), 1e-7),
    ("radau", dict(rtol=1e-10, atol=1e-12), 1e-8),
    ("rk4", dict(dt=1e-3), 1e-11),
])
def test_every_method_against_the_closed_form(method, opts, tol):
    t = np.linspace(0, 20, 201)
    sol = solve(method, [1.0, 0.0], (0, 20), TOY, system="toy", t_eval=t, **opts)
    assert sol.status == 0 and sol.system == "toy"
    assert np.max(np.abs(sol.y - toy_exact(t, 1.0, 0.0))) < tol


@pytest.mark.parametrize("method, order", [("rk4", 4), ("verlet", 2), ("yoshida4", 4)])
def test_fixed_step_orders_on_the_undamped_toy(method, order):
    """Undamped, undriven (the splittings need a conservative system): order of the error
    at t = 10 under step halving."""
    args = np.array([OMEGA, 0.0, 0.0, 0.0])
    errs = []
    steps = (0.1, 0.05, 0.025)
    for h in steps:
        sol = solve(method, [1.0, 0.0], (0, 10), args, system="toy", dt=h, t_eval=[10.0])
        errs.append(np.max(np.abs(sol.y[:, -1] - toy_exact(10.0, 1.0, 0.0, zeta=0, a=0))))
    slope = np.polyfit(np.log(steps), np.log(errs), 1)[0]
    assert abs(slope - order) < 0.2, (slope, errs)


def test_sdirk4_tableau_order_conditions():
    """Order 4 for (c, A, b), order 3 for the embedded b_hat (Butcher's trees up to 4)."""
    A, b, c = T.SDIRK4.a, T.SDIRK4.b, T.SDIRK4.c
    b_hat = b - T.SDIRK4.e
    assert np.allclose(A.sum(axis=1), c, atol=1e-15)
    assert np.allclose(np.diag(A), T.SDIRK4.gamma, atol=0)
    assert np.array_equal(A[-1], b)  # stiffly accurate
    conditions = [(lambda w: w.sum(), 1), (lambda w: w @ c, 1 / 2),
                  (lambda w: w @ c**2, 1 / 3), (lambda w: w @ A @ c, 1 / 6),
                  (lambda w: w @ c**3, 1 / 4), (lambda w: w @ (c * (A @ c)), 1 / 8),
                  (lambda w: w @ A @ c**2, 1 / 12), (lambda w: w @ A @ A @ c, 1 / 24)]
    for f, value in conditions:
        assert f(b) == pytest.approx(value, abs=1e-14)
    for f, value in conditions[:4]:
        assert f(b_hat) == pytest.approx(value, abs=1e-14)
    assert conditions[4][0](b_hat) != pytest.approx(1 / 4, abs=1e-6)  # really order 3
    # L-stability: R(z) = 1 + z b^T (I - z A)^-1 1 -> 0 as z -> -inf
    z = -1e8
    r = 1 + z * b @ np.linalg.solve(np.eye(5) - z * A, np.ones(5))
    assert abs(r) < 1e-6


def test_rk4_record_is_kutta():
    assert np.array_equal(T.RK4.b, [1 / 6, 1 / 3, 1 / 3, 1 / 6])
    assert T.RK4.stages == 4 and T.RK4.d.shape[0] == 0  # cubic Hermite output


def test_sdirk4_on_a_stiff_oscillator_takes_large_steps():
    """zeta = 1e4: the fast mode decays at 2 zeta omega ~ 2.6e4 /s, the slow one at
    omega/(2 zeta) ~ 6.5e-5 /s. An explicit method is held to steps ~ 1/(2.6e4); SDIRK4 follows
    the slow mode (the exact solution) with a few dozen steps."""
    args = np.array([OMEGA, 1e4, 0.0, 0.0])
    t = np.linspace(0, 100, 11)
    sol = solve("sdirk4", [1.0, 0.0], (0, 100), args, system="toy", t_eval=t, rtol=1e-8,
                atol=1e-12)
    root = math.sqrt(1e8 - 1)
    s1, s2 = -OMEGA / (1e4 + root), -OMEGA * (1e4 + root)  # cancellation-free slow exponent
    exact = (s2 * np.exp(s1 * t) - s1 * np.exp(s2 * t)) / (s2 - s1)
    assert sol.status == 0 and sol.nsteps < 200
    assert np.max(np.abs(sol.y[0] - exact)) < 1e-7
    explicit = solve("dopri5", [1.0, 0.0], (0, 100), args, system="toy", t_eval=t, rtol=1e-8,
                     atol=1e-12, max_steps=10_000)
    assert explicit.status == -1  # the explicit method runs out of steps


@pytest.mark.parametrize("method", ["dop853", "dopri5", "sdirk4", "rk4", "radau"])
def test_events_on_the_toy(method):
    """v = 0 at the turning points; between events the closed form crosses once."""
    opts = dict(dt=1e-3) if method == "rk4" else dict(rtol=1e-11, atol=1e-13)
    sol = solve(method, [1.0, 0.0], (0, 15), TOY, system="toy", events=("v_zero",), **opts)
    (t_ev,) = sol.t_events
    assert t_ev.size >= 4
    v_at = toy_exact(t_ev, 1.0, 0.0)[1]
    assert np.max(np.abs(v_at)) < 1e-7
    assert np.all(sol.direction_events[0] == np.where(np.diff(np.r_[0.0, t_ev]) > 0,
                                                      sol.direction_events[0], 0))


@pytest.mark.parametrize("method", ["dop853", "dopri5", "sdirk4", "rk4", "verlet", "radau"])
def test_a_terminal_event_ends_the_run_where_the_whole_run_has_it(method):
    """Terminal(3, after=5): the run ends at the 3rd x = 0 crossing at t >= 5 of the run
    without it (same steps: the same time, bit for bit), status 2, at the event's state;
    the outputs and the other events up to it are the whole run's, nothing after it; paused
    and resumed for a progress bar (the count carried over), the same; every-step output
    ends at the event."""
    args = np.array([OMEGA, 0.0, 0.0, 0.0]) if method == "verlet" else TOY
    opts = dict(dt=1e-2) if method in ("rk4", "verlet") else dict(rtol=1e-9, atol=1e-11)
    t = np.linspace(0, 30, 301)
    kw = dict(system="toy", t_eval=t, events=("v_zero", "x_zero"), **opts)
    whole = solve(method, [1.0, 0.0], (0, 30), args, **kw)
    stop = integrators.Terminal(3, after=5.0)
    cut = solve(method, [1.0, 0.0], (0, 30), args, terminal={"x_zero": stop}, **kw)
    x_zero = whole.t_events[1]
    t_stop = x_zero[x_zero >= 5.0][2]
    assert cut.status == 2 and cut.success and "terminal event" in cut.message
    assert cut.t_final == t_stop == cut.t_events[1][-1]
    assert np.array_equal(cut.y_final, cut.y_events[1][-1])
    assert np.array_equal(cut.t, t[t <= t_stop]) and np.array_equal(cut.y, whole.y[:, t <= t_stop])
    for a, b in zip(whole.t_events, cut.t_events):
        assert np.array_equal(a[a <= t_stop], b)
    if method != "radau":  # SciPy's stepper does not pause
        paused = solve(method, [1.0, 0.0], (0, 30), args, terminal={"x_zero": stop},
                       progress=True, **kw)
        assert paused.t_final == t_stop and np.array_equal(paused.y, cut.y)
    steps = solve(method, [1.0, 0.0], (0, 30), args, system="toy", events=("x_zero",),
                  terminal={"x_zero": stop}, **opts)
    assert steps.t[-1] == steps.t_final == t_stop and np.all(np.diff(steps.t) > 0)


def test_terminal_events_are_validated():
    for bad in (0, 1.5, True):
        with pytest.raises(ValueError, match="count must be an integer >= 1"):
            integrators.Terminal(bad)
    with pytest.raises(ValueError, match="must be among `events`"):
        solve("dop853", [1.0, 0.0], (0, 1), TOY, system="toy", events=("v_zero",),
              terminal={"x_zero": integrators.Terminal()})


@pytest.mark.parametrize("method, opts", [("dop853", dict(rtol=1e-9, atol=1e-12)),
                                          ("sdirk4", dict(rtol=1e-8, atol=1e-11)),
                                          ("rk4", dict(dt=7e-3))])
def test_pausing_for_progress_changes_nothing(method, opts):
    """The loop paused 100 times and resumed from its Result takes the same steps: outputs
    and events bit for bit (only nfev counts the re-evaluated slope at each resume)."""
    t = np.linspace(0, 30, 301)
    kw = dict(system="toy", t_eval=t, events=("v_zero", "x_zero"), **opts)
    whole = solve(method, [1.0, 0.0], (0, 30), TOY, **kw)
    paused = solve(method, [1.0, 0.0], (0, 30), TOY, progress=True, **kw)
    assert np.array_equal(whole.y, paused.y) and np.array_equal(whole.t, paused.t)
    for a, b in zip(whole.t_events, paused.t_events):
        assert np.array_equal(a, b)
    assert whole.nsteps == paused.nsteps
    steps = solve(method, [1.0, 0.0], (0, 30), TOY, system="toy", progress=True, **opts)
    assert np.all(np.diff(steps.t) > 0) and steps.t.size == whole.nsteps + 1


def test_hermite_interpolant_option():
    """SaveAt(interpolant="hermite"): the same steps, output by the cubic Hermite (no extra
    evaluations): error between steps of order h^4, worse than DOP853's own 7th order."""
    t = np.linspace(0, 20, 2001)
    ref = toy_exact(t, 1.0, 0.0)
    native = solve("dop853", [1.0, 0.0], (0, 20), TOY, system="toy", save=SaveAt(t),
                   rtol=1e-10, atol=1e-12)
    cheap = solve("dop853", [1.0, 0.0], (0, 20), TOY, system="toy",
                  save=SaveAt(t, interpolant="hermite"), rtol=1e-10, atol=1e-12)
    assert cheap.nsteps == native.nsteps and cheap.nfev < native.nfev
    err_native = np.max(np.abs(native.y - ref))
    err_cheap = np.max(np.abs(cheap.y - ref))
    assert err_native < 1e-9 < err_cheap < 1e-4


def test_step_control_and_save_at_validate():
    with pytest.raises(ValueError, match="rtol"):
        StepControl(rtol=0.0)
    with pytest.raises(ValueError, match="first_step"):
        StepControl(first_step=-1.0)
    with pytest.raises(ValueError, match="interpolant"):
        SaveAt(None, interpolant="spline")
    with pytest.raises(ValueError, match="symplectic"):
        solve("verlet", [1.0, 0.0], (0, 1), TOY, system="toy", dt=0.1)


def test_methods_and_aliases_are_one_list():
    from enneper_sym import scene

    assert set(scene.METHODS) == {"auto", *integrators.METHODS, *integrators.ALIASES}
    assert all(integrators.canonical(a) in integrators.METHODS for a in integrators.ALIASES)


def test_emitted_modules_are_the_template_bound_to_each_system():
    """Each generated/integrators module holds the template's loops verbatim after its
    binding, and the binding names the system's rhs and size."""
    from pathlib import Path

    from enneper_sym.derive import integrators as emitter

    template = Path(integrators.__file__).with_name("template.py").read_text()
    loops = template.split("# <<< system\n", 1)[1].strip("\n")
    for name in emitter.SYSTEMS:
        module = integrators.module_of(name)
        text = Path(module.__file__).read_text()
        assert "GENERATED FILE: DO NOT EDIT" in text
        assert text.rstrip("\n").endswith(loops)
        assert module.N_STATE == integrators.SYSTEMS[name].size
    assert set(emitter.SYSTEMS) | {"toy"} == set(integrators.SYSTEMS)
