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

# --- Fig. 3, Table 2 and Section 6 (workspace volumes, encoder offset) ---
# Numbers as printed; strings keep the printed precision (half a unit of the last digit is the
# printed rounding).
# Fig. 3 caption: the singularity-free workspace is "97.2% of the sphere volume".
FIG3_V0_FRACTION = "0.972"
# Table 2: dextrous workspace as a fraction of V0, by bounds (mu_min, mu_max) on the transmission factors.
TABLE2 = {
    (sp.Rational(1, 3), None): "0.84",
    (sp.Rational(1, 3), sp.Integer(3)): "0.67",
    (None, sp.Integer(3)): "0.72",
    (sp.Rational(1, 2), None): "0.51",
    (sp.Rational(1, 2), sp.Integer(2)): "0.40",
    (None, sp.Integer(2)): "0.52",
}
# Section 6: the prototype's cube transmission factors [min, max] with a joint encoder offset (mm).
SEC6_OFFSET_MU_CUBE = {5: ("0.50", "2.42"), 10: ("0.50", "3.42")}
