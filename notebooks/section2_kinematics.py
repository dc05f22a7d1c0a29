# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Section 2: Orthoglide kinematics, eqs. (1)-(4)
#
# Re-derive the inverse kinematics (3) and the quadratic of the direct kinematics (4) from the
# constraint equations (1), next to the printed forms, then list the section's claims and verdicts.
# Formulas are typeset by SymPy (with the paper's names: $p_x$, $\rho_x$); run it in Jupyter, or
# execute it with `orthoglide notebooks --out DIR`.

# %%
# From notebooks/ (where Jupyter starts the kernel) or from the repository root, which holds `derivations`
import os
import sys

sys.path.insert(0, os.path.abspath(".." if os.path.basename(os.getcwd()) == "notebooks" else "."))

# %%
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from IPython.display import display

from derivations import kinematics, printed
from derivations.claims import check_equal
from derivations.model import RHO, L, constraint_equations, px, py, pz, rx
from derivations.typeset import init_printing
from orthoglide_sym import claims
from orthoglide_sym import kinematics as runtime

init_printing()

# %% [markdown]
# ## Eq. (3): solve row x of (1) for $\rho_x$

# %%
row = constraint_equations()[0]
roots = sp.solve(row, rx)
display(sp.Eq(row, 0), *(sp.Eq(rx, r) for r in roots))
printed_roots = [printed.EQ3[0].subs(printed.sx, s) for s in (1, -1)]
assert all(any(sp.simplify(r - p) == 0 for p in printed_roots) for r in roots)
printed_roots

# %% [markdown]
# ## Eq. (4): the coefficients $A, B, C$ of $A t^2 + B t + C = 0$

# %%
A, B, C = kinematics.quadratic_in_t()
for name, derived, paper in (("A", A, printed.EQ4_A), ("B", B, printed.EQ4_B), ("C", C, printed.EQ4_C)):
    check = check_equal(paper, derived)
    display(sp.Eq(sp.Symbol(name), derived))
    print(f"printed {name} equal: {check.equal} ({check.evidence})")
    assert check.equal

# %% [markdown]
# ## The zero position: $p_0 = 0$ with $\rho_0 = (L, L, L)$ satisfies (1)

# %%
residual = constraint_equations().subs({px: 0, py: 0, pz: 0}).subs(dict.fromkeys(RHO, L))
assert residual == sp.zeros(3, 1)
residual

# %% [markdown]
# ## The joint values along the Q-axis $p = (t, t, t)$, from the generated inverse kinematics (3)
#
# From $P_1$ on the sphere $|p| = L$ (where $\rho = 0$) through the isotropic point $p_0$ ($\rho = L$) to $P_2$
# on the flat singularity.

# %%
t = np.linspace(-1 / np.sqrt(3) + 1e-3, 1 / np.sqrt(6), 200)
rho = runtime.inverse_kinematics(np.stack([t, t, t], axis=-1), L=1.0)
fig, ax = plt.subplots(figsize=(5.5, 3.4), layout="constrained")
ax.plot(t, rho[:, 0], label=r"$\rho_x = \rho_y = \rho_z$")
ax.axvline(0, color="grey", linewidth=0.8)
ax.set(xlabel=r"$t$ (units of $L$)", ylabel=r"$\rho$ (units of $L$)", title="Inverse kinematics (3) along the Q-axis")
ax.legend()
assert np.allclose(rho[:, 0], t + np.sqrt(1 - 2 * t**2))

# %% [markdown]
# ## The section's claims in the record

# %%
claims.Claims(c for c in claims.claims() if c["section"].startswith("2"))
