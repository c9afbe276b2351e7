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
# # 4. Driving: the Mathieu tongue, the d-f phase diagram, spinning and phase locking
#
# A magnet glued on the sheet's edge, a rotor magnet at distance d turning at frequency f.
# Small angles give the forced Mathieu equation
# x'' + 2 eps mu x' + [1 + eps gamma cos(w tbar)] x = eps F cos(w tbar), w = f/f0, whose
# principal (2:1) tongue around f = 2 f0 is where the linear motion grows: the paper's
# spinning region. The coefficients, the tongues (multiple scales and Floquet), the scenes,
# the sweep and the analysis are the package's (`enneper_sym.drive`, `enneper_sym.floquet`,
# `enneper_sym.sweep`, `enneper_sym.analysis`); the notebook calls them and plots.

# %%
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from enneper_sym import analysis, drive, engine, floquet, scene, sweep

spinning_scene = scene.load("paper-spinning")
sheet = spinning_scene.sheet
print(f"f0 = {sheet.natural_frequency:.3f} Hz, eps mu = 1/(omega0 t_relax) = "
      f"{1 / sheet.quality:.4f}")
print("paper-spinning in Mathieu form:", {k: v for k, v in engine.mathieu(spinning_scene).items()
                                          if k in ("epsilon", "mu", "gamma", "w", "note")})

# %% [markdown]
# ## The 2:1 tongue: multiple scales against Floquet
#
# On the plane (w, eps gamma) at eps = 0.16: the Floquet indicator |tr M| - (1 + det M) of
# the monodromy over one drive period (> 0: unstable, shaded) against the first-order
# multiple-scales edges w = 2 + eps sigma_pm (dashed). Left a lightly damped sheet
# (eps mu = 0.02), right the aged sheet's damping (eps mu = 0.159, threshold
# eps gamma = 4 eps mu). They agree for a weak drive and part as eps gamma grows (the
# expansion is first order in eps). The paper's rotor is not weak (eps gamma ~ 6 for
# paper-spinning, see above): there the tongue is not isolated and only the simulations
# below speak.

# %%
eps = 0.16
w = np.linspace(1.4, 2.6, 97)
eps_gamma = np.linspace(0.0, 1.2, 49)
fig, axes = plt.subplots(1, 2, figsize=(12, 4.5), sharey=True)
for ax, eps_mu in zip(axes, (0.02, 1 / sheet.quality)):
    indicator = floquet.instability_map(w, eps_gamma, eps_mu, steps=512)
    ax.contourf(w, eps_gamma, indicator > 0, levels=[0.5, 1.5], colors=["C0"], alpha=0.35)
    ax.contour(w, eps_gamma, indicator, levels=[0.0], colors="C0")
    ms = np.array([[t.w_minus, t.w_plus] for t in
                   (drive.tongue_multiple_scales(drive.dimensionless(eps, eps_mu / eps, g / eps))
                    for g in eps_gamma)])
    ax.plot(ms[:, 0], eps_gamma, "k--", label="multiple scales")
    ax.plot(ms[:, 1], eps_gamma, "k--")
    # a few Floquet edges refined by root finding
    for g in (0.3, 0.6, 0.9, 1.2):
        edges = drive.tongue_floquet(drive.dimensionless(eps, eps_mu / eps, g / eps), steps=512)
        ax.plot([edges.w_minus, edges.w_plus], [g, g], "o", color="C3")
    ax.plot([], [], "o", color="C3", label="Floquet edges (brentq)")
    ax.plot([], [], color="C0", label="Floquet indicator = 0")
    ax.set(xlabel="w = f / f0", title=f"eps mu = {eps_mu:.3g}")
    ax.legend(fontsize=8, loc="upper left")
axes[0].set_ylabel("eps gamma")
fig.savefig("04-mathieu-tongue.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## The d-f phase diagram (Fig. 3b, coarse)
#
# The scene `paper-phase-diagram` swept on a coarse 7 x 6 grid with a 6 s run (transient
# 3 s), each point classified by `analysis.regime` (spinning: over the top at least twice
# after the transient). The shading is where the linearized motion is unstable (Floquet,
# `drive.instability_map_fd`). The paper says spinning is confined to the linear
# instability region; with the shipped magnets the drive is strong (eps gamma of order 1
# to 10, not the weak-drive limit), so the linearized motion is unstable over most of the
# plane and the boundary the simulations show (spinning for d <~ 5.5 cm, as the paper sees
# at d ~ 5-6 cm) is set by the nonlinear dynamics, not by the tongue.

# %%
keys, points, built = sweep.grid("paper-phase-diagram",
                                 ["effects.magnet.d=4 cm:7 cm:7", "effects.magnet.f=1 Hz:6 Hz:6"],
                                 ["time.duration=6.0"])
rows = sweep.run(keys, points, built, workers=1, progress=False)
d_key, f_key = keys
diagram_scene = built[0]
placement = engine.placement(diagram_scene)
fs, ds = np.linspace(0.5, 6.5, 61), np.linspace(0.035, 0.075, 41)
unstable = drive.instability_map_fd(fs, ds, placement, I=sheet.inertia, beta=sheet.damping,
                                    k=sheet.stiffness, steps=512)
fig, ax = plt.subplots(figsize=(6.5, 5))
ax.contourf(fs, 100 * ds, unstable > 0, levels=[0.5, 1.5], colors=["0.8"])
ax.contour(fs, 100 * ds, unstable, levels=[0.0], colors="0.5", linewidths=0.8)
for regime, style in (("spinning", dict(marker="o", color="C0")),
                      ("bounded", dict(marker="s", color="C2")),
                      ("failed", dict(marker="x", color="C3"))):
    sel = [r for r in rows if r["regime"] == regime]
    if sel:
        ax.scatter([r[f_key] for r in sel], [100 * r[d_key] for r in sel], label=regime,
                   s=50, **style)
ax.set(xlabel="f (Hz)", ylabel="d (cm)",
       title="simulated modes (grey: linear instability, Floquet)")
ax.legend(loc="upper right")
fig.savefig("04-phase-diagram.png", dpi=90, bbox_inches="tight")
print(sum(r["regime"] == "spinning" for r in rows), "of", len(rows), "points spin")

# %% [markdown]
# ## Orientation-angle traces (Fig. 3c)
#
# What the camera measured: the major axis of the top-view silhouette's second-moment
# ellipse (`analysis.orientation_angle`, pinhole camera 40 cm above the mount). The paper
# says the orientation angle is twice the Bonnet angle; the derivation finds the silhouette's
# axis turns at *half* the Bonnet angle (ledger row `observables.orientation_vs_bonnet`,
# `differs`), which the dashed curve shows. Spinning at f = 4 Hz, d = 5 cm; bounded oscillation at f = 1 Hz,
# d = 7 cm. The silhouette quadrature is evaluated every 10 ms.

# %%
fig, axes = plt.subplots(1, 2, figsize=(12, 4))
for ax, name in zip(axes, ("paper-spinning", "paper-bounded")):
    run = engine.simulate(scene.load(name, ["observables.orientation=false"]))
    s = run.scene
    every = 10  # samples of 1 ms
    t = run.t[::every]
    total = run.theta[::every] + s.sheet.preferred_angle  # the geometry takes the total angle
    angle, _ = analysis.orientation_angle(total, s.sheet.c, s.sheet.R, s.sheet.r_edge,
                                          s.observables["camera_height"])
    m = s.effects["magnet"]
    ax.plot(t, angle - angle[0], label="orientation angle")
    ax.plot(t, 0.5 * (run.theta[::every] - run.theta[0]), "--", lw=0.8,
            label="Bonnet angle / 2 (derived)")
    ax.set(xlabel="t (s)", ylabel="rad",
           title=f"{name}: f = {m['f']:g} Hz, d = {100 * m['d']:g} cm "
                 f"({analysis.regime(run.t, run.theta, s.time['transient'])})")
    ax.legend(fontsize=8)
fig.savefig("04-orientation-traces.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## Phase locking (Fig. 4)
#
# Spinning at d = 5 cm for several rotor frequencies: theta(t) against the paper's dashed
# lines theta(t) = 2 pi (f/2)(n/m) t, with n/m from `analysis.locking_ratio` (the mean
# angular velocity after the transient over pi f, as a fraction with small denominator)
# and, dotted, the paper's n/m = 1/2 (the direction of rotation taken from the run).

# %%
fig, ax = plt.subplots(figsize=(8, 5))
for i, f in enumerate((3.0, 4.0, 5.0, 6.0)):
    run = engine.simulate(scene.load("paper-spinning", [f"effects.magnet.f={f!r}",
                                                        "observables.orientation=false"]))
    transient = run.scene.time["transient"]
    ratio, frac = analysis.locking_ratio(run.t, run.theta, f, transient)
    color = f"C{i}"
    ax.plot(run.t, run.theta, color=color, label=f"f = {f:g} Hz: n/m = {frac} ({ratio:.3f})")
    keep = run.t >= transient
    t0, th0 = run.t[keep][0], run.theta[keep][0]
    line = lambda nm: th0 + 2 * np.pi * (f / 2) * nm * (run.t[keep] - t0)  # noqa: E731
    ax.plot(run.t[keep], line(float(frac)), "--", color=color, lw=1)
    ax.plot(run.t[keep], line(0.5 * np.sign(ratio)), ":", color="k", lw=0.8)
ax.axvline(run.scene.time["transient"], color="0.5", lw=0.6)
ax.set(xlabel="t (s)", ylabel="theta (rad)",
       title="spinning at d = 5 cm: dashed n/m fits, dotted n/m = 1/2")
ax.legend(fontsize=8)
fig.savefig("04-phase-locking.png", dpi=90, bbox_inches="tight")
