"""Fitting a measured free decay: the Methods' estimates and a least-squares damped pendulum,
the sheet's aging and viscosity from them, and a scene of the fitted sheet.

The trace (CSV, one row a sample) has a time column ``t`` (s, strictly increasing) and an
angle column: ``orientation`` (rad, the camera's orientation angle, e.g. from
``enneper-sym track``), converted to the total Bonnet angle through the package's camera
model (:func:`bonnet_from_orientation`), or ``theta`` (rad, already the Bonnet angle, e.g. a
``timeseries.csv`` of ``enneper-sym run``). Then:

1. the Methods' procedure as printed (``analysis.free_dynamics_fit``: peaks, exponential fit
   of their envelope, f_D = N / (T_last - T_first), f0 from the definition of f_D) on the
   oscillatory part of the trace as it approaches equilibrium: from the first sample after
   which |theta - equilibrium| stays below SMALL_ANGLE, to the last one above NOISE_WIDTHS
   times the noise;
2. the damped pendulum theta'' + 2 (beta/I) theta' + (k/I) sin(theta - offset) = 0 (the
   generated right-hand side, with (beta/I, k/I) from (f0, t_relax) by the generated
   ``pendulum_per_inertia``) fitted to the whole trace by nonlinear least squares
   (``scipy.optimize.least_squares``) in (theta0, f0, t_relax, phase, offset): at the first
   sample t_1, theta = offset + theta0 cos(phase) and theta' = -2 pi f0 theta0 sin(phase);
   uncertainties from the covariance s^2 (J^T J)^-1 of the residuals at the optimum;
3. the aging delta and viscosity tau of the scene's sheet whose derived f0 and t_relax are
   those fitted, by root finding on :class:`enneper_sym.sheet.Sheet` itself (f0 depends on
   delta alone; t_relax = I/beta then fixes tau), uncertainties propagated linearly.
"""

from __future__ import annotations

import csv
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import analysis, output

ANGLES = {"orientation": "orientation", "bonnet": "theta"}  # --angle -> CSV column
MIN_SAMPLES = 20
MIN_PEAKS = 3
SMALL_ANGLE = 0.25  # rad: the small-angle window (frequency shift A^2/16 < 0.4 %)
NOISE_WIDTHS = 5.0  # the Methods' window ends where the oscillation sinks into the noise
TABLE_POINTS = 721  # samples of the orientation relation over one period of theta


class FitError(ValueError):
    """A trace (or a fit of it) that cannot be used: which file, and why."""

    def __init__(self, source, reason: str):
        super().__init__(f"{source}: {reason}")
        self.source, self.reason = str(source), reason


def read_trace(path: Path, column: str):
    """(t, angle) from the CSV at ``path``; raises FitError for a bad trace."""
    path = Path(path)
    try:
        with open(path, newline="") as handle:
            rows = list(csv.reader(handle))
    except (OSError, UnicodeDecodeError) as err:
        raise FitError(path, f"cannot read: {getattr(err, 'strerror', None) or err}") from None
    if not rows:
        raise FitError(path, "empty file")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in ("t", column) if c not in header]
    if missing:
        raise FitError(path, f"wrong columns: needs t and {column}, missing "
                       f"{', '.join(missing)} (found: {', '.join(header) or 'none'})")
    i, j = header.index("t"), header.index(column)
    values = []
    for n, row in enumerate(rows[1:], start=2):
        try:
            values.append((float(row[i]), float(row[j])))
        except (ValueError, IndexError):
            raise FitError(path, f"line {n}: t and {column} must be numbers") from None
    if len(values) < MIN_SAMPLES:
        raise FitError(path, f"too short: {len(values)} samples < {MIN_SAMPLES}")
    t, angle = np.array(values).T
    bad = np.flatnonzero(~np.isfinite(t) | ~np.isfinite(angle))
    if bad.size:
        raise FitError(path, f"line {bad[0] + 2}: NaN or infinite value")
    back = np.flatnonzero(np.diff(t) <= 0)
    if back.size:
        raise FitError(path, f"line {back[0] + 3}: time is not increasing "
                       f"({t[back[0]]:g} s then {t[back[0] + 1]:g} s)")
    return t, angle


def bonnet_from_orientation(orientation, sheet, camera_height):
    """The total Bonnet angle whose silhouette has the given orientation (rad, unwrapped),
    by inverting ``analysis.orientation_angle`` (the package's camera model at this height)
    over one period of theta; the result continues it periodically. Returns (theta, rate)
    with rate the mean d(orientation)/d(theta) of the model (derived: 1/2)."""
    theta = np.linspace(0.0, 2 * np.pi, TABLE_POINTS)
    psi = analysis.orientation_angle(theta, sheet.c, sheet.R, sheet.r_edge, camera_height,
                                     sheet.order)[0]
    turn = psi[-1] - psi[0]  # the orientation's change over one period of theta
    if not np.all(np.diff(psi) * np.sign(turn) > 0):
        raise ValueError("the camera model's orientation is not monotone in the Bonnet angle: "
                         "it cannot be inverted")
    if abs(abs(turn) - np.pi) > 1e-6:
        raise ValueError(f"the camera model's orientation turns by {turn:.6g} rad per turn of "
                         "the Bonnet angle, not by pi")
    from scipy.interpolate import PchipInterpolator

    inverse = PchipInterpolator(psi if turn > 0 else psi[::-1],
                                theta if turn > 0 else theta[::-1])
    shifted = np.asarray(orientation, float) - psi[0]
    periods = np.floor(shifted / turn)
    return inverse(psi[0] + shifted - periods * turn) + 2 * np.pi * periods, turn / (2 * np.pi)


def pendulum(t, theta0, f0, t_relax, phase, offset):
    """theta(t) of the damped pendulum with the fit's parameters, from t[0]."""
    from scipy.integrate import odeint

    from .generated import dynamics

    beta, k = dynamics.pendulum_per_inertia(f0, t_relax)

    def rhs(_t, y):
        return dynamics.pendulum_rhs(y[0] - offset, y[1], 1.0, beta, k)

    y0 = [offset + theta0 * math.cos(phase), -2 * math.pi * f0 * theta0 * math.sin(phase)]
    # LSODA (ODEPACK): its loop is compiled, a few times faster here than solve_ivp's.
    theta, info = odeint(rhs, y0, t, rtol=1e-11, atol=1e-12, tfirst=True, full_output=True)
    if info["message"] != "Integration successful.":
        raise FitError("model", f"the pendulum could not be integrated ({info['message']})")
    return theta[:, 0]


PARAMETERS = ("theta0", "f0", "t_relax", "phase", "offset")
UNITS = {"theta0": "rad", "f0": "Hz", "t_relax": "s", "phase": "rad", "offset": "rad"}


@dataclass(frozen=True)
class PendulumFit:
    values: dict  # PARAMETERS -> value
    errors: dict  # PARAMETERS -> standard error
    covariance: np.ndarray
    residual_rms: float
    model: np.ndarray
    nfev: int
    message: str


def least_squares_fit(t, theta, guess: dict) -> PendulumFit:
    from scipy.optimize import least_squares

    def residuals(p):
        return pendulum(t, *p) - theta

    low = [0.0, 1e-9, 1e-9, -np.inf, -np.inf]
    x0 = [guess[p] for p in PARAMETERS]
    # Difference steps of 1e-4 (relative): the adaptive integrator's model is smooth in the
    # parameters only down to its error; with steps of 1e-6 the noisy Jacobian stalled the
    # iteration 0.3 standard errors from the optimum, depending on the start.
    res = least_squares(residuals, x0, bounds=(low, np.inf), x_scale="jac", xtol=1e-12,
                        ftol=1e-12, gtol=1e-12, diff_step=1e-4)
    if not res.success:
        raise FitError("least squares", res.message)
    dof = max(t.size - len(PARAMETERS), 1)
    s2 = float(res.fun @ res.fun) / dof
    try:
        cov = np.linalg.inv(res.jac.T @ res.jac) * s2
    except np.linalg.LinAlgError:
        cov = np.full((len(PARAMETERS),) * 2, np.nan)
    values = dict(zip(PARAMETERS, map(float, res.x)))
    errors = dict(zip(PARAMETERS, map(float, np.sqrt(np.abs(np.diag(cov))))))
    return PendulumFit(values, errors, cov, math.sqrt(s2), theta + res.fun, int(res.nfev),
                       res.message)


def methods_window(t, theta, equilibrium, noise, small=SMALL_ANGLE):
    """The oscillatory regime as the angle approaches equilibrium: from the first sample after
    which |theta - equilibrium| stays below ``small`` to the zero crossing that closes the
    last half-cycle reaching above NOISE_WIDTHS times ``noise``; a boolean mask."""
    dev = np.abs(theta - equilibrium)
    large = np.flatnonzero(dev > small)
    start = large[-1] + 1 if large.size else 0
    visible = np.flatnonzero(dev > NOISE_WIDTHS * noise)
    end = visible[-1] if visible.size else -1
    if 0 <= end < t.size - 1:
        side = np.signbit(theta[end:] - equilibrium)
        crossing = np.flatnonzero(side != side[0])
        end = end + crossing[0] if crossing.size else t.size - 1
    keep = np.zeros(t.size, bool)
    keep[start:end + 1] = True
    return keep


def methods_fit(t, theta, equilibrium, noise, source, window=None):
    """The Methods' estimates (``analysis.free_dynamics_fit``) on ``window`` (start, stop in
    s) or on :func:`methods_window`: (FreeFit or None, mask, None or why it failed). An
    explicit window without peaks is refused."""
    if window is None:
        keep = methods_window(t, theta, equilibrium, noise)
        where = (f"the small-angle oscillations (|theta - equilibrium| < {SMALL_ANGLE} rad, "
                 f"above {NOISE_WIDTHS:g} noise widths of {noise:.2g} rad)")
    else:
        keep = (t >= window[0]) & (t <= window[1])
        where = f"{window[0]:g}..{window[1]:g} s"
    try:
        return analysis.free_dynamics_fit(t[keep], theta[keep], equilibrium), keep, None
    except ValueError as err:
        if window is not None:
            raise FitError(source, f"--methods-window: no peaks to fit in {where}: {err}") \
                from None
        return None, keep, f"the Methods' fit was not possible on {where}: {err}"


def noise_estimate(theta):
    """The noise of a densely sampled trace: robust spread of its second differences."""
    d2 = np.diff(theta, 2)
    return float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / math.sqrt(6))


def first_guess(t, theta, source) -> dict:
    """Start values for the least squares: the equilibrium from the last fifth of the trace,
    f0 and t_relax from the peaks above the noise (the Methods' estimates without the
    small-angle restriction), amplitude and phase from the first samples. A trace without
    three such peaks is refused."""
    equilibrium = float(np.median(theta[-max(theta.size // 5, 3):]))
    noise = noise_estimate(theta)
    keep = methods_window(t, theta, equilibrium, noise, small=np.inf)
    try:
        peaks = analysis.free_dynamics_fit(t[keep], theta[keep], equilibrium)
    except ValueError as err:
        raise FitError(source, f"no peaks above {NOISE_WIDTHS:g} noise widths ({noise:.2g} "
                       f"rad) around the equilibrium {equilibrium:.4g} rad: {err}") from None
    f0 = peaks.natural_frequency
    a = theta[0] - equilibrium
    slope = np.polyfit(t[:5] - t[0], theta[:5], 2)[1]  # theta'(t_1)
    b = -slope / (2 * math.pi * f0)
    return {"theta0": math.hypot(a, b), "f0": f0, "t_relax": peaks.relaxation_time,
            "phase": math.atan2(b, a), "offset": equilibrium}


def sheet_from(sheet, f0, t_relax, source="fit"):
    """The scene's sheet with the aging whose derived f0 is ``f0`` and the viscosity whose
    derived t_relax (at that aging) is ``t_relax``; root finding on the Sheet."""
    from scipy.optimize import brentq

    def frequency(aging):
        return sheet.replace(aging=aging).natural_frequency - f0

    grid = np.linspace(0.0, 1.0, 65)
    values = np.array([frequency(a) for a in grid])
    change = np.flatnonzero(np.diff(np.sign(values)) != 0)
    if not change.size:
        raise FitError(source, f"f0 = {f0:.6g} Hz is out of reach of the scene's sheet: its "
                       f"derived f0 spans {values.min() + f0:.6g}..{values.max() + f0:.6g} Hz "
                       "for aging in [0, 1] (check its geometry and material)")
    a, b = grid[change[0]], grid[change[0] + 1]
    aging = brentq(frequency, a, b, xtol=1e-15, rtol=1e-14)
    aged = sheet.replace(aging=aging)

    def relaxation(log_tau):
        return math.log(aged.replace(viscosity=math.exp(log_tau)).relaxation_time / t_relax)

    log_tau = brentq(relaxation, -60.0, 60.0, xtol=1e-14, rtol=1e-14)
    notes = []
    if change.size > 1:
        notes.append(f"f0 = {f0:.6g} Hz is reached at more than one aging (I_delta > 0): "
                     "the smallest is taken")
    return aged.replace(viscosity=math.exp(log_tau)), notes


def sheet_errors(sheet, fit: PendulumFit):
    """Standard errors of (aging, viscosity) from the fit's covariance of (f0, t_relax)."""
    i, j = PARAMETERS.index("f0"), PARAMETERS.index("t_relax")
    cov = fit.covariance[np.ix_([i, j], [i, j])]
    base = np.array([fit.values["f0"], fit.values["t_relax"]])
    jac = np.empty((2, 2))
    for col in range(2):
        h = 1e-6 * base[col]
        up, down = base.copy(), base.copy()
        up[col] += h
        down[col] -= h
        hi, lo = sheet_from(sheet, *up)[0], sheet_from(sheet, *down)[0]
        jac[:, col] = [(hi.aging - lo.aging) / (2 * h), (hi.viscosity - lo.viscosity) / (2 * h)]
    errors = np.sqrt(np.abs(np.diag(jac @ cov @ jac.T)))
    return float(errors[0]), float(errors[1])


@dataclass
class Result:
    source: str
    angle: str  # "orientation" or "bonnet": what the trace's column is
    t: np.ndarray
    measured: np.ndarray  # the trace's column
    theta: np.ndarray  # the Bonnet angle fitted (total for orientation traces)
    rate: float | None  # d orientation / d theta of the camera model
    pendulum: PendulumFit
    methods: analysis.FreeFit | None  # None: no three peaks in the Methods' window
    window: np.ndarray
    equilibrium: float
    sheet: object  # the fitted Sheet
    errors: tuple  # (aging, viscosity) standard errors
    notes: list = field(default_factory=list)


def fit(path, sc, angle="orientation", window=None) -> Result:
    """Everything ``enneper-sym fit`` reports, for the trace at ``path`` and scene ``sc``;
    ``window`` (start, stop in s) overrides the Methods' automatic window."""
    t, measured = read_trace(path, ANGLES[angle])
    rate, notes = None, []
    if angle == "orientation":
        height = sc.observables["camera_height"]
        if height is None:
            raise FitError(sc.source, "observables.camera_height is not set: converting the "
                           "orientation to the Bonnet angle needs the camera's height (seen "
                           "orthographically the silhouette has no orientation)")
        theta, rate = bonnet_from_orientation(measured, sc.sheet, height)
        notes.append(f"orientation -> Bonnet angle through the camera model at "
                     f"{height:g} m: d(orientation)/d(theta) = {rate:.12g} (the paper's 2 is "
                     "ledger row observables.orientation_vs_bonnet)")
    else:
        theta = measured
    guess = first_guess(t, theta, path)
    pend = least_squares_fit(t, theta, guess)
    equilibrium = pend.values["offset"]
    methods, window, failed = methods_fit(t, theta, equilibrium, pend.residual_rms, path,
                                          window)
    notes += [failed] if failed else []
    sheet, more = sheet_from(sc.sheet, pend.values["f0"], pend.values["t_relax"], path)
    errors = sheet_errors(sc.sheet, pend)
    if angle == "orientation":
        sheet = sheet.replace(preferred_angle=equilibrium)
        notes.append("preferred angle = the fitted equilibrium of the total Bonnet angle "
                     "(assumes the image axes are the lab axes of enneper_sym.camera)")
    return Result(str(path), angle, t, measured, theta, rate, pend, methods, window,
                  equilibrium, sheet, errors, notes + more)


def summary(result: Result, sc) -> dict:
    p, m, s = result.pendulum, result.methods, result.sheet
    return {
        "trace": result.source, "angle": result.angle, "scene": sc.name,
        "camera_height_m": sc.observables["camera_height"],
        "samples": int(result.t.size), "t_first_s": float(result.t[0]),
        "t_last_s": float(result.t[-1]),
        "orientation_per_bonnet": result.rate,
        "least_squares": {
            **{f"{k}_{UNITS[k]}".lower(): v for k, v in p.values.items()},
            "errors": {f"{k}_{UNITS[k]}".lower(): v for k, v in p.errors.items()},
            "residual_rms_rad": p.residual_rms, "nfev": p.nfev, "message": p.message,
        },
        "methods": None if m is None else {
            "peaks": int(m.peak_times.size),
            "window_s": [float(result.t[result.window][0]), float(result.t[result.window][-1])],
            "equilibrium_rad": result.equilibrium, "t_relax_s": m.relaxation_time,
            "damped_frequency_hz": m.damped_frequency, "f0_hz": m.natural_frequency,
        },
        "sheet": {
            "aging": s.aging, "aging_error": result.errors[0],
            "viscosity_pa_s": s.viscosity, "viscosity_error_pa_s": result.errors[1],
            "preferred_angle_rad": s.preferred_angle,
            "natural_frequency_hz": s.natural_frequency,
            "relaxation_time_s": s.relaxation_time, "critical_aging": s.critical_aging,
        },
        "notes": result.notes,
    }


def scene_toml(result: Result, sc, name: str) -> str:
    """A scene of the fitted sheet's free decay from the trace's first sample, loadable by
    ``enneper-sym run``."""
    s, p = result.sheet, result.pendulum.values
    theta1 = result.pendulum.model[0] - p["offset"]
    omega1 = -2 * math.pi * p["f0"] * p["theta0"] * math.sin(p["phase"])
    duration = float(result.t[-1] - result.t[0])
    step = float(f"{np.median(np.diff(result.t)):.12g}")  # 0.004, not 0.0040000000000000036
    description = (f"The fitted sheet of {Path(result.source).name}, released from the state "
                   "of the trace's first sample.")
    sheet_keys = ("c", "R", "r_edge", "thickness", "density", "young", "poisson", "viscosity",
                  "aging", "preferred_angle", "order", "inertia_aging")
    lines = [
        f"# Fitted by `enneper-sym fit` to {result.source} ({result.angle}), with the sheet",
        f"# of {sc.source}: f0 = {p['f0']:.6g} Hz, t_relax = {p['t_relax']:.6g} s.",
        f"name = {json.dumps(name)}",
        f"description = {json.dumps(description)}",
        "", "[sheet]",
        *(f"{k} = {getattr(s, k)!r}" for k in sheet_keys),
        "", "[state]", f"theta = {float(theta1)!r}", f"omega = {float(omega1)!r}",
        "", "[effects]", "damping = true",
        "", "[solver]", f"method = {json.dumps(sc.solver['method'])}",
        f"rtol = {sc.solver['rtol']!r}", f"atol = {sc.solver['atol']!r}",
        "", "[time]", f"duration = {duration!r}", f"output_step = {step!r}",
        "", "[observables]",
    ]
    height = sc.observables["camera_height"]
    lines += ["orientation = true", f"camera_height = {height!r}"] if height else []
    return "\n".join(lines) + "\n"


def write(result: Result, sc, directory: Path) -> list[str]:
    """fitted-scene.toml, summary.json, fit.csv (data, model, residual), fit.png; atomic."""
    name = f"{Path(result.source).stem}-fitted"
    with output.staged(directory) as tmp:
        (tmp / "fitted-scene.toml").write_text(scene_toml(result, sc, name))
        (tmp / "summary.json").write_text(json.dumps(summary(result, sc), indent=2) + "\n")
        with open(tmp / "fit.csv", "w", newline="") as handle:
            out = csv.writer(handle)
            out.writerow(["t", "theta", "model", "residual", "methods_window"])
            model = result.pendulum.model
            out.writerows(zip(result.t.tolist(), result.theta.tolist(), model.tolist(),
                              (result.theta - model).tolist(), result.window.astype(int).tolist()))
        plot(result, tmp / "fit.png")
        names = sorted(p.name for p in tmp.iterdir())
    return names


def plot(result: Result, path: Path):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    p, m = result.pendulum, result.methods
    fig = Figure(figsize=(8, 5.5))
    FigureCanvasAgg(fig)
    top, bottom = fig.subplots(2, 1, sharex=True, gridspec_kw={"height_ratios": (3, 1)})
    label = "Bonnet angle (total) from the orientation" if result.angle == "orientation" \
        else "Bonnet angle"
    top.plot(result.t, result.theta, ".", ms=2, color="0.5", label=f"data: {label}")
    top.plot(result.t, p.model, color="C0", lw=1,
             label=f"damped pendulum: f0 = {p.values['f0']:.4f} ± {p.errors['f0']:.1g} Hz, "
                   f"t_relax = {p.values['t_relax']:.4f} ± {p.errors['t_relax']:.1g} s")
    if m is not None:
        top.plot(m.peak_times, m.peak_values + result.equilibrium, "o", mfc="none",
                 color="C3", label=f"Methods' peaks: f0 = {m.natural_frequency:.4f} Hz, "
                 f"t_relax = {m.relaxation_time:.4f} s")
        top.axvspan(result.t[result.window][0], result.t[result.window][-1], color="C2",
                    alpha=0.08, label="Methods' window")
    top.set_ylabel("theta (rad)")
    top.legend(fontsize=7)
    top.set_title(f"{Path(result.source).name}: aging {result.sheet.aging:.4f} ± "
                  f"{result.errors[0]:.1g}, viscosity {result.sheet.viscosity:.4g} Pa s",
                  fontsize=9)
    bottom.plot(result.t, result.theta - p.model, lw=0.6, color="C1")
    bottom.set_ylabel("residual (rad)")
    bottom.set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
