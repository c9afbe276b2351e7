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
# surface". Here the sheet is a discrete non-Euclidean shell (`derive/shell.py`: discrete
# fundamental forms, mid-edge normals, the ESK energy of the reduction on every face; the
# element gradients and Hessians are emitted by the same generator as every other kernel),
# on a hexagonal-ring mesh of the reference disk, clamped at the centre (3 mm: the screw on
# the post, our estimate). Newton's method finds the equilibrium from the preferred surface;
# `eigsh` in shift-invert mode the lowest modes of `K u = omega^2 M u`.
#
# The same from the command line: `enneper-sym modes paper-free-aged --mesh 40`.

# %%
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from enneper_sym import modes, plots
from enneper_sym.sheet import Sheet

sheet = Sheet()  # the paper-free-aged sheet: f0 = 6.00 Hz from the reduction
spectrum = modes.of_sheet(sheet, rings=20, count=12, clamp_radius=3e-3)
print(f"Newton: {spectrum.statics.iterations} steps, residual {spectrum.statics.residual:.1e} N")
print(f"reduced pendulum f0 = {sheet.natural_frequency:.4f} Hz")
for row in spectrum.table():
    print(f"{row['rank']:>3} {row['frequency_hz']:9.4f} Hz  {row['label']:<24} "
          f"m={row['harmonic']}  Bonnet overlap {row['bonnet_overlap']:.4f}  "
          f"axis turn {row['axis_rate']:+.4f}")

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
# flapping. The modes between them are the plate
# wobbling on its mount (tilt and twist: stiffness from the clamp alone) and bending modes.

# %%
bonnet, flapping = spectrum.find("Bonnet"), spectrum.find("flapping")
plots.mode_shape(spectrum, spectrum.modes.index(bonnet), "06-bonnet-mode.png")
plots.mode_shape(spectrum, spectrum.modes.index(flapping), "06-flapping-mode.png")
print(f"Bonnet {bonnet.frequency:.4f} Hz, flapping {flapping.frequency:.4f} Hz "
      f"({flapping.frequency / bonnet.frequency:.1f} x)")

# %% [markdown]
# ## Against the aging
#
# The Bonnet mode's frequency follows the reduced pendulum's sqrt(delta) law; at delta = 0
# (the non-Euclidean plate) only the clamp holds it (every member of the family is a
# rotation of the reference disk: ledger `shell.family_is_rotation`). The flapping mode is
# a bending mode: it hardly depends on delta.

# %%
agings = [0.0, 0.25, 0.5, 0.75, 1.0]
rows = modes.aging_scan(sheet, agings, rings=20, count=14)
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(agings, [r["bonnet_hz"] for r in rows], "o-", label="Bonnet mode (shell)")
ax.plot(agings, [r["reduced_f0_hz"] for r in rows], "k--", label="reduced pendulum f0")
ax.plot(agings, [r["flapping_hz"] for r in rows], "s-", label="flapping mode (shell)")
ax.set_xlabel("aging delta")
ax.set_ylabel("frequency (Hz)")
ax.set_yscale("log")
ax.legend()
fig.savefig("06-frequency-vs-aging.png", dpi=110, bbox_inches="tight")

# %% [markdown]
# ## Mesh convergence of the Bonnet frequency
#
# First order in the spacing (the boundary edges' mid-edge normal is the face normal); the
# limit lies about 1 % above the reduced f0: the clamp adds its own stiffness, the
# finite-thickness relaxation of the equilibrium removes some (see the closing note
# for the 80-ring table).

# %%
table = modes.convergence(sheet, [20, 40], count=6)
fig, ax = plt.subplots(figsize=(6, 4))
spacing = [1e3 * r["spacing_m"] for r in table]
ax.plot(spacing, [r["bonnet_hz"] for r in table], "o-", label="Bonnet mode (shell)")
ax.axhline(sheet.natural_frequency, color="k", ls="--", label="reduced pendulum f0")
ax.set_xlabel("mesh spacing (mm)")
ax.set_ylabel("frequency (Hz)")
ax.legend()
fig.savefig("06-mesh-convergence.png", dpi=110, bbox_inches="tight")
for r in table:
    print(r)
