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
# # Section 3: Jacobian analysis, eqs. (5)-(7) and Table 1
#
# Re-derive the inverse Jacobian by implicit differentiation of (1), its determinant and its
# Q-axis form, next to the printed (5), (6), (7); draw the singularity-free workspace $W_0$ (Fig. 3).

# %%
# From notebooks/ (where Jupyter starts the kernel) or from the repository root, which holds `derivations`
import os
import sys

sys.path.insert(0, os.path.abspath(".." if os.path.basename(os.getcwd()) == "notebooks" else "."))

# %%
import sympy as sp
from IPython.display import Math, display

from derivations import printed
from derivations.claims import check_equal
from derivations.model import RHO, L, P, chi, constraint_equations, px, py, pz
from derivations.typeset import init_printing
from orthoglide_sym import claims, plotting

init_printing()

# %% [markdown]
# ## Eq. (5): $J^{-1} = \partial\rho / \partial p$ from $d(1) = 0$, normalised to a unit diagonal

# %%
F = constraint_equations()
dF_dp, dF_drho = F.jacobian(P), F.jacobian(RHO)
jinv = sp.simplify(-dF_drho.inv() * dF_dp)
check = check_equal(printed.EQ5, jinv)
print("printed (5) equal:", check.equal, "-", check.evidence)
assert check.equal
jinv

# %% [markdown]
# ## Eq. (6): its determinant

# %%
det = sp.factor(jinv.det())
check = check_equal(printed.EQ6, det)
print("printed (6) equal:", check.equal, "-", check.evidence)
assert check.equal
det

# %% [markdown]
# ## Eq. (7): on the Q-axis $p = (q, q, q)$, $\rho = (r, r, r)$: $J^{-1}$ in $\chi = q/(q - r)$

# %%
q, r = sp.symbols("q r", real=True)
on_axis = jinv.subs({px: q, py: q, pz: q}).subs(dict(zip(RHO, (r, r, r))))
chi_of_pose = q / (q - r)
assert sp.simplify(on_axis - printed.EQ7.subs(chi, chi_of_pose)) == sp.zeros(3, 3)
# with r = q + sqrt(L^2 - 2 q^2) (eq. 3), chi = -q / sqrt(L^2 - 2 q^2), the printed parametrisation
chi_of_q = sp.simplify(chi_of_pose.subs(r, q + sp.sqrt(L**2 - 2 * q**2)))
paper_chi, paper_p = printed.EQ7_CHI_OF_P
assert sp.simplify(chi_of_q - paper_chi.subs(paper_p, q)) == 0
display(printed.EQ7, sp.Eq(chi, chi_of_q))

# %% [markdown]
# ## Fig. 3: $W_0$, bordered by the zero contour of its margin (the sphere and the flat singularity $\det J^{-1} = 0$)

# %%
fig = plotting.fig3(n=151)

# %% [markdown]
# ## The section's claims (Table 1 is an erratum: its corrected form)

# %%
table1 = next(c for c in claims.claims() if c["id"] == "table1")
print("table1 corrected:", table1["corrected"])
display(Math(claims.latex(next(c for c in claims.claims() if c["id"] == "eq5"), "derived")))
claims.Claims(c for c in claims.claims() if c["section"].startswith("3"))
