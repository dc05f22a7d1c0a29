# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Section 4: dexterity-based design, eqs. (8)-(16)
#
# On the Q-axis J^-1(chi) = [[1, chi, chi], ...]: re-derive its eigenvalues, the manipulability (8),
# the condition number (13), the roots of the cubic (10) and the transmission ranges (16), next to the
# printed forms. Run from the repository root with `PYTHONPATH=. python notebooks/section4_dexterity.py`.

# %%
import sympy as sp

from derivations import dexterity, printed
from derivations.claims import check_equal
from derivations.model import chi
from orthoglide_sym import claims

# %% [markdown]
# ## Eigenvalues of (7) and the characteristic polynomial of Section 4.2

# %%
M = printed.EQ7
lam = sp.Symbol("lambda")
charpoly = sp.expand((M - lam * sp.eye(3)).det())
print("det(J^-1 - lambda I) =", sp.factor(charpoly))
assert sp.expand(-charpoly - printed.EQ12_CHARPOLY.subs(printed.lam, lam)) == 0
print("eigenvalues:", M.eigenvals(), "; printed:", printed.EQ12_EIGENVALUES)
assert M.eigenvals() == {1 + 2 * chi: 1, 1 - chi: 2}

# %% [markdown]
# ## Eq. (8): w = |det J^-1| = (1 - chi)^2 |1 + 2 chi|

# %%
check = check_equal(printed.EQ8, sp.Abs(sp.factor(M.det())), {chi: (-0.49, 0.99)})
print("det J^-1 =", sp.factor(M.det()), "; printed (8) equal:", check.equal)
assert check.equal

# %% [markdown]
# ## Eq. (10): the roots of 2 chi^3 - 3 chi^2 + (1 - Delta) = 0 closest to zero (an erratum)
#
# At Delta = 1/2 the printed chi2 = 1/2 + cos(phi/3 - pi/3) is the third root, not the positive root closest to 0.

# %%
D = sp.Rational(1, 2)
cubic = printed.EQ10_CUBIC.subs(printed.Delta, D)
roots = sorted(sp.N(r) for r in sp.Poly(cubic, chi).real_roots())
phi = printed.EQ10_PHI.subs(printed.Delta, D)
chi1, chi2 = (sp.N(e.subs(printed.phi, phi)) for e in printed.EQ10_ROOTS)
print("roots of the cubic:", roots)
print("printed chi1, chi2:", chi1, chi2)
assert abs(chi1 - roots[0]) < 1e-12 and abs(chi2 - roots[2]) < 1e-12  # chi2 printed = the third root
corrected = next(c for c in claims.claims() if c["id"] == "eq10-roots")["corrected"]
print("corrected:", corrected)

# %% [markdown]
# ## Eq. (13): the condition number and the derived piecewise form

# %%
derived = dexterity.qaxis_condition_number()
print("derived:", derived)
for value in (sp.Rational(-1, 4), sp.Rational(1, 3)):
    printed_value = next(e for e, interval in printed.EQ13 if value in interval).subs(chi, value)
    print(f"chi = {value}: printed {printed_value}, derived {derived.subs(chi, value)}")
    assert sp.simplify(printed_value - derived.subs(chi, value)) == 0

# %% [markdown]
# ## The section's claims

# %%
print(claims.table([c for c in claims.claims() if c["section"].startswith("4")]))
