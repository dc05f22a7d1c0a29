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
# # Section 4: dexterity-based design, eqs. (8)-(16)
#
# On the Q-axis $J^{-1}(\chi)$ = [[1, χ, χ], ...]: re-derive its eigenvalues, the manipulability (8),
# the condition number (13), the roots of the cubic (10) and the transmission ranges (16), next to the
# printed forms; draw the joint limits they give (Figs. 5-7).

# %%
# From notebooks/ (where Jupyter starts the kernel) or from the repository root, which holds `derivations`
import os
import sys

sys.path.insert(0, os.path.abspath(".." if os.path.basename(os.getcwd()) == "notebooks" else "."))

# %%
import sympy as sp
from IPython.display import Math, display

from derivations import dexterity, printed
from derivations.claims import check_equal
from derivations.model import chi
from derivations.typeset import init_printing
from orthoglide_sym import claims, plotting

init_printing()

# %% [markdown]
# ## Eigenvalues of (7) and the characteristic polynomial of Section 4.2

# %%
M = printed.EQ7
lam = sp.Symbol("lambda")
charpoly = sp.expand((M - lam * sp.eye(3)).det())
assert sp.expand(-charpoly - printed.EQ12_CHARPOLY.subs(printed.lam, lam)) == 0
assert M.eigenvals() == {1 + 2 * chi: 1, 1 - chi: 2}
display(sp.Eq(sp.factor(charpoly), 0))
M.eigenvals()

# %% [markdown]
# ## Eq. (8): $w = |\det J^{-1}| = (1 - \chi)^2 |1 + 2\chi|$

# %%
check = check_equal(printed.EQ8, sp.Abs(sp.factor(M.det())), {chi: (-0.49, 0.99)})
print("printed (8) equal:", check.equal)
assert check.equal
sp.factor(M.det())

# %% [markdown]
# ## Eq. (10): the roots of $2\chi^3 - 3\chi^2 + (1 - \Delta) = 0$ closest to zero (an erratum)
#
# At $\Delta = 1/2$ the printed $\chi_2 = 1/2 + \cos(\varphi/3 - \pi/3)$ is the third root, not the positive root closest to 0.

# %%
D = sp.Rational(1, 2)
cubic = printed.EQ10_CUBIC.subs(printed.Delta, D)
roots = sorted(sp.N(r) for r in sp.Poly(cubic, chi).real_roots())
phi = printed.EQ10_PHI.subs(printed.Delta, D)
chi1, chi2 = (sp.N(e.subs(printed.phi, phi)) for e in printed.EQ10_ROOTS)
print("roots of the cubic:", roots, "; printed chi1, chi2:", chi1, chi2)
assert abs(chi1 - roots[0]) < 1e-12 and abs(chi2 - roots[2]) < 1e-12  # chi2 printed = the third root
Math(claims.latex(next(c for c in claims.claims() if c["id"] == "eq10-roots"), "corrected"))

# %% [markdown]
# ## Eq. (13): the condition number and the derived piecewise form

# %%
derived = dexterity.qaxis_condition_number()
for value in (sp.Rational(-1, 4), sp.Rational(1, 3)):
    printed_value = next(e for e, interval in printed.EQ13 if value in interval).subs(chi, value)
    print(f"chi = {value}: printed {printed_value}, derived {derived.subs(chi, value)}")
    assert sp.simplify(printed_value - derived.subs(chi, value)) == 0
derived

# %% [markdown]
# ## Figs. 5 and 7: the joint limits from $w \geq 1/2$ and from the transmission factors in $[1/2, 2]$

# %%
fig5 = plotting.fig5(delta=0.5)
fig7 = plotting.fig7(mu=0.5)

# %% [markdown]
# ## The section's claims

# %%
claims.Claims(c for c in claims.claims() if c["section"].startswith("4"))
