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
import matplotlib.pyplot as plt
import numpy as np

from enneper_sym import drive, engine, floquet, locking, scene, sweep

spinning_scene = scene.load("paper-spinning")
sheet = spinning_scene.sheet
print(f"f0 = {sheet.natural_frequency:.3f} Hz, eps mu = 1/(omega0 t_relax) = "
      f"{1 / sheet.quality:.4f}")
for name in ("paper-spinning", "paper-bounded"):
    form = engine.mathieu(scene.load(name))
    print(f"{name}: eps mu = {form['eps_mu']:.3f}, eps gamma = {form['eps_gamma']:.3f}, "
          f"w = f/f0 = {form['w']:.3f}")
    print(f"  principal 2:1 tongue (Floquet): {form['floquet_tongue_hz'][0]:.2f} - "
          f"{form['floquet_tongue_hz'][1]:.2f} Hz; the drive's f lies in the "
          f"{form['drive_region'] or 'no'} region")
    for region in form["instability_regions"]:
        print(f"  {region['label']:>4} region: {region['hz'][0]:.2f} - {region['hz'][1]:.2f} Hz")
    for note in form["notes"]:
        print(f"  note: {note}")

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
    ax.legend(fontsize=8, loc="lower right")
axes[0].set_ylabel("eps gamma (drive strength, dimensionless)")
fig.savefig("04-mathieu-tongue.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## The d-f phase diagram (Fig. 3b, coarse)
#
# The scene `paper-phase-diagram` swept on a coarse 7 x 6 grid with a 6 s run (transient
# 3 s), each point classified by the sweep engine (spinning: over the top at least twice
# after the transient), on top of the linear instability regions of the same Mathieu
# coefficients (damped Floquet, `floquet.instability_regions`): each region is drawn
# between its refined edges, labelled by the resonance it is born from (2:n at w = 2/n)
# and shaded by order. The paper says spinning is confined to the principal 2:1 tongue
# around f = 2 f0. With the shipped magnets the drive is strong (eps gamma from about 1 at
# d = 7 cm to 30 at 3.5 cm): the principal tongue lies above 7.6 Hz (right of the dotted
# line, outside the paper's 1-6 Hz), and the paper's plane is tiled by higher-order regions
# separated by thin stable bands (white). The boundary the simulations show (spinning up to
# d ~ 5.5-6 cm, as the paper sees at d ~ 5-6 cm) is set by the nonlinear dynamics: points
# inside unstable regions oscillate boundedly as well (ledger rows `figures.boundary`,
# `figures.spinning_in_tongue`).

# %%
from dataclasses import replace

plan = sweep.plan("paper-phase-diagram",
                  ["effects.magnet.d=4 cm:7 cm:7", "effects.magnet.f=1 Hz:6 Hz:6"],
                  ["time.duration=6.0"])
rows = sweep.run(plan, progress=False).rows()
d_key, f_key = plan.keys
diagram_scene = scene.load("paper-phase-diagram", ["time.duration=6.0"])
placement = engine.placement(diagram_scene)
orders = range(1, 11)
ds = np.linspace(0.035, 0.075, 17)
edges = np.full((len(orders), ds.size, 2), np.nan)  # Hz
for j, d in enumerate(ds):
    coef = drive.coefficients(replace(placement, d=float(d)), I=sheet.inertia,
                              beta=sheet.damping, k=sheet.stiffness)
    for region in floquet.instability_regions(coef.eps_mu, coef.eps_gamma, orders, scan=41,
                                              steps=512):
        edges[region.order - 1, j] = region.w_minus * coef.f0, region.w_plus * coef.f0
fig, ax = plt.subplots(figsize=(8.5, 5))
shades = ["0.62", "0.8"]  # alternate by order, so that neighbouring regions stay apart
x_max = 9.5
for k, order in enumerate(orders):
    lo, hi = edges[k, :, 0], edges[k, :, 1]
    present = np.isfinite(lo)
    if not present.any():
        continue
    ax.fill_betweenx(100 * ds, lo, hi, where=present, color=shades[k % 2], lw=0)
    if order <= 5:  # the higher orders crowd towards f -> 0
        j = int(np.flatnonzero(present)[-1])  # where it reaches the largest d
        x = 0.5 * (lo[j] + min(hi[j], x_max))
        ax.text(x, 100 * ds[j] + 0.05, floquet.resonance_label(order),
                ha="center", va="bottom", fontsize=8)
ax.axvline(np.nanmin(edges[0, :, 0]), color="k", ls=":", lw=0.8)
for regime, style in (("spinning", dict(marker="o", color="C0")),
                      ("bounded", dict(marker="s", color="C2")),
                      ("failed", dict(marker="x", color="C3"))):
    sel = [r for r in rows if r["regime"] == regime]
    if sel:
        ax.scatter([r[f_key] for r in sel], [100 * r[d_key] for r in sel], label=regime,
                   s=50, edgecolor="k", linewidth=0.5, zorder=3, **style)
ax.fill_between([], [], color=shades[0], label="linearly unstable (Floquet), by order 2:n")
ax.plot([], [], "k:", lw=0.8, label="lowest edge of the principal 2:1 tongue")
ax.set(xlim=(0.5, x_max), ylim=(100 * ds[0], 100 * ds[-1] + 0.3), xlabel="rotor frequency f (Hz)",
       ylabel="rotor distance d (cm)", title="simulated modes on the linear instability regions")
ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1.0), fontsize=8)
fig.savefig("04-phase-diagram.png", dpi=90, bbox_inches="tight")
print(sum(r["regime"] == "spinning" for r in rows), "of", len(rows), "points spin")

# %% [markdown]
# ## Orientation-angle traces (Fig. 3c)
#
# What the camera measured: the major axis of the top-view silhouette's second-moment
# ellipse (`analysis.orientation_angle`, pinhole camera 40 cm above the mount). The paper
# says the orientation angle is twice the Bonnet angle; the derivation finds the silhouette's
# axis turns at *half* the Bonnet angle (ledger row `observables.orientation_vs_bonnet`,
# `differs`), which the dashed curve shows. Spinning at f = 4 Hz, d = 5 cm; bounded
# oscillation at f = 1 Hz, d = 7 cm. The observable is the scenes' own (every 1 ms sample;
# it is a function of the Bonnet angle alone, so the output grid does not change it).

# %%
fig, axes = plt.subplots(1, 2, figsize=(12, 4))
for ax, name in zip(axes, ("paper-spinning", "paper-bounded")):
    run = engine.simulate(scene.load(name))
    s, angle = run.scene, run.observables["orientation"]
    m = s.effects["magnet"]
    ax.plot(run.t, angle - angle[0], label="orientation angle")
    ax.plot(run.t, 0.5 * (run.theta - run.theta[0]), "--", lw=0.8,
            label="Bonnet angle / 2 (derived)")
    ax.set(xlabel="t (s)", ylabel="change since t = 0 (rad)",
           title=f"{name}: f = {m['f']:g} Hz, d = {100 * m['d']:g} cm "
                 f"({run.summary()['regime']})")
    ax.legend(fontsize=8)
fig.savefig("04-orientation-traces.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## Phase locking (Fig. 4)
#
# Spinning at d = 5 cm for several rotor frequencies: theta(t) against the paper's dashed
# lines theta(t) = 2 pi (f/2)(n/m) t, with n/m from `analysis.locking_ratio` (the mean
# angular velocity after the transient over pi f, as a fraction with small denominator)
# and, dotted, the paper's n/m = 1/2 (the direction of rotation taken from the run).
#
# A long driven run near the spinning boundary can be chaotic, and then its n/m says more
# about roundoff than about the parameters. So each frequency runs at the four tight
# references of `enneper_sym.locking` (rtol 1e-11 and 1e-12, and starts 1e-10 rad either
# side of the preferred configuration): a frequency whose references disagree on n/m is
# chaotic. The plot shows the rtol 1e-11 reference.
#
# In the model no frequency locks at n/m = 1/2: 3 Hz locks at 1 and 5 Hz at 7/8, the same at
# every reference; 4 Hz (the paper's own Fig. 3c case) and 6 Hz are chaotic, their four
# references spread over a range of n/m. Which angle does the paper's Fig. 4 plot? The
# experiment measures the silhouette's orientation angle, and the paper converts with "the
# orientation angle is twice the Bonnet angle"; the derivation finds the reverse,
# psi = theta/2 (ledger `observables.orientation_vs_bonnet`). The second column reads n/m off
# the camera's orientation angle of the same runs: every ratio halves, so n/m ~ 1/2 appears
# at 3 Hz instead (3/7 at 5 Hz); a Bonnet angle obtained from it with the paper's factor 2
# would quarter them. In no reading is n/m ~ 1/2 across 3-6 Hz (ledger rows
# `figures.locking.bonnet`, `figures.locking.orientation`).

# %%
fig, ax = plt.subplots(figsize=(8, 5))
table = []
for i, f in enumerate((3.0, 4.0, 5.0, 6.0)):
    found = locking.of_scene("paper-spinning", [f"effects.magnet.f={f!r}"])
    table.append((f, found))
    run = engine.simulate(scene.load("paper-spinning", [
        f"effects.magnet.f={f!r}", *locking.reference_settings()["reference"]]))
    transient = run.scene.time["transient"]
    color = f"C{i}"
    what = "chaotic" if found.chaotic else f"n/m = {found.fraction} ({found.ratio:.4f})"
    ax.plot(run.t, run.theta, color=color, label=f"f = {f:g} Hz: {what}")
    keep = run.t >= transient
    t0, th0 = run.t[keep][0], run.theta[keep][0]
    sign = np.sign(run.theta[-1] - th0)
    line = lambda nm: th0 + 2 * np.pi * (f / 2) * nm * (run.t[keep] - t0)  # noqa: E731
    if not found.chaotic:
        ax.plot(run.t[keep], line(sign * float(found.fraction)), "--", color=color, lw=1)
    ax.plot(run.t[keep], line(0.5 * sign), ":", color="k", lw=0.8)
ax.axvline(run.scene.time["transient"], color="0.5", lw=0.6)
ax.set(xlabel="t (s)", ylabel="Bonnet angle theta (rad)",
       title="spinning at d = 5 cm: dashed n/m fits, dotted n/m = 1/2")
ax.legend(fontsize=8)
fig.savefig("04-phase-locking.png", dpi=90, bbox_inches="tight")
print(f"{'f (Hz)':>7} {'|n/m| of theta':>16} {'|n/m| of the orientation angle':>32}  "
      "|n/m| of theta at the four references")
for f, found in table:
    spread = ", ".join(f"{r:.4f}" for r in found.ratios)
    if found.chaotic:
        print(f"{f:>7g} {'chaotic':>16} {'chaotic':>32}  {spread}")
    else:
        print(f"{f:>7g} {str(found.fraction):>7} ({found.ratio:.4f}) "
              f"{str(found.orientation_fraction):>22} ({found.orientation_ratio:.4f})  {spread}")
