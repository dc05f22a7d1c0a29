# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Section 5: workspace-based design, eqs. (17)-(39), Propositions 1-2, the Corollary, Table 3
#
# Re-derive the face points S (23)-(26) from the general inverse Jacobian (5), the symmetric joint
# limits (36) and the constant mu*, next to the printed forms. Run from the repository root with
# `PYTHONPATH=. python notebooks/section5_workspace.py`.

# %%
import sympy as sp

from derivations import critical_points as cp
from derivations import global_indices as gi
from derivations import printed
from derivations.claims import check_equal
from derivations.model import chi
from orthoglide_sym import claims
from orthoglide_sym.constants import constants

# %% [markdown]
# ## Eq. (23): J^-1 at the face point S = (p, 0, 0), in chi = -p/sqrt(1 - p^2)

# %%
jinv = cp.inverse_jacobian_in_chi("S")
print("derived:", jinv, "\nprinted (23):", printed.EQ23)
assert check_equal(printed.EQ23, jinv, {chi: (-0.9, 0.9)}).equal

# %% [markdown]
# ## Eq. (25) is an erratum: J^-1 J^-T of the derived (23)

# %%
gram = sp.simplify(jinv * jinv.T)
print("J^-1 J^-T =", gram, "\nprinted (25):", printed.EQ25)
other = sp.simplify(jinv.T * jinv)
print("J^-T J^-1 =", other)
assert printed.EQ25 not in (gram, other)
print("record:", next(c for c in claims.claims() if c["id"] == "eq25")["evidence"])

# %% [markdown]
# ## Eq. (26): the singular values at S (square roots of the eigenvalues of J^-1 J^-T)

# %%
sigma = sp.Symbol("sigma")
poly = sp.factor((gram - sigma * sp.eye(3)).det())
print("characteristic polynomial:", poly)
assert sp.expand(-poly - printed.EQ26_CHARPOLY.subs(printed.sigma, sigma)) == 0
values = cp.singular_values_in_chi("S")
print("derived singular values:", values)
assert all(any(check_equal(paper, d, {chi: (0.05, 0.9)}).equal for d in values) for paper in printed.EQ26)

# %% [markdown]
# ## Eq. (36): joint limits for the symmetric bounds [mu, 1/mu] over W_rho, and mu*

# %%
lim = gi.symmetric_limits()
for key, paper in (("Q+", printed.EQ36A), ("Q-", printed.EQ36B["Q-"]), ("R-", printed.EQ36B["R-"])):
    check = check_equal(paper, lim[key], {printed.mu: (0.2, 0.95)})
    print(f"{key}: printed {paper}\n    derived {lim[key]}\n    equal: {check.equal}")
    assert check.equal
print("mu* is the root of", gi.mu_star_polynomial().as_expr(), "=", constants(10)["mu_star"], "(printed ~ 0.5387)")
assert constants(4)["mu_star"] == "0.5387"

# %% [markdown]
# ## The section's claims (5.1 critical points, 5.2 global indices, 5.3 the cube, Table 3)

# %%
print(claims.table([c for c in claims.claims() if c["section"].startswith("5")]))
