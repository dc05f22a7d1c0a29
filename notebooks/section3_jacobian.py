# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Section 3: Jacobian analysis, eqs. (5)-(7) and Table 1
#
# Re-derive the inverse Jacobian by implicit differentiation of (1), its determinant and its
# Q-axis form, next to the printed (5), (6), (7). Run from the repository root with
# `PYTHONPATH=. python notebooks/section3_jacobian.py` (or open it with jupytext).

# %%
import sympy as sp

from derivations import printed
from derivations.claims import check_equal
from derivations.model import RHO, L, P, chi, constraint_equations, px, py, pz
from orthoglide_sym import claims

# %% [markdown]
# ## Eq. (5): J^-1 = d rho / d p from d(1) = 0, normalised to a unit diagonal

# %%
F = constraint_equations()
dF_dp, dF_drho = F.jacobian(P), F.jacobian(RHO)
jinv = sp.simplify(-dF_drho.inv() * dF_dp)
print("derived J^-1 =", jinv)
check = check_equal(printed.EQ5, jinv)
print("printed (5) equal:", check.equal, "-", check.evidence)
assert check.equal

# %% [markdown]
# ## Eq. (6): its determinant

# %%
check = check_equal(printed.EQ6, sp.factor(jinv.det()))
print("printed (6) equal:", check.equal, "-", check.evidence)
assert check.equal

# %% [markdown]
# ## Eq. (7): on the Q-axis p = (q, q, q), rho = (r, r, r), J^-1 = [[1, chi, chi], ...] with chi = q/(q - r)

# %%
q, r = sp.symbols("q r", real=True)
on_axis = jinv.subs({px: q, py: q, pz: q}).subs(dict(zip(RHO, (r, r, r))))
chi_of_pose = q / (q - r)
print("J^-1 on the Q-axis:", on_axis)
assert sp.simplify(on_axis - printed.EQ7.subs(chi, chi_of_pose)) == sp.zeros(3, 3)
# with r = q + sqrt(L^2 - 2 q^2) (eq. 3), chi = -q / sqrt(L^2 - 2 q^2), the printed parametrisation
chi_of_q = sp.simplify(chi_of_pose.subs(r, q + sp.sqrt(L**2 - 2 * q**2)))
paper_chi, paper_p = printed.EQ7_CHI_OF_P
print("chi(q) =", chi_of_q, "; printed:", paper_chi.subs(paper_p, q))
assert sp.simplify(chi_of_q - paper_chi.subs(paper_p, q)) == 0

# %% [markdown]
# ## The section's claims (Table 1 is an erratum: see its corrected form)

# %%
print(claims.table([c for c in claims.claims() if c["section"].startswith("3")]))
print("\ntable1 corrected:", next(c for c in claims.claims() if c["id"] == "table1")["corrected"])
