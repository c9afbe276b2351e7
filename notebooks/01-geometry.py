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
# # 1. Geometry: the Enneper associate family and the constrained Bonnet motion
#
# Everything below is evaluated by the Numba kernels generated from `derive/geometry.py`
# (through `enneper_sym.geometry`); this notebook only calls them and plots.
#
# * the associate family X(theta) = cos(theta) X_0 + sin(theta) X_C and the paper's
#   constrained motion R_z(theta) X(theta) (the mount keeps its radial tangent);
# * the path of an edge point: an ellipse for the bare family, a figure eight for the
#   constrained motion (Figs. 1c, 2c);
# * the principal directions rotate while the material does not;
# * the areal shrinking Omega(r) and its six-step approximation (Fig. 5a);
# * maps of H and K.
#
# `theta` here is the *total* Bonnet angle (the paper's theta + theta_bar).

# %%
import matplotlib.pyplot as plt
import numpy as np

from enneper_sym import fabrication, geometry
from enneper_sym.derive import geometry as derivation
from enneper_sym.sheet import Sheet

sheet = Sheet()  # the paper's aged PVS sheet: c = 0.7, R = 12 cm, plate radius 6 cm
c, R, r_edge = sheet.c, sheet.R, sheet.r_edge
print(f"c = {c}, R = {R} m, r_edge = {r_edge} m")

# %% [markdown]
# ## The derivation: Weierstrass data to the family
#
# The derivation record holds the SymPy expressions the kernels are generated from
# (about 5 s to derive).

# %%
record = derivation.derive(1)
for name in ("surface_bare", "rigid_rotation", "metric", "gaussian_curvature",
             "mean_curvature"):
    print(f"{name}:\n  {record.expressions[name]}\n")

# %% [markdown]
# ## The associate family under the constrained motion

# %%
r, phi = np.meshgrid(np.linspace(0, r_edge, 21), np.linspace(0, 2 * np.pi, 61), indexing="ij")
angles = [0, 0.25, 0.5, 0.75, 1.0]
cycle = np.linspace(0, 2 * np.pi, 361)
edge = geometry.surface(r_edge, 0.0, cycle, c, R)
fig = plt.figure(figsize=(3 * len(angles), 3.2))
for i, a in enumerate(angles):
    ax = fig.add_subplot(1, len(angles), i + 1, projection="3d")
    X = 100 * geometry.surface(r, phi, a * np.pi, c, R)
    ax.plot_surface(X[..., 0], X[..., 1], X[..., 2], cmap="viridis", linewidth=0, alpha=0.85)
    ax.plot(*(100 * edge.T), color="red", lw=1)
    ax.scatter(*(100 * geometry.surface(r_edge, 0.0, a * np.pi, c, R)), color="red", s=15)
    ax.set_title(f"theta = {a:g} pi")
    ax.set_box_aspect((1, 1, 0.5))
    ax.set_axis_off()
fig.suptitle("constrained Bonnet motion (red: the path of the edge point phi = 0)")
fig.savefig("01-associate-family.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## The edge point: ellipse (bare family) against figure eight (constrained)
#
# The bare family moves every material point on an ellipse (X is linear in cos, sin of
# theta); removing the rigid rotation that turns the mount's tangent (R_z(theta)) turns it
# into a figure eight, as the paper's tracked points show (Fig. 2c).

# %%
fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
for phi0, color in ((0.0, "C0"), (np.pi / 4, "C1"), (np.pi / 2, "C2")):
    bare = 100 * geometry.surface(r_edge, phi0, cycle, c, R, rigid=False)
    rigid = 100 * geometry.surface(r_edge, phi0, cycle, c, R, rigid=True)
    label = f"phi = {np.degrees(phi0):.0f} deg"
    axes[0].plot(bare[:, 0], bare[:, 1], color=color, ls=":", label=label + " bare")
    axes[0].plot(rigid[:, 0], rigid[:, 1], color=color, label=label + " constrained")
    axes[1].plot(bare[:, 0], bare[:, 2], color=color, ls=":")
    axes[1].plot(rigid[:, 0], rigid[:, 2], color=color)
axes[0].set(xlabel="x (cm)", ylabel="y (cm)", title="top view", aspect="equal")
axes[1].set(xlabel="x (cm)", ylabel="z (cm)", title="side view", aspect="equal")
axes[0].legend(fontsize=7)
fig.suptitle("edge points over a full Bonnet cycle: dotted bare family, solid constrained")
fig.savefig("01-edge-paths.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## Principal directions rotate, the material does not
#
# Left: the maximum principal direction on the reference disk (a material frame) at three
# Bonnet angles: the whole direction field turns. Right: over a Bonnet cycle the principal
# direction at a material point turns by half a turn, while the material point itself (its
# polar angle in the lab's top view) only wobbles.

# %%
rq, pq = np.meshgrid(np.linspace(0.15, 1, 5) * r_edge, np.linspace(0, 2 * np.pi, 16,
                                                                    endpoint=False),
                     indexing="ij")
fig, axes = plt.subplots(1, 4, figsize=(16, 4))
for ax, a, color in zip(axes[:3], (0.0, 0.25, 0.5), ("C0", "C1", "C2")):
    ang = geometry.principal_direction_angle(rq, pq, a * np.pi, c, R)
    # the angle is measured from the disk's phi = 0 axis
    x, y = 100 * rq * np.cos(pq), 100 * rq * np.sin(pq)
    ax.quiver(x, y, np.cos(ang), np.sin(ang), color=color, headwidth=0, headlength=0,
              headaxislength=0, pivot="middle", scale=25)
    ax.set(title=f"theta = {a:g} pi", aspect="equal", xlabel="x on the disk (cm)")
theta = np.linspace(0, 2 * np.pi, 181)
direction = np.unwrap(2 * geometry.principal_direction_angle(0.5 * r_edge, 0.0, theta, c, R)) / 2
point = geometry.surface(0.5 * r_edge, 0.0, theta, c, R)
axes[3].plot(theta / np.pi, np.degrees(direction - direction[0]), label="principal direction")
axes[3].plot(theta / np.pi, np.degrees(np.unwrap(np.arctan2(point[:, 1], point[:, 0]))),
             label="material point's azimuth (lab)")
axes[3].set(xlabel="theta / pi", ylabel="deg", title="at r = r_edge/2, phi = 0")
axes[3].legend(fontsize=8)
fig.savefig("01-principal-directions.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## The areal shrinking and its six annuli (Fig. 5a)
#
# Omega(r) = sqrt(det g)/r from the metric kernel; the annulus radii follow the Methods:
# six equal steps in Omega, each annulus' value the midpoint of the smooth Omega's range
# over it (`enneper_sym.fabrication.annuli`, which states the reading of the Methods).

# %%
steps = fabrication.annuli(c, R, r_edge, 6)
rs = np.linspace(0, r_edge, 400)
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(rs / R, fabrication.areal_shrinking(rs, c, R), label="Omega(r) = sqrt(det g)/r")
ax.step(rs / R, steps(rs), where="post", label="6 steps")
ax.plot(steps.crossings / R, steps.levels, "k.", label="smooth meets step")
ax.set(xlabel="r / R", ylabel="Omega", title=f"c = {c}, R = {100 * R:g} cm")
ax.legend()
fig.savefig("01-areal-shrinking.png", dpi=90, bbox_inches="tight")
for k in range(6):
    print(f"annulus {k + 1}: {100 * steps.radii[k]:.3f} - {100 * steps.radii[k + 1]:.3f} cm,"
          f" Omega = {steps.levels[k]:.4f}")

# %% [markdown]
# ## H and K
#
# The mean curvature vanishes for every member of the family: the derivation proves H = 0
# (ledger `geometry.H_zero`) and the emitted kernel returns exactly 0.0, so there is nothing
# to map (printed below). The Gaussian curvature is negative and axisymmetric; left its map,
# right the kernel along a radius against the closed form K = -4 / (c^2 R^2 (1 + r^2/R^2)^4).

# %%
rg, pg = np.meshgrid(np.linspace(0, r_edge, 60), np.linspace(0, 2 * np.pi, 121), indexing="ij")
curv = geometry.curvatures(rg, pg, 0.0, c, R)
H, K = curv[..., 0], curv[..., 1]
Xg = 100 * geometry.surface(rg, pg, 0.0, c, R)
fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
m = axes[0].pcolormesh(Xg[..., 0], Xg[..., 1], K, shading="gouraud", cmap="viridis")
fig.colorbar(m, ax=axes[0], label="K (1/m^2)")
axes[0].set(title="Gaussian curvature K", aspect="equal", xlabel="x (cm)", ylabel="y (cm)")
radius = rg[:, 0]
axes[1].plot(100 * radius, K[:, 0], lw=3, alpha=0.5, label="kernel")
axes[1].plot(100 * radius, -4 / (c**2 * R**2 * (1 + radius**2 / R**2) ** 4), "k--",
             label="-4 / (c^2 R^2 (1 + r^2/R^2)^4)")
axes[1].set(xlabel="r on the reference disk (cm)", ylabel="K (1/m^2)", title="K along a radius")
axes[1].legend()
fig.savefig("01-curvature-maps.png", dpi=90, bbox_inches="tight")
print(f"max |H| = {np.max(np.abs(H)):.2e} 1/m, K in [{K.min():.1f}, {K.max():.1f}] 1/m^2")
