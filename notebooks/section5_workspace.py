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
# # Section 5: workspace-based design, eqs. (17)-(39), Propositions 1-2, the Corollary, Table 3
#
# Re-derive the face points S (23)-(26) from the general inverse Jacobian (5), the symmetric joint
# limits (36) and the constant $\mu^*$, next to the printed forms; draw $\mu_{\min}$ over the joint
# limits (Fig. 9a) and the symmetric designs (Fig. 11a).

# %%
# From notebooks/ (where Jupyter starts the kernel) or from the repository root, which holds `derivations`
import os
import sys

sys.path.insert(0, os.path.abspath(".." if os.path.basename(os.getcwd()) == "notebooks" else "."))

# %%
import sympy as sp
from IPython.display import display

from derivations import critical_points as cp
from derivations import global_indices as gi
from derivations import printed
from derivations.claims import check_equal
from derivations.model import chi
from derivations.typeset import init_printing
from orthoglide_sym import claims, plotting
from orthoglide_sym.constants import constants

init_printing()

# %% [markdown]
# ## Eq. (23): $J^{-1}$ at the face point $S = (p, 0, 0)$, in $\chi = -p/\sqrt{1 - p^2}$

# %%
jinv = cp.inverse_jacobian_in_chi("S")
assert check_equal(printed.EQ23, jinv, {chi: (-0.9, 0.9)}).equal
jinv

# %% [markdown]
# ## Eq. (25) is an erratum: neither $J^{-1} J^{-T}$ nor $J^{-T} J^{-1}$ of the derived (23)

# %%
gram, other = sp.simplify(jinv * jinv.T), sp.simplify(jinv.T * jinv)
assert printed.EQ25 not in (gram, other)
display(printed.EQ25, gram, other)
print("record:", next(c for c in claims.claims() if c["id"] == "eq25")["evidence"])

# %% [markdown]
# ## Eq. (26): the singular values at S (square roots of the eigenvalues of $J^{-1} J^{-T}$)

# %%
sigma = sp.Symbol("sigma")
poly = sp.factor((gram - sigma * sp.eye(3)).det())
assert sp.expand(-poly - printed.EQ26_CHARPOLY.subs(printed.sigma, sigma)) == 0
values = cp.singular_values_in_chi("S")
assert all(any(check_equal(paper, d, {chi: (0.05, 0.9)}).equal for d in values) for paper in printed.EQ26)
display(sp.Eq(poly, 0))
values

# %% [markdown]
# ## Eq. (36): joint limits for the symmetric bounds $[\mu, 1/\mu]$ over $W_\rho$, and $\mu^*$

# %%
lim = gi.symmetric_limits()
for key, paper in (("Q+", printed.EQ36A), ("Q-", printed.EQ36B["Q-"]), ("R-", printed.EQ36B["R-"])):
    check = check_equal(paper, lim[key], {printed.mu: (0.2, 0.95)})
    print(f"{key}: printed form equal: {check.equal}")
    display(lim[key])
    assert check.equal
print("mu* is the root of the polynomial below:", constants(10)["mu_star"], "(printed ~ 0.5387)")
assert constants(4)["mu_star"] == "0.5387"
gi.mu_star_polynomial().as_expr()

# %% [markdown]
# ## Figs. 9a and 11a: $\mu_{\min}$ over the joint-limit rectangle, and the symmetric designs

# %%
fig9a = plotting.fig9a(fine=(81, 51), searched=(4, 5))
fig11a = plotting.fig11a()

# %% [markdown]
# ## The section's claims (5.1 critical points, 5.2 global indices, 5.3 the cube, Table 3)

# %%
claims.Claims(c for c in claims.claims() if c["section"].startswith("5"))
