"""The model hierarchy: linear closed form, forced Mathieu, full nonlinear pendulum.

Each reduced model's error is measured against the full model (``dop853`` at rtol 1e-12)
over a range of amplitudes, with its cost:

* linear closed form, on the free scene (paper-free-aged): the damped harmonic oscillator
  ``theta0 e^{-t/t_relax} (cos w_D t + sin(w_D t) / (w_D t_relax))``, ``t_relax = I/beta``,
  amplitude = the release angle theta0;
* forced Mathieu (the generated ``mathieu_system``, tbar = omega0 t, x = theta), on the
  bounded scene (paper-bounded), integrated by the package's RK4 (``system="mathieu"``) at
  400 steps per drive-or-natural period; the amplitude is set by scaling the rotor moment m2
  and reported as the full model's max |theta|. The linear closed form is not defined for
  the driven scene.

Error: max over the output times of |theta_model - theta_full|, and that relative to
max |theta_full|.
"""

from __future__ import annotations

import math

import numpy as np

from enneper_sym import drive, engine
from enneper_sym import scene as scenes
from enneper_sym.bench.workprecision import best_time
from enneper_sym.integrators import solve

AMPLITUDES = (1e-3, 1e-2, 0.1, 0.3, 1.0, 2.0, 3.0)           # release angle theta0 (rad)
M2_SCALES = (1e-3, 1e-2, 0.03, 0.1, 0.3, 1.0)                  # rotor moment / paper's
QUICK_AMPLITUDES = (1e-3, 0.1, 1.0, 3.0)
QUICK_M2_SCALES = (1e-3, 0.03, 0.3, 1.0)


def linear_closed_form(t, theta0, inertia, beta, stiffness):
    """Damped harmonic oscillator released from rest (underdamped)."""
    lam = beta / inertia
    w_d = math.sqrt(stiffness / inertia - lam * lam)
    decay = np.exp(-lam * t)
    return theta0 * decay * (np.cos(w_d * t) + (lam / w_d) * np.sin(w_d * t))


def mathieu_trajectory(x0, v0, tbar_eval, n_steps, coef):
    """x(tbar_eval) of the forced Mathieu equation by RK4 with n_steps equal steps to the
    last output time (cubic Hermite output between steps)."""
    args = (coef.eps_mu, coef.eps_gamma, coef.w, coef.phase_g, coef.eps_F, coef.phase_F)
    t_end = float(tbar_eval[-1])
    return solve("rk4", (x0, v0), (0.0, t_end), args, system="mathieu", dt=t_end / n_steps,
                 t_eval=tbar_eval).y[0]


def _full(scene, theta0, repeats):
    effects = engine.effects_of(scene)
    t_eval = engine.output_times(scene)
    first, best, sol = best_time(
        lambda: solve("dop853", (theta0, 0.0), (0.0, scene.time["duration"]), effects,
                      t_eval=t_eval, rtol=1e-12, atol=1e-15), repeats)
    return t_eval, sol.y[0], best


def _row(model, scene, amplitude, param, theta, full, seconds, full_seconds):
    scale = float(np.max(np.abs(full)))
    err = float(np.max(np.abs(theta - full)))
    return dict(model=model, scene=scene, parameter=param, amplitude=scale if amplitude is None
                else amplitude, max_abs_theta_full=scale, err_max=err,
                err_rel=err / scale if scale > 0 else math.nan, time_s=seconds,
                full_time_s=full_seconds)


def run(quick=False, repeats=3):
    rows = []
    duration = 1.0 if quick else None
    sets = [] if duration is None else [f"time.duration={duration!r}"]
    free = scenes.load("paper-free-aged", sets)
    sheet = free.sheet
    for theta0 in (QUICK_AMPLITUDES if quick else AMPLITUDES):
        t, full, t_full = _full(free, theta0, repeats)
        _, best, lin = best_time(lambda: linear_closed_form(t, theta0, sheet.inertia,
                                                            sheet.damping, sheet.stiffness),
                                 repeats)
        rows.append(_row("linear closed form", free.name, theta0, f"theta0={theta0:g}", lin,
                         full, best, t_full))
        rows.append(_row("full nonlinear (dop853 1e-12)", free.name, theta0,
                         f"theta0={theta0:g}", full, full, t_full, t_full))
    bsets = ([] if duration is None else [f"time.duration={3 * duration!r}",
                                          f"time.transient={duration!r}"])
    base = scenes.load("paper-bounded", bsets)
    m2 = base.effects["magnet"]["m2"]
    for scale in (QUICK_M2_SCALES if quick else M2_SCALES):
        s = scenes.load("paper-bounded", bsets + [f"effects.magnet.m2={m2 * scale!r}"])
        t, full, t_full = _full(s, s.state["theta"], repeats)
        coef = drive.coefficients(engine.placement(s), I=s.sheet.inertia, beta=s.sheet.damping,
                                  k=s.sheet.stiffness, f=s.effects["magnet"]["f"])
        omega0 = coef.omega0
        tbar = t * omega0
        period = 2 * math.pi / max(1.0, coef.w)
        n = int(math.ceil(tbar[-1] / period * 400))
        _, best, x = best_time(lambda: mathieu_trajectory(
            s.state["theta"], s.state["omega"] / omega0, tbar, n, coef), repeats)
        rows.append(_row("forced Mathieu (generated, RK4)", s.name, None, f"m2x{scale:g}", x,
                         full, best, t_full))
        rows.append(_row("full nonlinear (dop853 1e-12)", s.name, None, f"m2x{scale:g}", full,
                         full, t_full, t_full))
    return rows
