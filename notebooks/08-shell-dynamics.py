# ---
# jupyter:
#   jupytext:
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 8. The plate as a shell in time
#
# The reduction of the paper turns the Kelvin–Voigt sheet into a damped pendulum for the
# Bonnet angle. Here the discrete shell of notebook 6 is integrated in time instead: lumped
# mass on the vertices, the massless edge directors in static balance at every step, the
# Kelvin–Voigt dissipation of the forms' rates derived from the same Rayleigh function as
# the pendulum's beta (`derive/shell.py`, `dissipation_of_rates`), stepped by an
# energy-consistent implicit midpoint (`enneper_sym/integrators/midpoint.py`: a discrete
# gradient, so kinetic + elastic + dissipated - work of the drive is conserved to Newton's
# tolerance). The Bonnet angle is read off by projecting the configuration on the associate
# family; what does not project is the non-isometric residual.
#
# The same from the command line: a scene with `model = "shell"` and `enneper-sym run`.

# %%
import matplotlib.pyplot as plt
import numpy as np

from enneper_sym import fit
from enneper_sym import shell_dynamics as sd
from enneper_sym.derive import shell as claims
from enneper_sym.sheet import Sheet

sheet = Sheet()  # paper-free-aged
run = sd.free_release(sheet, rings=4, theta0=0.3, duration=0.5, dt=2.5e-3)
print(f"{run['dofs']} free dofs, {run['steps']} steps; energy balance {run['balance']:.1e}")
print(f"shell (4 rings): f0 = {run['f0']:.4f} Hz, t_relax = {run['t_relax']:.4f} s")
print(f"pendulum:        f0 = {run['pendulum_f0']:.4f} Hz, "
      f"t_relax = {run['pendulum_t_relax']:.4f} s")

# %% [markdown]
# The shell's Bonnet angle against the reduced pendulum released from the same angle, and
# the non-isometric residual (the rms distance to the nearest family member). At 4 rings
# the mesh is coarse: the frequency is low and t_relax long, see the refinement below.

# %%
pendulum = fit.pendulum(run["t"], 0.3, sheet.natural_frequency, sheet.relaxation_time,
                        0.0, 0.0)
fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
top.plot(run["t"], run["theta"], label="shell (4 rings)")
top.plot(run["t"], pendulum, "--", label="reduced pendulum")
top.set_ylabel("Bonnet angle (rad)")
top.legend()
bottom.plot(run["t"], 1e3 * run["residual"])
bottom.set_ylabel("residual (mm)")
bottom.set_xlabel("t (s)")
fig.tight_layout()
fig.savefig("08-free-release.png", dpi=120)
plt.show()

# %% [markdown]
# Refinement: the Bonnet mode's frequency and its Kelvin–Voigt t_relax = I/beta (the
# derived damping matrix on the mode) at 5-40 rings, as quoted in the ledger
# (`shell.reduction.*`), against the pendulum. The free release at the same mesh agrees
# with these linear values (tests/test_shell_dynamics.py). Converged: +1.06 % in f0 and
# +3.6 % in t_relax, the clamp (it holds the plate near the mount, where -K, the density of
# the dissipation, is largest). In time, the nonlinear shell released from 0.3 and from the
# paper's pi/2 (10 rings, dt 1 ms, `enneper-sym bench --only shell`): from 0.3 the fitted f0
# and t_relax are the mode's to 2e-4; from pi/2 t_relax is 0.35 % and the frequency 0.3 %
# below the mode's, an amplitude dependence of the shell beyond the pendulum's sin theta
# (the same at 5 and 20 rings).

# %%
f_mode, t_mode = claims.RELEASE_F_HZ[1], claims.RELEASE_T_RELAX_S[1]
for label, (f, t) in claims.RELEASE_IN_TIME.items():
    print(f"10 rings, released from {label}: f0 {f:.4f} Hz ({100 * (f / f_mode - 1):+.2f} % "
          f"from the mode), t_relax {t:.5f} s ({100 * (t / t_mode - 1):+.2f} %)")

# %%
spacing = sheet.r_edge / np.array(claims.RELEASE_RINGS)
fig, (left, right) = plt.subplots(1, 2, figsize=(9, 3.5))
left.plot(1e3 * spacing, claims.RELEASE_F_HZ, "o-", label="shell")
left.axhline(claims.REDUCED_F0_HZ, color="k", ls="--", label="pendulum")
left.axhline(claims.RELEASE_EXTRAPOLATED[0], color="C0", ls=":", label="extrapolated")
left.set_xlabel("mean spacing r_edge/rings (mm)")
left.set_ylabel("f0 (Hz)")
left.legend()
right.plot(1e3 * spacing, claims.RELEASE_T_RELAX_S, "o-")
right.axhline(claims.REDUCED_T_RELAX_S, color="k", ls="--")
right.axhline(claims.RELEASE_EXTRAPOLATED[1], color="C0", ls=":")
right.set_xlabel("mean spacing r_edge/rings (mm)")
right.set_ylabel("t_relax (s)")
fig.tight_layout()
fig.savefig("08-reduction-convergence.png", dpi=120)
plt.show()

# %% [markdown]
# The damping's continuum limit: the shell's Rayleigh function of the Bonnet motion's
# velocity dX/dtheta (and the directors' rate), on the annulus between the clamp and the
# edge with nothing held, against the pendulum's beta = (tau h^3/6) int(-K) dA over the same
# annulus (the generated closed form): +6.0e-3, -1.5e-3, -5.6e-4 at 5, 10, 20 rings, and
# -1.5e-4 at 40 (the suite's test runs 10, 20, 40 rings: observed order 1.88 from 20 to 40).

# %%
from enneper_sym import modes
from enneper_sym.generated import dynamics as closed_forms
from enneper_sym.mesh import disk
from enneper_sym.shell import CLAMP_RADIUS, Shell

beta = (closed_forms.damping(sheet.r_edge, sheet.R, sheet.thickness, sheet.viscosity, 1)
        - closed_forms.damping(CLAMP_RADIUS, sheet.R, sheet.thickness, sheet.viscosity, 1))
damping_rings, damping_errors = (5, 10, 20), []
for n in damping_rings:
    free = Shell(sheet, disk(n, sheet.r_edge, CLAMP_RADIUS), clamp="free")
    d, _, _ = free.dissipation(free.q_rest, free.state(*modes.bonnet_field(free)))
    damping_errors.append(d / beta - 1)
    print(f"{n:3d} rings: D(dX/dtheta) / beta - 1 = {damping_errors[-1]:+.2e}")
fig, ax = plt.subplots(figsize=(4.5, 3.2))
ax.loglog(1e3 * sheet.r_edge / np.array(damping_rings), np.abs(damping_errors), "o-")
ax.set(xlabel="mean spacing r_edge/rings (mm)", ylabel="|D / beta - 1|",
       title="the damping's continuum limit")
fig.tight_layout()
fig.savefig("08-damping-limit.png", dpi=120)
plt.show()

# %% [markdown]
# ## Driven: the shell against the pendulum
#
# The paper's driven scenes as shells: `paper-bounded` (f = 1 Hz, d = 7 cm) and
# `paper-spinning` (f = 4 Hz, d = 5 cm), the sheet magnet's dipole on its face of the mesh
# (`shell_dynamics.Magnet`, the generated `dipole_face`), against `enneper-sym run` of the
# same scene as the pendulum. Both are classified alike from their Bonnet angles after the
# scene's transient (`analysis.regime`: two crossings over the top; the locking ratio's
# least-squares slope over pi f). Then the drive near the flapping mode: at the studies'
# mesh (5 rings) the mode is at 86.5 Hz (55 Hz converged, `shell.flapping_frequency`), so
# the drive is set to the mesh's own mode, half and a third of it, and twice it (the
# parametric resonance), at d = 5 cm with a step of 0.5 ms (~23 per flapping period), and
# the same at 10 rings (the mode converged, 55.2 Hz; 1 ms, 0.5 ms at 2 f_flap);
# and the paper's 1-6 Hz at d = 4 cm, its "small d". The shell runs are expensive (5 rings:
# ~0.1 s per step), so they were run once, by `python -m enneper_sym.shell_study CASE`,
# into `benchmarks/shell-study.csv` (one row per case, both models) and
# `benchmarks/shell-study-series.csv` (the shell's Bonnet angle every 10 ms, the flapping
# amplitude and the non-isometric residual as their envelopes over each 10 ms); the
# pendulum runs here.

# %%
import csv
from collections import defaultdict

from enneper_sym import shell_study

cases = {r["case"]: r for r in csv.DictReader(open(shell_study.TABLE))}
series = defaultdict(lambda: defaultdict(list))
for r in csv.DictReader(open(shell_study.SERIES)):
    for key in ("t", "theta", "flapping_envelope_m", "residual_max_m"):
        series[r["case"]][key].append(float(r[key]))
series = {k: {key: np.array(v) for key, v in s.items()} for k, s in series.items()}
print(f"{'case':<14}{'f (Hz)':>9}{'d (cm)':>8}  {'pendulum':<22}{'shell':<22}"
      f"{'max flapping':>13}{'max residual':>13}")
for label, r in cases.items():
    pend = f"{r['pendulum_regime']} {float(r['pendulum_ratio']):+.3f}"
    shel = f"{r['shell_regime']} {float(r['shell_ratio']):+.3f}"
    print(f"{label:<14}{float(r['f_hz']):9.3f}{100 * float(r['d_m']):8.1f}  {pend:<22}"
          f"{shel:<22}{1e3 * float(r['shell_max_flapping_m']):10.3f} mm"
          f"{1e3 * float(r['shell_max_residual_m']):10.3f} mm")

# %%
shown = [c for c in ("bounded-5", "spinning-5") if c in series]
if shown:  # the paper's scenes, once their shell runs are in the table
    fig, axes = plt.subplots(len(shown), 1, figsize=(8, 2.8 * len(shown)), squeeze=False)
    for ax, label in zip(axes[:, 0], shown):
        r = cases[label]
        ref = shell_study.pendulum(r["scene"], shell_study.CASES[label]()[3])
        ax.plot(ref["t"], ref["theta"], color="k", lw=0.8, label="pendulum")
        ax.plot(series[label]["t"], series[label]["theta"], color="C0", label="shell (5 rings)")
        ax.axvline(float(r["transient_s"]), color="grey", ls=":")
        ax.set_title(f"{r['scene']}: f = {float(r['f_hz']):g} Hz, d = {100 * float(r['d_m']):g} cm")
        ax.set_ylabel("Bonnet angle (rad)")
        ax.legend(loc="upper left", fontsize=8)
    axes[-1, 0].set_xlabel("t (s)")
    fig.tight_layout()
    fig.savefig("08-driven.png", dpi=120)
    plt.show()

# %% [markdown]
# **The shell does not spin where the pendulum does.** At 5 rings (dt 2 ms) `paper-bounded`
# stays bounded in both models, but the shell's Bonnet angle swings to 0.59 rad where the
# pendulum's reaches 0.96; `paper-spinning` (the paper's Fig. 3c spinning case) spins as the
# pendulum and stays bounded as the shell, |theta| <= 0.73 rad, no crossing over the top in
# 10 s. At the paper's small d = 4 cm the pendulum spins at 2, 4 and 6 Hz and the shell at
# none of them (|theta| <= 0.99 rad; table above). What the pendulum cannot have
# is in the last column: the sheet magnet's pull (~0.5 N at 5 cm) bends the edge it is
# glued to off the associate family by up to 12-14 mm, the non-isometric residual, and the
# drive's work goes into that local bending and its Kelvin–Voigt loss instead of turning
# the sheet along the Bonnet isometry. With our estimate Y = 1 MPa a 3 mm plate does bend
# that much (cantilever estimate F L^2/D of centimetres over its 6 cm radius): the reduction
# to the Bonnet angle assumes an isometric response the drive of the paper's magnets does
# not leave it. Ledger rows `shell.driven_regimes` and `shell.small_d_spinning` (verdict:
# differs from the paper's narrative). These are 5-ring runs (the Bonnet mode at 5.78 Hz
# there, 6.06 Hz converged); at 10 rings `spinning-10` (6 s) is bounded too, |theta| <=
# 0.66 rad, the residual up to 9.9 mm, and so is `low-6hz-d4-10` (d = 4 cm, 6 Hz, where
# the 5-ring shell came nearest to spinning: |theta| <= 1.00 rad, the pendulum 115 rad):
# the verdict does not hang on the mesh. Each row is
# reproduced by `python -m enneper_sym.shell_study CASE` (5 rings: ~40-100 ms a step of 2 ms, so 10 s of
# `paper-spinning` takes ~8 min on the shared machine; 10 rings ~4x that).
#
# **The camera sees the shell.** The `orientation` column of a shell run is the camera
# model applied to the shell's own vertices (`analysis.surface_orientation`: exact moments
# of the projected triangles, the clamp's hole capped). On the family it is the pendulum's
# `analysis.orientation_angle` to round-off at 5 rings (tests/test_shell_run.py): without a
# fold the silhouette is bounded by the edge alone. Off the family the two differ, and the
# difference is the camera's view of the non-isometric part.

# %%
from enneper_sym import analysis, geometry, mesh, shell_run

angles = sheet.preferred_angle + np.linspace(-0.5, 0.5, 5)
pinhole = 0.4
m5 = mesh.disk(5, sheet.r_edge, CLAMP_RADIUS)
X5 = shell_run.silhouette_points(m5, geometry.surface(m5.r[None], m5.phi[None],
                                                      angles[:, None], sheet.c, sheet.R,
                                                      order=sheet.order))
smooth, _ = analysis.orientation_angle(angles, sheet.c, sheet.R, sheet.r_edge, pinhole,
                                       sheet.order)
polyhedral = analysis.surface_orientation(X5, mesh.capped(m5), pinhole, smooth[0])
print("orientation on the family, 5-ring shell minus camera model (rad):",
      np.abs(polyhedral - smooth).max())

# %%
flap = [c for c in cases if c.startswith("flap-")]
low = [c for c in cases if c.startswith("low-")]
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 3.5))
for label in flap:
    s = series[label]
    left.plot(s["t"], 1e3 * s["flapping_envelope_m"],
              label=f"{label}: {float(cases[label]['f_hz']):.1f} Hz")
left.set_xlabel("t (s)")
left.set_ylabel("|flapping| over 10 ms (mm)")
left.set_title("drive near the flapping mode (d = 5 cm)")
left.legend(fontsize=8)
for label in flap:
    s = series[label]
    ref = shell_study.pendulum(cases[label]["scene"], shell_study.CASES[label]()[3])
    right.plot(s["t"], s["theta"], label=f"shell, {label}")
    right.plot(ref["t"], ref["theta"], lw=0.8, label=f"pendulum, {label}")
right.set_xlabel("t (s)")
right.set_ylabel("Bonnet angle (rad)")
right.set_title("the same drives: Bonnet angle")
right.legend(fontsize=8)
fig.tight_layout()
fig.savefig("08-flapping-drive.png", dpi=120)
plt.show()
if low:  # the paper's 1-6 Hz at d = 4 cm, once their shell runs are in the table
    fig, ax = plt.subplots(figsize=(8, 3))
    for label in low:
        ax.plot(series[label]["t"], series[label]["theta"],
                label=f"{float(cases[label]['f_hz']):g} Hz, {cases[label]['rings']} rings")
    ax.set(xlabel="t (s)", ylabel="shell's Bonnet angle (rad)",
           title="1-6 Hz at d = 4 cm (shell)")
    ax.legend(fontsize=8)
    fig.savefig("08-small-d.png", dpi=120)
    plt.show()

# %% [markdown]
# **Near the flapping mode the shell contradicts the paper's picture.** Under the sheet's
# own Kelvin–Voigt damping (the viscosity that gives the Bonnet mode its t_relax ~ 1/6 s)
# the flapping mode is barely underdamped: t_relax = 4.6 ms at 55 Hz, a quality factor
# Q = pi f t_relax = 0.80 at 10 and 20 rings (0.49 at 5 rings, where the mode sits at
# 86 Hz), against 3.3 for the Bonnet mode (`shell_study.quality`; ledger
# `shell.flapping_quality`). The dissipation of a mode grows as tau omega^2, so a drive at
# its frequency gets no resonant gain: the flapping amplitude does not grow, it follows the
# drive (left: steady at 0.33 mm after ~50 ms at 5 rings). Nor does it induce spinning:
# the Bonnet angle stays bounded, no crossing over the top. What the shell does that the
# pendulum cannot is shown by the same run's Bonnet angle: it settles 0.44 rad off the
# preferred angle and stays there (the pendulum of the same drive stays within 0.09 rad),
# a rectified force of the fast, non-isometric response near the magnet (residual up to
# 7 mm), ledger `shell.flapping_drive_spinning`. At 10 rings, where the mode has converged
# (55.24 Hz), the drive at f_flap, f_flap/2, f_flap/3 and 2 f_flap (1 s each, `flap-*-10`)
# gives the same answer: bounded every time (|theta| <= 0.74 rad), flapping at most 1.4 mm
# (at f_flap/3), not growing, and the offset persists (0.39 rad late at f_flap). With our Y = 1 MPa
# estimate no drive in the paper's 1-6 Hz reaches the flapping mode or its 2:1 tongue
# (ledger `shell.flapping_frequency`), so the paper's flapping at "high frequencies" is not
# this sheet's linear resonance; a much softer modulus (~80 times) or a different
# mechanism would be needed, and the model does not tune either to match.
