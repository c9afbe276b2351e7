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
# # 5. What accuracy costs in time
#
# Measurements from `enneper_sym.bench` (the same code `enneper-sym bench` runs; the full
# run and its figures are in `BENCHMARKS.md`), here in small versions:
#
# * the work-precision set of every integrator on the free scene: error against an
#   independent high-order reference, over the dense output and at the final time, against
#   wall time (minimum over repeats, compile excluded);
# * the model hierarchy: the linear closed form, the forced Mathieu equation and the full
#   nonlinear pendulum, each one's error against the full model over a range of amplitudes;
# * the generated Numba kernels against `sympy.lambdify(..., "numpy", cse=True)` of the
#   same derived expressions, on the same points: time and largest relative difference;
# * the run-time cost of each effect of the equation of motion (the same fixed-step RK4
#   loop with effects added one by one).
#
# Timings here are small runs on a shared machine: read them as orders of magnitude.

# %%
import matplotlib.pyplot as plt
import numpy as np

from pathlib import Path

from IPython.display import Image, display

from enneper_sym.bench import effects, hierarchy, kernels, report, workprecision

# %% [markdown]
# ## Work-precision: every integrator on the free scene (0.5 s, tolerances 1e-3..1e-12)
#
# Adaptive methods at tolerances, fixed-step ones at step sizes; the symplectic ones refuse
# damping and are measured on the undamped variant. Failed or refused solvers are listed in
# the figure's title, not hidden. Each time is the minimum of 5 repeats: a single timing on
# a shared machine carries noise of tens of percent, which makes the curves zig-zag.

# %%
wp_rows, refs = workprecision.run(quick=True, repeats=5,
                                  selected=["paper-free-aged", "paper-free-aged-undamped"],
                                  log=print)
for name in report.plot_workprecision(wp_rows, Path(".")):
    Path(name).rename(f"05-{name}")
    display(Image(f"05-{name}"))
print(sorted({(r["solver"], r["status"]) for r in wp_rows}))

# %% [markdown]
# ## The model hierarchy against the full pendulum
#
# The linear closed form is exact only as the amplitude goes to zero; the forced Mathieu
# equation keeps the drive's parametric term but linearizes the restoring force.

# %%
h_rows = hierarchy.run(quick=True, repeats=3)
Path(report.plot_hierarchy(h_rows, Path("."))).rename("05-hierarchy.png")
display(Image("05-hierarchy.png"))
for r in h_rows:
    print(f"{r['model']:<22} {r['parameter']:<14} rel. error {r['err_rel']:.2e}")

# %% [markdown]
# ## Generated kernels against lambdify (10^5 points, best of 3)

# %%
rows = kernels.compare(points=10**5, repeats=3)
print(f"{'kernel':<26}{'first call s':>13}{'numba s':>10}{'lambdify s':>12}{'ratio':>8}"
      f"{'max rel diff':>14}")
for r in rows:
    print(f"{r['kernel']:<26}{r['first_s']:>13.3f}{r['numba_s']:>10.4f}{r['lambdify_s']:>12.4f}"
          f"{r['ratio']:>7.1f}x{r['rel_diff']:>14.2e}")

names = [r["kernel"] for r in rows]
x = np.arange(len(rows))
fig, axes = plt.subplots(1, 2, figsize=(12, 4))
axes[0].bar(x - 0.2, [1e9 * r["numba_s"] / 10**5 for r in rows], 0.4, label="generated Numba")
axes[0].bar(x + 0.2, [1e9 * r["lambdify_s"] / 10**5 for r in rows], 0.4,
            label="sympy.lambdify numpy")
axes[0].set_yscale("log")
axes[0].set_xticks(x, names, rotation=20, fontsize=8)
axes[0].set(ylabel="ns per point", title="time per point")
axes[0].legend()
axes[1].bar(x, [max(r["rel_diff"], 1e-17) for r in rows], color="C2")
axes[1].set_yscale("log")
axes[1].axhline(np.finfo(float).eps, color="k", ls=":", lw=0.8, label="double epsilon")
axes[1].set_xticks(x, names, rotation=20, fontsize=8)
axes[1].set(ylabel="max |diff| / max |value|", title="agreement")
axes[1].legend()
fig.savefig("05-kernels.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## The cost of each effect (RK4, 10^5 steps, best of 3)
#
# An effect the scene does not call for is not compiled in, so it costs nothing; one that
# is called for costs its right-hand side evaluations.

# %%
effect_rows = effects.compare(steps=100_000, repeats=3)
for label, first, best, per_step, per_rhs in effect_rows:
    print(f"{label:40s} first {first:7.3f} s, best {best:.4f} s, {per_step:7.1f} ns/step, "
          f"{per_rhs:6.1f} ns/rhs")
fig, ax = plt.subplots(figsize=(7, 4))
ax.barh([r[0] for r in effect_rows], [r[4] for r in effect_rows], color="C1")
ax.set(xlabel="ns per right-hand-side evaluation", title="cost of the effects compiled in")
fig.savefig("05-effects.png", dpi=90, bbox_inches="tight")
