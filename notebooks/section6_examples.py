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
# # Section 6: numerical examples, Table 4 and the prototype
#
# The three strategies of Table 3 in closed form at $\mu = 1/2$ (transmission factors in $[1/2, 2]$),
# next to the printed J-Spaces, C-Spaces, scaling factors and Table 4; then the runtime's designs for
# the prototype's 200 mm cube, and their joint limits on Fig. 11b.

# %%
# From notebooks/ (where Jupyter starts the kernel) or from the repository root, which holds `derivations`
import os
import sys

sys.path.insert(0, os.path.abspath(".." if os.path.basename(os.getcwd()) == "notebooks" else "."))

# %%
import sympy as sp
from IPython.display import display

from derivations import printed, strategies
from derivations.claims import rounds_to
from derivations.typeset import init_printing
from orthoglide_sym import claims, design, plotting

init_printing()
half = printed.SEC6_MU
designs = {k: strategies.unit_design(k, half) for k in (1, 2, 3)}
for k, d in designs.items():
    display(sp.Eq(sp.Symbol(f"strategy_{k}"), sp.Tuple(*(sp.nsimplify(v) for v in d.values())), evaluate=False))
list(designs[1])

# %% [markdown]
# ## The printed intervals: J-Space0 = strategy 2's joint range, C-Space0 = strategy 1's cube, ...

# %%
spaces = {
    "J-Space0": (designs[2]["rho_min"], designs[2]["rho_max"]),
    "C-Space0": (designs[1]["p_min"], designs[1]["p_max"]),
    "J-Space1": (designs[1]["rho_min"], designs[1]["rho_max"]),
    "C-Space2": (designs[2]["p_min"], designs[2]["p_max"]),
    "J-Space3": (designs[3]["rho_min"], designs[3]["rho_max"]),
    "C-Space3": (designs[3]["p_min"], designs[3]["p_max"]),
}
for name, (lo, hi) in spaces.items():
    (plo, phi), width, _ = printed.SEC6[name]
    ok = rounds_to(sp.N(lo, 20), plo) and rounds_to(sp.N(hi, 20), phi) and rounds_to(sp.N(hi - lo, 20), width)
    print(f"{name}: derived [{float(lo):.4f}, {float(hi):.4f}] width {float(hi - lo):.4f}; printed [{plo}, {phi}] width {width}: {ok}")
    assert ok

# %% [markdown]
# ## The scaling factor: the paper writes $\eta = c/\delta_\rho$, but only $c/\delta_p$ gives its numbers (an erratum)

# %%
for k, d in designs.items():
    by_rho, by_p = 1 / (d["rho_max"] - d["rho_min"]), 1 / (d["p_max"] - d["p_min"])
    print(f"strategy {k}: c/delta_rho = {float(by_rho):.3f}, c/delta_p = {float(by_p):.3f}, printed {printed.SEC6_ETA[1][k - 1]}")
    assert rounds_to(sp.N(by_p, 20), printed.SEC6_ETA[1][k - 1]) and not rounds_to(sp.N(by_rho, 20), printed.SEC6_ETA[1][k - 1])

# %% [markdown]
# ## Table 4 and the prototype (200 mm cube): $L = 200\,\mathrm{mm} \cdot \eta$

# %%
for k, d in designs.items():
    eta = 1 / (d["p_max"] - d["p_min"])
    print(f"#{k}: L = {float(eta):.3f} (printed {printed.TABLE4[k][0]}), prototype L = {float(200 * eta):.1f} mm (printed {printed.PROTOTYPE['L'][k - 1]})")
    assert rounds_to(sp.N(eta, 20), printed.TABLE4[k][0]) and rounds_to(sp.N(200 * eta, 20), printed.PROTOTYPE["L"][k - 1])

# %% [markdown]
# ## The runtime's designs for the prototype (lengths in mm) and their joint limits, in units of L, on Fig. 11b

# %%
prototype = design.design(200.0, mu=0.5)
fig = plotting.fig11b()
for s in prototype.strategies:
    fig.axes[0].plot([0.5, 0.5], [s.rho_min / s.L, s.rho_max / s.L], "o", label=f"strategy {s.strategy}")
fig.axes[0].legend(fontsize=7, loc="center right")
prototype

# %% [markdown]
# ## The section's claims

# %%
claims.Claims(c for c in claims.claims() if c["section"].startswith("6"))
