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
# # 7. Footage: render, track, fit, and back
#
# The experiment filmed the sheet from above, tracked the orientation of its silhouette
# (the second-moment ellipse of the binarized image) and fitted the free decay. This
# notebook closes that loop on synthetic footage: a trajectory of the model is **rendered**
# through the pinhole camera the orientation observable uses (`enneper_sym.camera`, at the
# scene's camera height), **tracked** by a standard image pipeline (Otsu threshold, largest
# component, `skimage.measure.regionprops`), and **fitted** (the Methods' peaks and a
# least-squares damped pendulum), and the sheet's aging and viscosity come back out.
#
# The same three steps from the shell:
#
# ```sh
# enneper-sym render paper-free-aged --out film            # film/footage.mp4, truth.csv
# enneper-sym track film/footage.mp4 --out trace.csv       # t, orientation, area, ...
# enneper-sym fit trace.csv --out fitted                   # fitted-scene.toml, summary.json
# enneper-sym run fitted/fitted-scene.toml                 # the fitted sheet, simulated
# ```
#
# Frames here are 320 pixels across (the commands' default is 512) and short, to keep the
# notebook light; the numbers at 512 pixels are in the closing table below.

# %%
import json
import math
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Image, Video, display

from enneper_sym import engine, fit, render, scene, track

FPS, PIXELS = 250.0, 320
VIEW = render.TopView(pixels=PIXELS, blur=1.0, noise=0.02, shading=True, seed=0)


def filmed(name, overrides=(), fps=FPS, start=0.0, rings=render.TOP_RINGS):
    """A scene simulated at the frame rate and its footage from ``start`` on."""
    sc = scene.load(name, [*overrides, f"time.output_step={1 / fps!r}",
                           "observables.orientation=false", "observables.energies=false"])
    run = engine.simulate(sc)
    keep = run.t >= start
    return sc, render.of_trajectory(sc.sheet, sc.name, run.t[keep], run.theta[keep],
                                    run.solution.y[1][keep], fps,
                                    sc.observables["camera_height"], rings)


# %% [markdown]
# ## Render
#
# `paper-free-aged`: the aged sheet (f0 = 6 Hz, t_relax = 1/6 s) released pi/2 from its
# preferred configuration, filmed at 250 frames per second by the overhead camera 40 cm
# above the mount: the silhouette shaded by |n . v| (a ring light at the lens), each pixel
# integrating the area it sees, a Gaussian blur of 1 pixel, 2 % sensor noise, 8 bits.

# %%
aged, film = filmed("paper-free-aged", ["time.duration=1.2"])
out = Path("07-film")
print(render.write(film, out, view=VIEW, progress=False))
display(Video(str(out / "footage.mp4"), embed=True, width=320,
              html_attributes="controls loop autoplay muted"))

# %% [markdown]
# ## Track
#
# Each frame: Otsu's threshold, the largest 8-connected component, its second-moment
# ellipse by `regionprops`. regionprops measures its angle from the image's row axis
# (down the image); the lab orientation, counter-clockwise from x with y up the image, is
# that angle + pi/2 (mod pi), unwrapped over time since the ellipse's axis is pi-periodic.
# Below: frames with the tracked major axis, and the tracked orientation against the camera
# model's (`analysis.orientation_angle`, a quadrature of the projected plate).

# %%
trace = track.track(out / "footage.mp4", progress=False)
track.write(trace, "07-trace.csv")
truth = film.truth
error = trace.orientation - truth["orientation"]
print(f"{trace.t.size} frames at {trace.fps:g} fps; tracked - model orientation: mean "
      f"{error.mean():.2e} rad, rms {error.std():.2e} rad")

import imageio.v3 as imageio  # noqa: E402

shown = (0, 20, 40, 80)
frames = [f for k, f in enumerate(imageio.imiter(out / "footage.mp4", plugin="FFMPEG"))
          if k in shown]
fig, axes = plt.subplots(1, 4, figsize=(12, 3.3))
for ax, k, frame in zip(axes, shown, frames):
    ax.imshow(frame, cmap="gray")
    col, row = trace.columns["centroid_column"][k], trace.columns["centroid_row"][k]
    a = trace.orientation[k]
    half = 0.4 * PIXELS
    ax.plot([col - half * math.cos(a), col + half * math.cos(a)],
            [row + half * math.sin(a), row - half * math.sin(a)], color="C3", lw=1.2)
    ax.set_title(f"t = {trace.t[k]:.3f} s, orientation {a:.3f} rad", fontsize=8)
    ax.set_axis_off()
fig.suptitle("top view with the tracked major axis")
fig.tight_layout()
fig.savefig("07-frames.png", dpi=90, bbox_inches="tight")

fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 5), sharex=True,
                                  gridspec_kw={"height_ratios": (3, 1)})
top.plot(truth["t"], truth["orientation"], color="C0", lw=1, label="camera model (quadrature)")
top.plot(trace.t, trace.orientation, ".", ms=2, color="C1", label="tracked (regionprops)")
top.set_ylabel("orientation (rad)")
top.legend()
bottom.plot(trace.t, error, lw=0.6, color="C1")
bottom.set(xlabel="t (s)", ylabel="tracked - model")
fig.tight_layout()
fig.savefig("07-tracking.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## Fit
#
# The orientation is converted to the Bonnet angle by inverting the camera model at the
# scene's height (the derived relation: the silhouette turns at theta/2). Then the Methods'
# procedure as printed (peaks of the small-angle oscillations, an exponential fit of their
# envelope, f_D = N / (T_last - T_first), f0 from the definition of f_D), a least-squares fit
# of the damped pendulum theta'' + (2/t_relax) theta' + (2 pi f0)^2 sin(theta - offset) = 0
# to the whole trace (parameters theta0, f0, t_relax, phase, offset; covariance errors), and
# the aging and viscosity of the scene's sheet whose derived f0 and t_relax these are
# (root finding on `Sheet`).

# %%
result = fit.fit("07-trace.csv", scene.load("paper-free-aged"))
summary = fit.summary(result, aged)
print(json.dumps({k: summary[k] for k in ("least_squares", "methods", "sheet")}, indent=1))
print(f"model: f0 = {aged.sheet.natural_frequency:.5f} Hz, t_relax = "
      f"{aged.sheet.relaxation_time:.5f} s, aging {aged.sheet.aging}, viscosity "
      f"{aged.sheet.viscosity} Pa s")
fit.plot(result, Path("07-fit.png"))
display(Image("07-fit.png"))

# %% [markdown]
# The least-squares fit uses every sample and the nonlinear pendulum (the release at pi/2 is
# not small), so it recovers f0 and t_relax to a fraction of a per mille; the Methods'
# estimate rests on a handful of small-angle peaks, each timed to a fraction of a frame:
# f0 to a few per cent, and t_relax too long by 5-30 % (the maximum of a noisy half-cycle is
# biased upwards, most for the last, smallest peaks, which flattens the envelope). Both are what the package reports; the fitted sheet is
# written as a scene (`fitted-scene.toml`) that `enneper-sym run` simulates.
#
# ## The round trip at three agings
#
# The same loop for the aged sheet at two more agings (t_relax does not depend on the aging;
# f0 grows as sqrt(delta)), 1 s at 256 pixels: relative errors of what comes back, with the
# film above for delta = 0.42.

# %%
def errors(sc, got):
    p = got.pendulum.values
    return (sc.sheet.aging, p["f0"] / sc.sheet.natural_frequency - 1,
            p["t_relax"] / sc.sheet.relaxation_time - 1, got.sheet.aging / sc.sheet.aging - 1)


rows = [errors(aged, result)]
for aging in (0.6, 0.9):
    sc, movie = filmed("paper-free-aged", ["time.duration=1", f"sheet.aging={aging}"],
                       rings=32)
    folder = Path(f"07-aging-{aging}")
    render.write(movie, folder, view=render.TopView(pixels=256), progress=False)
    track.write(track.track(folder / "footage.mp4", progress=False), folder / "trace.csv")
    rows.append(errors(sc, fit.fit(folder / "trace.csv", scene.load("paper-free-aged"))))
for row in rows:
    print(f"aging {row[0]}: f0 {row[1]:+.2e}, t_relax {row[2]:+.2e}, aging {row[3]:+.2e} "
          "(relative errors)")

fig, ax = plt.subplots(figsize=(6.5, 3.6))
x = np.arange(len(rows))
for i, name in enumerate(("f0", "t_relax", "aging")):
    ax.bar(x + (i - 1) * 0.25, [100 * r[i + 1] for r in rows], 0.25, label=name)
ax.axhspan(-1, 1, color="C2", alpha=0.08, label="1 %")
ax.set_xticks(x, [f"aging {r[0]}" for r in rows])
ax.set_ylabel("recovered / true - 1 (%)")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig("07-round-trip.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## Orientation against the Bonnet angle, from footage
#
# The paper writes that "the orientation angle measured in our experiments is twice the
# Bonnet angle"; the derivation (ledger row `observables.orientation_vs_bonnet`) finds the
# silhouette's axis turning at *half* the Bonnet angle. Here that is measured the way the
# experiment would: the driven `paper-spinning` run, filmed and tracked, its tracked
# orientation against the true Bonnet angle.

# %%
spin, spin_film = filmed("paper-spinning", ["time.duration=2", "time.transient=0"], start=1.6,
                         rings=24)
render.write(spin_film, Path("07-spin"), view=render.TopView(pixels=192), progress=False)
spin_trace = track.track(Path("07-spin") / "footage.mp4", progress=False)
bonnet = spin_film.truth["bonnet"]
slope, intercept = np.polyfit(bonnet, spin_trace.orientation, 1)
print(f"d(orientation)/d(Bonnet angle) from the footage: {slope:.5f} (derived 1/2, paper 2)")

fig, ax = plt.subplots(figsize=(6.5, 4))
ax.plot(bonnet, spin_trace.orientation, ".", ms=2, label="tracked")
ax.plot(bonnet, intercept + 0.5 * bonnet, color="C1", lw=1, label="slope 1/2 (derived)")
ax.plot(bonnet, intercept + 0.5 * bonnet[0] + 2 * (bonnet - bonnet[0]), "--", color="C3",
        lw=1, label="slope 2 (the paper's statement)")
ax.set(xlabel="true Bonnet angle (rad)", ylabel="tracked orientation (rad)",
       ylim=(spin_trace.orientation.min() - 1, spin_trace.orientation.max() + 1),
       title=f"paper-spinning filmed from 40 cm: slope {slope:.4f}")
ax.legend()
fig.tight_layout()
fig.savefig("07-spinning.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# The footage says it plainly: the silhouette turns at half the Bonnet angle, whatever the
# camera height (the height only sets how elongated the silhouette looks, its eccentricity;
# seen orthographically it is round and has no orientation). A measured orientation trace
# is therefore the Bonnet angle divided by two, which is what `enneper-sym fit` undoes.
#
# ## The plate in 3-D
#
# The perspective camera: the plate and the path of its edge point at phi = 0 (a few
# frames of the spinning run, as a GIF).

# %%
_, few = filmed("paper-spinning", ["time.duration=2", "time.transient=0"], fps=20.0,
                start=1.6, rings=render.PERSPECTIVE_RINGS)
render.write(few, Path("07-perspective"), camera_view="perspective", fmt="gif",
             view=render.TopView(pixels=320), progress=False)
display(Image(str(Path("07-perspective") / "footage.gif")))

# %% [markdown]
# ## At full size
#
# The commands' defaults (512 pixels, blur 1 pixel, 2 % noise, 250 fps, 2 s, MP4), measured
# with `enneper-sym render paper-free-aged --set sheet.aging=A`, `track`, `fit`
# (relative errors; standard errors of the fit in brackets):
#
# | aging | f0 | t_relax | aging | viscosity | Methods: peaks, f0 | Methods' t_relax |
# |---|---|---|---|---|---|---|
# | 0.42 | -6.0e-5 (1.2e-4) | +2.7e-4 (6.1e-4) | -1.2e-4 (2.4e-4) | -2.7e-4 | 4, +2.8e-2 | +5.3e-2 |
# | 0.6 | +2.4e-6 (8.9e-5) | +8.1e-4 (5.5e-4) | +4.8e-6 (1.8e-4) | -8.1e-4 | 5, -1.4e-2 | +3.2e-1 |
# | 0.9 | +6.6e-5 (7.8e-5) | +4.8e-4 (6.0e-4) | +1.3e-4 (1.6e-4) | -4.8e-4 | 6, +1.5e-2 | +1.2e-1 |
#
# and `paper-spinning` filmed for 4 s (1001 frames, 78 rad of Bonnet angle): tracked
# orientation against the true Bonnet angle, slope 0.500002.
