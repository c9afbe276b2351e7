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
# # 2. Energy and reduction: from the Kelvin–Voigt sheet to the Bonnet pendulum
#
# The chain the paper summarizes in Eqs. (2)-(3) ("see SI"), as the package derives it:
#
# 1. **Energy** (`derive/energy.py`): the Efrati–Sharon–Kupferman energy of the plate with
#    the reference metric of the family and the prescribed curvature delta b(theta_bar);
#    along the Bonnet motion the stretching vanishes and the bending energy is
#    const + k (1 - cos theta).
# 2. **Kirchhoff–Love and Kelvin–Voigt** (`derive/dynamics.py`): the 3D Kelvin–Voigt solid
#    with the Kirchhoff–Love kinematics X + z N, reduced through the thickness (plane
#    stress), gives the kinetic energy (I) and the Rayleigh dissipation (beta).
# 3. **Euler–Lagrange**: I theta'' + 2 beta theta' + k sin theta = 0.
#
# Every printed formula of the paper is compared with the derived one in the claims
# ledger `generated/CLAIMS.md`; the last part of this notebook reads it as a table.
#
# The energy derivation is re-run here (about 8 s); the dynamics derivation takes longer,
# so its steps are read from the ledger, which `enneper-sym regenerate --check` keeps
# identical to what the derivations produce.

# %%
import re
from collections import Counter
from importlib import resources

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, display

from enneper_sym.derive import energy
from enneper_sym.sheet import Sheet

# %% [markdown]
# ## The ledger, parsed
#
# Two tables: the paper's claims (id, claim, paper, derived, verdict, why) and our own
# identities (id, statement), each proven exactly by SymPy when the derivations run.

# %%
ledger_text = (resources.files("enneper_sym.generated") / "CLAIMS.md").read_text()


def table_rows(text, heading):
    """Rows of the markdown table under ``heading`` (cells split on unescaped pipes)."""
    section = text.split(heading, 1)[1].split("\n## ", 1)[0]
    rows = []
    for line in section.splitlines():
        if not line.startswith("| ") or line.startswith("| id ") or set(line) <= set("|- "):
            continue
        cells = [c.strip().replace("\\|", "|") for c in re.split(r"(?<!\\)\|", line)[1:-1]]
        rows.append(cells)
    return rows


claims = [dict(zip(("id", "claim", "paper", "derived", "verdict", "why"), r))
          for r in table_rows(ledger_text, "## Paper claims")]
identities = [dict(zip(("id", "statement"), r))
              for r in table_rows(ledger_text, "## Identities of our own")]
for c in claims:
    c["verdict"] = c["verdict"].strip("*")
print(ledger_text.splitlines()[4])
print(len(claims), "paper claims,", len(identities), "identities")


def show_identities(prefix):
    display(Markdown("\n".join(f"* `{r['id']}`: {r['statement']}" for r in identities
                               if r["id"].startswith(prefix))))


def show_claims(rows, columns=("id", "paper", "verdict", "why")):
    head = "| " + " | ".join(columns) + " |\n|" + "---|" * len(columns) + "\n"
    body = "\n".join("| " + " | ".join(r[k].replace("|", "\\|") for k in columns) + " |"
                     for r in rows)
    display(Markdown(head + body))


# %% [markdown]
# ## 1. The bending energy along the Bonnet motion
#
# The derivation's steps (for the two-lobed plate, n = 1), as proven identities:

# %%
show_identities("energy.n1.")

# %% [markdown]
# and its closed forms, from the derivation record (rho_edge = r_edge / R):

# %%
record = energy.derive()
for name in ("kbar", "total_curvature", "bending_energy_n1", "stiffness"):
    print(f"{name} =\n  {record.expressions[name]}\n")

# %%
sheet = Sheet()
theta = np.linspace(-np.pi, np.pi, 361)
fig, ax = plt.subplots(figsize=(6.5, 4))
for delta in (0.0, 0.1, 0.42, 1.0):
    k = sheet.replace(aging=delta).stiffness
    ax.plot(theta / np.pi, 1e3 * k * (1 - np.cos(theta)), label=f"delta = {delta:g}")
ax.set(xlabel="theta / pi (away from the preferred angle)",
       ylabel="E_b - E_b(0) (mJ)", title="bending energy k (1 - cos theta) of the plate")
ax.legend()
fig.savefig("02-bending-energy.png", dpi=90, bbox_inches="tight")
print(f"aged sheet: int(-K) dA = {sheet.total_curvature:.4f}, k = {sheet.stiffness:.4g} J")

# %% [markdown]
# ## 2. Kirchhoff–Love and Kelvin–Voigt: the thickness reduction
#
# Plane stress, the Kirchhoff–Love volume element, the inertia and the Rayleigh
# dissipation (steps of `derive/dynamics.py`, n = 1):

# %%
show_identities("dynamics.plane_stress")
show_identities("dynamics.n1.")

# %% [markdown]
# ## 3. Euler–Lagrange and the pendulum constants

# %%
for prefix in ("dynamics.euler_lagrange", "dynamics.energy_balance", "dynamics.linear",
               "dynamics.critical_aging"):
    show_identities(prefix)
print(f"aged sheet: I = {sheet.inertia:.4g} kg m^2, beta = {sheet.damping:.4g} J s, "
      f"k = {sheet.stiffness:.4g} J, f0 = {sheet.natural_frequency:.3f} Hz, "
      f"t_relax = {sheet.relaxation_time:.4f} s")

# %% [markdown]
# ## The claims ledger
#
# Every formula the paper prints, against the derived one. Verdicts by section:

# %%
def section(row_id):
    """The derivation a ledger id belongs to (the geometry's identities are ids n1.*, n2.*:
    one per order of the Weierstrass data)."""
    head = row_id.split(".")[0]
    return "geometry" if head in ("n1", "n2") else head


count = Counter((section(c["id"]), c["verdict"]) for c in claims)
own = Counter(section(r["id"]) for r in identities)
sections = sorted({section(c["id"]) for c in claims} | set(own))
x = np.arange(len(sections))
fig, ax = plt.subplots(figsize=(8, 4))
ax.bar(x - 0.2, [count[(s, "matches")] for s in sections], 0.4, label="paper: matches",
       color="C2")
ax.bar(x + 0.2, [count[(s, "differs")] for s in sections], 0.4, label="paper: differs",
       color="C3")
for i, s in enumerate(sections):
    ax.text(i, max(count[(s, "matches")], count[(s, "differs")]) + 0.3,
            f"{own[s]} identities", ha="center", fontsize=8)
ax.set_xticks(x, sections, fontsize=8)
ax.set(ylabel="paper claims", title="claims ledger: verdicts by derivation")
ax.legend()
fig.savefig("02-ledger-verdicts.png", dpi=90, bbox_inches="tight")

# %% [markdown]
# The full table of the paper's claims (the derived expressions are in the ledger itself):

# %%
show_claims(claims, ("id", "claim", "paper", "verdict"))

# %% [markdown]
# ## What each disagreement means
#
# The rows that differ, with the ledger's explanation. Most are conventions or factors
# the paper does not state (the thickness, the energy normalization, the definition of the
# detuning); some are slips that change a number (t_relax = beta/I is a rate; the
# orientation angle turns at half the Bonnet angle, not twice). The package always uses
# the derived form; where a paper value was needed (f0 = 6 Hz, t_relax = 1/6 s) the
# physical parameters are chosen so the *derived* constants reproduce it
# (`enneper_sym.sheet`).

# %%
show_claims([c for c in claims if c["verdict"] == "differs"], ("id", "why"))

# %% [markdown]
# Two of them, in numbers for the aged sheet: the paper's stiffness h^3 kbar (Eq. 3)
# against the derived k = 2 delta h^3 kbar int(-K) dA, and the frequency each gives.

# %%
kbar = sheet.young / (12 * (1 + sheet.poisson))
k_paper = sheet.thickness**3 * kbar
f0_paper = np.sqrt(k_paper / sheet.inertia) / (2 * np.pi)
print(f"k: paper h^3 kbar = {k_paper:.4g} J, derived = {sheet.stiffness:.4g} J "
      f"(ratio {sheet.stiffness / k_paper:.4f} = 2 delta int(-K)dA = "
      f"{2 * sheet.aging * sheet.total_curvature:.4f})")
print(f"f0: with the paper's stiffness {f0_paper:.3f} Hz, derived {sheet.natural_frequency:.3f} Hz")
print(f"t_relax: I/beta = {sheet.inertia / sheet.damping:.4f} s (derived); the paper's "
      f"beta/I = {sheet.damping / sheet.inertia:.3f} 1/s is its inverse")
