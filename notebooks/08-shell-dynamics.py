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
# the dissipation, is largest).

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
