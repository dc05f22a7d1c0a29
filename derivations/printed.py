"""The paper's printed forms, transcribed once, keyed by equation number.

Nothing here is derived: these are the statements under test, copied as printed
(typos included) so that the derivations can be compared with them. Each block
names the equation or table it transcribes.
"""

from __future__ import annotations

import sympy as sp

from .model import L, chi, px, py, pz, rx, ry, rz

sx, sy, sz = sp.symbols("s_x s_y s_z")  # configuration indices of eq. (3), each +1 or -1
m = sp.symbols("m")  # configuration index of the direct kinematics, +1 or -1
t = sp.symbols("t", real=True)  # auxiliary variable of eq. (4)

# eq. (3): inverse kinematics
EQ3 = sp.Matrix(
    [
        px + sx * sp.sqrt(L**2 - py**2 - pz**2),
        py + sy * sp.sqrt(L**2 - px**2 - pz**2),
        pz + sz * sp.sqrt(L**2 - px**2 - py**2),
    ]
)

# eq. (4): direct kinematics through the auxiliary t, and the coefficients of A t^2 + B t + C = 0
EQ4 = sp.Matrix([rx / 2 + t / rx, ry / 2 + t / ry, rz / 2 + t / rz])
EQ4_A = (rx * ry) ** 2 + (rx * rz) ** 2 + (ry * rz) ** 2
EQ4_B = (rx * ry * rz) ** 2
EQ4_C = (rx**2 + ry**2 + rz**2 - 4 * L**2) * (rx * ry * rz) ** 2 / 4
EQ4_T = (-EQ4_B + m * sp.sqrt(EQ4_B**2 - 4 * EQ4_A * EQ4_C)) / (2 * EQ4_A)
EQ4_M = px / rx + py / ry + pz / rz - 1  # m = sgn(this)
# the existence region R_L: this expression <= 1
EQ4_REGION = (rx**2 + ry**2 + rz**2 - 4 * L**2) * (rx**-2 + ry**-2 + rz**-2)

# eq. (5): inverse Jacobian
EQ5 = sp.Matrix(
    [
        [1, py / (px - rx), pz / (px - rx)],
        [px / (py - ry), 1, pz / (py - ry)],
        [px / (pz - rz), py / (pz - rz), 1],
    ]
)

# eq. (6): its determinant
EQ6 = (px * ry * rz + rx * py * rz + rx * ry * pz - rx * ry * rz) / ((px - rx) * (py - ry) * (pz - rz))

# eq. (7): the Q-axis inverse Jacobian, and the chi parametrisation of Section 3.2
EQ7 = sp.Matrix([[1, chi, chi], [chi, 1, chi], [chi, chi, 1]])
_p = sp.symbols("p", real=True)
EQ7_CHI_OF_P = (-_p / sp.sqrt(L**2 - 2 * _p**2), _p)  # (expression, its variable)
EQ7_P_OF_CHI = -chi * L / sp.sqrt(1 + 2 * chi**2)
EQ7_RHO_OF_CHI = (1 - chi) * L / sp.sqrt(1 + 2 * chi**2)
EQ7_CHI_INTERVAL = (sp.Rational(-1, 2), sp.Integer(1))  # open interval, singularity-free
EQ7_P_RANGE = (-L / sp.sqrt(3), L / sp.sqrt(6))
EQ7_RHO_RANGE = (sp.Integer(0), sp.sqrt(sp.Rational(3, 2)) * L)

# Table 1: specific points of the Q-axis for L = 1 (p, rho, chi, det J); sp.oo for infinity
TABLE1 = {
    "P1": (-sp.sqrt(sp.Rational(1, 3)), sp.Integer(0), sp.Integer(1), sp.oo),
    "O": (sp.Integer(0), sp.Integer(1), sp.Integer(0), sp.Integer(1)),
    "P2": (sp.sqrt(sp.Rational(1, 6)), sp.sqrt(sp.Rational(3, 2)), sp.Rational(-1, 2), sp.oo),
    "P3": (sp.sqrt(sp.Rational(1, 3)), sp.sqrt(sp.Rational(4, 3)), sp.Integer(-1), sp.oo),
    "P4": (sp.sqrt(sp.Rational(1, 2)), sp.sqrt(sp.Rational(1, 2)), -sp.oo, sp.Integer(0)),
}

# ---- Section 4: dexterity along the Q-axis, eqs. (8)-(16) ----
Delta = sp.symbols("Delta", positive=True)  # lower bound of the manipulability, (10)
delta = sp.symbols("delta", positive=True)  # upper bound of the condition number, (12)
lam = sp.symbols("lambda")  # eigenvalue variable of the characteristic equation of Section 4.2
lam_min, lam_max = sp.symbols("lambda_min lambda_max", positive=True)  # bounds of (15)
phi = sp.symbols("phi", real=True)  # the angle of the trigonometric roots of (10)

# eq. (8): manipulability on the Q-axis, chi in ]-0.5, 1.0[
EQ8 = (1 - chi) ** 2 * sp.Abs(1 + 2 * chi)

# eq. (10) and the text after it: the cubic, and its two roots "closest to zero" (0.5 as printed, exact)
EQ10_CUBIC = 2 * chi**3 - 3 * chi**2 + (1 - Delta)
EQ10_PHI = sp.acos(1 - 2 * Delta)
EQ10_ROOTS = (sp.Rational(1, 2) - sp.cos(phi / 3), sp.Rational(1, 2) + sp.cos(phi / 3 - sp.pi / 3))

# Section 4.2: the characteristic equation det(J^-1 - lambda I) = 0 "rewritten as" this polynomial = 0,
# and its roots lambda_1 = 1 + 2 chi, lambda_{2,3} = 1 - chi
EQ12_CHARPOLY = lam**3 - 3 * lam**2 + 3 * (1 - chi**2) * lam - (1 - chi) ** 2 * (2 * chi + 1)
EQ12_EIGENVALUES = (1 + 2 * chi, 1 - chi, 1 - chi)

# eq. (13): the Q-axis condition number, as (expression, open-or-half-open interval of chi) pieces,
# and its inverses chi_1 = -(delta - 1)/(2 delta + 1), chi_2 = (delta - 1)/(delta + 2)
EQ13 = (
    (1 + 3 * chi / (1 - chi), sp.Interval.open(0, 1)),
    (1 - 3 * chi / (1 + 2 * chi), sp.Interval.Lopen(sp.Rational(-1, 2), 0)),
)
EQ13_INVERSES = (-(delta - 1) / (2 * delta + 1), (delta - 1) / (delta + 2))

# Section 4.3: eigenvector of lambda_1 = 1 + 2 chi along the Q-axis; those of lambda_{2,3} perpendicular to it
EQ15_AXIS = sp.Matrix([1, 1, 1])

# eq. (16): the admissible range [chi_1, chi_2] for lambda_min <= lambda(rho, e) <= lambda_max
EQ16 = (
    sp.Max(1 - lam_max, (lam_min - 1) / 2),
    sp.Min(1 - lam_min, (lam_max - 1) / 2),
)
