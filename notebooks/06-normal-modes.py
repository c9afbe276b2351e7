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
# # 6. Normal modes of the Enneper plate as a discrete shell
#
# The paper leaves the flapping mode to "a normal-mode analysis of the Enneper minimal
# surface". Here the sheet is a discrete non-Euclidean shell (`derive/shell.py`): discrete
# fundamental forms with one director per edge (a massless angle, condensed out before the
# eigensolve), the ESK energy of the reduction on every face, element gradients and Hessians
# emitted by the same generator as every other kernel. The mesh is an annulus of the
# reference disk, graded towards the clamp: a ring lies on the clamp's circle (3 mm, the
# screw on the post: our estimate), where the vertices are held at the preferred surface and
# the edge directors at its normals, so the clamp holds position and slope. Newton's method
# finds the equilibrium from the preferred surface; `eigsh` in shift-invert mode the lowest
# modes of `K u = omega^2 M u`.
#
# Linearized about a flat plate the element is Morley's, and the classical plates converge
# to their Bessel-function frequencies at second order in the spacing
# (`tests/test_plate.py`: the clamped circular plate and the annular plate clamped inside,
# free outside, the sample's configuration).
#
# The same from the command line: `enneper-sym modes paper-free-aged --mesh 40`.

# %%
import csv
from pathlib import Path

import matplotlib.pyplot as plt
from IPython.display import Image, display
import numpy as np

from enneper_sym import modes, plots
from enneper_sym.sheet import Sheet

sheet = Sheet()  # the paper-free-aged sheet: f0 = 6.00 Hz from the reduction
spectrum = modes.of_sheet(sheet, rings=20, count=12, until="flapping")
print(f"{spectrum.shell.free.sum()} free dofs; Newton: {spectrum.statics.iterations} steps, "
      f"residual {spectrum.statics.residual:.1e}")
print(f"reduced pendulum f0 = {sheet.natural_frequency:.4f} Hz")
for row in spectrum.table():
    print(f"{row['rank']:>3} {row['frequency_hz']:9.4f} Hz  {row['label']:<24} "
          f"m={row['harmonic']}  Bonnet overlap {row['bonnet_overlap']:.4f}  "
          f"axis turn {row['axis_rate']:+.4f}  stretching {row['membrane_share']:.3f}")
print("warnings:", modes.warnings(spectrum) or "none")

# %% [markdown]
# ## The Bonnet mode and the flapping mode
#
# The Bonnet mode: its shape overlaps the Bonnet tangent field dX/dtheta of the geometry
# kernels (mass-weighted) to better than 0.99; its frequency is close to the reduced f0.
# The flapping mode: the lobes' own harmonic (m = 2) in the normal displacement, in phase
# with the lobes: the principal axes stay, the lobes grow and shrink (the Bonnet mode is the
# same harmonic in quadrature: the lobes turn). "Axis turn" measures it directly: the
# rotation of the discrete principal directions per unit of the mode scaled like dX/dtheta,
# -1/2 for the Bonnet motion (a member is the reference disk turned by theta/2), about 0 for
# flapping. "Stretching" is the share of the mode's stiffness in the membrane energy: about
# 0.1 % for the Bonnet mode (an isometry, up to the non-isometric relaxation near the
# clamp), 99 % for flapping: growing lobes at a fixed metric must stretch.

# %%
bonnet, flapping = spectrum.find("Bonnet"), spectrum.find("flapping")
print(f"Bonnet {bonnet.frequency:.4f} Hz, flapping {flapping.frequency:.4f} Hz "
      f"({flapping.frequency / bonnet.frequency:.1f} x)")
plots.mode_shape(spectrum, spectrum.modes.index(bonnet), "06-bonnet-mode.png")
display(Image("06-bonnet-mode.png"))  # the figure is made outside pyplot: show the saved one

# %%
plots.mode_shape(spectrum, spectrum.modes.index(flapping), "06-flapping-mode.png")
display(Image("06-flapping-mode.png"))

# %% [markdown]
# ## Is the zero mode the softest? It depends on the clamp
#
# The paper's abstract: "despite developing a preferred configuration, the zero mode remains
# the softest mode". In the shell the modes next above the Bonnet mode are the plate
# wobbling on its mount: tilting about an in-plane axis and twisting about the post. Only
# the clamp resists them, so their frequencies depend on its radius, which the paper does
# not give (3 mm is our estimate). The first-order shell of issue 8 (a clamp holding whole
# rings of vertices but not the slope, about half a spacing smaller than stated) had the
# tilts below the Bonnet mode at coarse meshes; held in position and slope at its radius,
# the 3 mm clamp puts the tilts above it: the paper's statement holds (ledger
# `shell.zero_mode_softest`). A clamp of 2 mm or less reverses the order (twist and tilts
# below the Bonnet mode), 2.5 mm keeps it; the Bonnet frequency itself moves much less (the
# clamp's part of its stiffness is a few per cent at 3 mm).

# %%
clamps = [1.5e-3, 2e-3, 2.5e-3, 3e-3, 4.5e-3, 6e-3]
rows = []
for radius in clamps:  # 10 rings: within about 2 % of the converged frequencies
    result = modes.of_sheet(sheet, 10, 6, clamp_radius=radius)
    rows.append({label: (result.find(label).frequency if result.find(label) else np.nan)
                 for label in ("Bonnet", "tilt about the mount", "twist about the mount")})
    print(f"clamp {1e3 * radius:4.1f} mm: " + ", ".join(
        f"{k} {v:.3f} Hz" for k, v in rows[-1].items()) + f"; lowest: {result.modes[0].label}")
fig, ax = plt.subplots(figsize=(6, 4))
for label, style in (("Bonnet", "o-"), ("tilt about the mount", "s-"),
                     ("twist about the mount", "^-")):
    ax.plot(1e3 * np.array(clamps), [r[label] for r in rows], style, label=label)
ax.axhline(sheet.natural_frequency, color="k", ls="--", label="reduced pendulum f0")
ax.set_xlabel("clamp radius on the reference disk (mm)")
ax.set_ylabel("frequency (Hz)")
ax.legend()
fig.savefig("06-clamp.png", dpi=110, bbox_inches="tight")

# %% [markdown]
# ## Flapping at ~55 Hz, the drive at 1-6 Hz
#
# The paper sees flapping "at high applied frequencies" of a drive that runs from 1 to
# 6 Hz. In the shell the flapping mode is nine times the Bonnet frequency. It is a membrane
# mode (99 % of its stiffness is stretching), so its frequency scales like
# sqrt(Y / rho) / r_edge: it hardly depends on the thickness or on the aging, while the Bonnet
# mode (a bending mode) goes like the thickness. Neither the direct resonance (55 Hz) nor the
# parametric 2:1 one (110 Hz) is within the drive's range; a 6 Hz drive reaches it only
# through its ninth harmonic. With our material estimates (Y = 1 MPa for Shore A 32,
# rho = 1.1 g/cm^3), the model's verdict is that the paper's flapping is not the linear
# resonance of this mode: it needs the nonlinear coupling the paper points to (flapping
# "can couple to the Bonnet isometry, inducing spinning"), whose time-domain test is the
# shell dynamics of issue 14, part 2; to bring the mode down to 6 Hz the modulus would have
# to be about 80 times smaller.

# %%
for thickness in (1.5e-3, 3e-3, 6e-3):
    result = modes.of_sheet(sheet.replace(thickness=thickness), 10, 12, until="flapping")
    b, f = result.find("Bonnet"), result.find("flapping")
    print(f"h = {1e3 * thickness:.1f} mm (10 rings): Bonnet {b.frequency:7.3f} Hz, "
          f"flapping {f.frequency:7.3f} Hz, stretching share of flapping {f.membrane_share:.3f}")

# %% [markdown]
# ## Against the aging
#
# The Bonnet mode's frequency follows the reduced pendulum's sqrt(delta) law; at delta = 0
# (the non-Euclidean plate) only the clamp holds it (every member of the family is a
# rotation of the reference disk: ledger `shell.family_is_rotation`). The flapping mode is
# a membrane mode: it hardly depends on delta. (10 rings: the Bonnet frequency within about
# 1.5 % of the converged one.)

# %%
agings = [0.0, 0.25, 0.5, 0.75, 1.0]
aged = modes.aging_scan(sheet, agings, rings=10, count=12)
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(agings, [r["bonnet_hz"] for r in aged], "o-", label="Bonnet mode (shell)")
ax.plot(agings, [r["reduced_f0_hz"] for r in aged], "k--", label="reduced pendulum f0")
ax.plot(agings, [r["flapping_hz"] for r in aged], "s-", label="flapping mode (shell)")
ax.set_xlabel("aging delta")
ax.set_ylabel("frequency (Hz)")
ax.set_yscale("log")
ax.legend()
fig.savefig("06-frequency-vs-aging.png", dpi=110, bbox_inches="tight")

# %% [markdown]
# ## Mesh refinement: second order
#
# `rings` sets the spacing r_edge / rings away from the clamp; the graded rings near it
# refine with it, self-similarly at multiples of 5. The large meshes take minutes: the table
# below is read from `benchmarks/shell-refinement.csv`, written by
# `modes.convergence(Sheet(), [20, 40, 80])` (set `RECOMPUTE = True` to redo it here; without
# the file, 10, 20 and 40 rings are computed). The observed order of each mode from three
# meshes, and its Richardson extrapolation (order 2, the two finest meshes), against the
# reduced f0: the Bonnet mode's limit lies about 1 % above it (the clamp adds its own
# stiffness, the non-isometric relaxation the reduction leaves out removes some).

# %%
RECOMPUTE = False
stored = Path(modes.__file__).resolve().parents[1] / "benchmarks" / "shell-refinement.csv"
if stored.exists() and not RECOMPUTE:
    with open(stored) as handle:
        table = [{k: (float(v) if v not in ("", "None") else None) for k, v in row.items()}
                 for row in csv.DictReader(handle)]
    print(f"from {stored.name}")
else:
    table = modes.convergence(sheet, [10, 20, 40])
print(f"{'rings':>5} {'dofs':>7}  " + "  ".join(f"{label[:12]:>12}" for label in modes.LISTED))
for row in table:
    print(f"{row['rings']:>5.0f} {row['dofs']:>7.0f}  "
          + "  ".join(f"{row[label]:>12.5f}" for label in modes.LISTED))
for label in modes.LISTED:
    f = [row[label] for row in table]
    limit = modes.richardson(f[-2], f[-1], 2.0, 2.0)
    print(f"{label:<24} order {modes.observed_order(*f[-3:]):.2f}, extrapolated {limit:.4f} Hz"
          + (f" ({100 * (limit / sheet.natural_frequency - 1):+.2f} % against f0)"
             if label == "Bonnet" else ""))
fig, ax = plt.subplots(figsize=(6, 4))
spacing = np.array([1e3 * row["spacing_m"] for row in table])
for label in modes.LISTED:
    f = np.array([row[label] for row in table])
    ax.loglog(spacing[:-1], np.abs(f[:-1] - f[-1]) / f[-1], "o-", label=label)
ax.loglog(spacing[:2], 0.5 * (spacing[:2] / spacing[0]) ** 2 * 1e-2, "k:", label="slope 2")
ax.set_xlabel("mesh spacing (mm)")
ax.set_ylabel("|f - f(finest)| / f(finest)")
ax.legend(fontsize=8)
fig.savefig("06-mesh-convergence.png", dpi=110, bbox_inches="tight")
