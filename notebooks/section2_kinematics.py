# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#     text_representation:
#       extension: .py
#       format_name: percent
# ---

# %% [markdown]
# # Section 2: Orthoglide kinematics, eqs. (1)-(4)
#
# Re-derive the inverse kinematics (3) and the quadratic of the direct kinematics (4) from the
# constraint equations (1), next to the printed forms, then list the section's claims and verdicts.

# %%
import sympy as sp

from derivations import kinematics, printed
from derivations.claims import check_equal
from derivations.model import RHO, L, constraint_equations, px, py, pz, rx
from orthoglide_sym import claims

# %% [markdown]
# ## Eq. (3): solve row x of (1) for rho_x

# %%
roots = sp.solve(constraint_equations()[0], rx)
print("eq. (1), row x:", constraint_equations()[0], "= 0")
print("roots in rho_x:", roots)
print("printed (3), s_x = +-1:", [printed.EQ3[0].subs(printed.sx, s) for s in (1, -1)])
assert all(any(sp.simplify(r - printed.EQ3[0].subs(printed.sx, s)) == 0 for s in (1, -1)) for r in roots)

# %% [markdown]
# ## Eq. (4): the coefficients A, B, C of A t^2 + B t + C = 0

# %%
A, B, C = kinematics.quadratic_in_t()
for name, derived, paper in (("A", A, printed.EQ4_A), ("B", B, printed.EQ4_B), ("C", C, printed.EQ4_C)):
    check = check_equal(paper, derived)
    print(f"{name}: printed {paper}\n   derived {derived}\n   -> equal: {check.equal} ({check.evidence})")
    assert check.equal

# %% [markdown]
# ## The zero position: p0 = 0 with rho0 = (L, L, L) satisfies (1)

# %%
residual = constraint_equations().subs({px: 0, py: 0, pz: 0}).subs(dict.fromkeys(RHO, L))
print("eq. (1) at p0, rho0:", list(residual))
assert residual == sp.zeros(3, 1)

# %% [markdown]
# ## The section's claims in the record

# %%
print(claims.table([c for c in claims.claims() if c["section"].startswith("2")]))
