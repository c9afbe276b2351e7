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
# # 3. Free dynamics and aging
#
# The sheet released pi/2 from its preferred configuration (Methods: free dynamics) obeys
# the damped pendulum I theta'' + 2 beta theta' + k sin theta = 0 with, under aging delta,
# k -> delta k and I -> I + I_delta delta^2 while beta does not renormalize. So f0 -> 0 as
# delta -> 0 with t_relax finite: fresh sheets creep back (overdamped), aged ones
# oscillate (underdamped). Scenes, the engine and the fit are the package's
# (`enneper_sym.scene`, `enneper_sym.engine`, `enneper_sym.analysis`).

# %%
import matplotlib.pyplot as plt
import numpy as np

from enneper_sym import analysis, engine, scene
from enneper_sym.sheet import Sheet

aged = Sheet()
print(f"aged sheet: delta = {aged.aging}, f0 = {aged.natural_frequency:.3f} Hz, "
      f"t_relax = {aged.relaxation_time:.4f} s, omega0 t_relax = {aged.quality:.2f}, "
      f"delta_c = {aged.critical_aging:.4g}")

# %% [markdown]
# ## theta(t) for growing aging
#
# The scene `paper-free-aged` with the aging overridden (`--set sheet.aging=...`); only the
# Bonnet angle is recorded (the orientation and energy observables are switched off).

# %%
delta_c = aged.critical_aging
agings = [0.2 * delta_c, 0.5 * delta_c, delta_c, 3 * delta_c, 0.05, 0.42]
runs = {}
for delta in agings:
    runs[delta] = engine.simulate(scene.load("paper-free-aged", [
        f"sheet.aging={delta!r}", "time.duration=3.0", "observables.orientation=false",
        "observables.energies=false"]))
fig, ax = plt.subplots(figsize=(8, 4.5))
for delta, run in runs.items():
    s = run.scene.sheet
    ax.plot(run.t, run.theta, label=f"delta = {delta:.3g} (omega0 t_relax = {s.quality:.2f})")
ax.set(xlabel="t (s)", ylabel="Bonnet angle theta (rad)",
       title="release from pi/2: aging turns creep into oscillation")
ax.legend(fontsize=8)
fig.savefig("03-aging-traces.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## The overdamped to underdamped transition (model counterpart of Fig. 2b)
#
# Left: f0 and t_relax against delta from the generated kernels (`Sheet`), the transition
# at omega0 t_relax = 1. Right: the largest angular velocity of the return, the
# quantity of Fig. 2b, from simulations over a range of aging. The paper measures the
# orientation angle, which the derivation finds turns at half the Bonnet angle (ledger row
# `observables.orientation_vs_bonnet`; the paper says twice): divide by 2 for the
# orientation's angular velocity.

# %%
deltas = np.geomspace(1e-4, 1.0, 60)
sheets = [aged.replace(aging=float(d)) for d in deltas]
f0 = np.array([s.natural_frequency for s in sheets])
t_relax = np.array([s.relaxation_time for s in sheets])
quality = np.array([s.quality for s in sheets])

sim_deltas = np.geomspace(1e-3, 1.0, 14)
max_rate = []
for d in sim_deltas:
    run = engine.simulate(scene.load("paper-free-aged", [
        f"sheet.aging={float(d)!r}", "time.duration=1.5", "observables.orientation=false",
        "observables.energies=false"]))
    max_rate.append(np.max(np.abs(np.gradient(run.theta, run.t))))

fig, axes = plt.subplots(1, 2, figsize=(12, 4.5))
axes[0].loglog(deltas, f0, label="f0 (Hz)")
axes[0].loglog(deltas, t_relax, label="t_relax (s)")
axes[0].loglog(deltas, quality, label="omega0 t_relax")
axes[0].axvline(delta_c, color="k", ls="--", lw=0.8)
axes[0].axhline(1.0, color="k", ls=":", lw=0.8)
axes[0].text(delta_c * 1.1, 0.3, f"delta_c = {delta_c:.3g}")
axes[0].set(xlabel="aging delta", title="pendulum constants")
axes[0].legend()
axes[1].semilogx(sim_deltas, max_rate, "o-")
axes[1].axvline(delta_c, color="k", ls="--", lw=0.8, label="delta_c")
axes[1].set(xlabel="aging delta", ylabel="max |d theta/dt| (rad/s)",
            title="largest angular velocity of the return")
axes[1].legend()
fig.savefig("03-transition.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# ## The Methods' fit on simulated data with noise
#
# The aged sheet's trajectory sampled every 1 ms, with Gaussian noise of 10 mrad added
# (a stand-in for the camera's angle noise) and smoothed by an 11 ms moving average
# (short against the 170 ms period; without it noise near the zero crossings adds
# spurious half-cycles), restricted to the oscillatory regime as the
# angle approaches equilibrium while the oscillation still stands out of the noise
# (0.1 s < t < 0.8 s; past that the envelope is below 5 noise widths and noise
# crossings would count as peaks). `analysis.free_dynamics_fit` finds the peak times T_n, fits the envelope
# A exp(-T_n/t_relax), takes f_D = N / (T_last - T_first) and f0 from the definition of
# f_D, as the Methods describe.

# %%
run = engine.simulate(scene.load("paper-free-aged", [
    "observables.orientation=false", "observables.energies=false"]))
rng = np.random.default_rng(7)
noisy = run.theta + rng.normal(0.0, 0.01, run.theta.size)
smooth = np.convolve(noisy, np.ones(11) / 11, mode="same")
keep = (run.t > 0.1) & (run.t < 0.8)
fit = analysis.free_dynamics_fit(run.t[keep], smooth[keep])
print(f"fit:   t_relax = {fit.relaxation_time:.4f} s, f_D = {fit.damped_frequency:.3f} Hz, "
      f"f0 = {fit.natural_frequency:.3f} Hz from {fit.peak_times.size} peaks")
print(f"model: t_relax = {aged.relaxation_time:.4f} s, f_D = {aged.damped_frequency:.3f} Hz, "
      f"f0 = {aged.natural_frequency:.3f} Hz")

fig, ax = plt.subplots(figsize=(8, 4.5))
ax.plot(run.t, noisy, lw=0.4, color="0.6", label="simulated + noise")
ax.plot(run.t, smooth, lw=0.8, color="C0", label="11 ms moving average")
ax.axvspan(0.1, 0.8, color="C2", alpha=0.08, label="fitted window")
ax.plot(fit.peak_times, fit.peak_values, "ro", label="peaks T_n")
tt = np.linspace(fit.peak_times[0], fit.peak_times[-1], 200)
amp = np.exp(np.polyfit(fit.peak_times, np.log(fit.peak_values), 1)[1])
ax.plot(tt, amp * np.exp(-tt / fit.relaxation_time), "r--",
        label=f"A exp(-t/t_relax), t_relax = {fit.relaxation_time:.3f} s")
ax.set(xlabel="t (s)", ylabel="theta (rad)", xlim=(0, 1.2),
       title=f"fit f0 = {fit.natural_frequency:.2f} Hz (model {aged.natural_frequency:.2f} Hz)")
ax.legend()
fig.savefig("03-methods-fit.png", dpi=90, bbox_inches="tight")
