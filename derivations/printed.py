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
# ---- Section 5.1: critical points Q, R, S (eqs. 17-26); r is the joint limit rho_max or rho_min, L = 1
r = sp.symbols("r", positive=True)
sigma = sp.symbols("sigma")
EQ17 = (r - sp.sqrt(3 - 2 * r**2)) / 3  # p of Q+/Q- (p1 with r = rho_max, p2 with r = rho_min)
EQ18 = sp.Matrix([[1, chi, 0], [chi, 1, 0], [chi / sp.sqrt(1 - chi**2), chi / sp.sqrt(1 - chi**2), 1]])
EQ18_CHI = "-p/sqrt(1 - p^2)"  # chi of R and S points, in their Cartesian coordinate p
EQ19 = (r - sp.sqrt(2 - r**2)) / 2  # p of R+/R-
EQ20 = (r**2 * (2 - r**2)) ** sp.Rational(1, 4)  # rho_1 (R+) / rho_2 (R-)
EQ20_RANGES = {"R+": "(1, rho_max)", "R-": "(rho_min, 1)"}
_k = (chi + chi**2) / sp.sqrt(1 - chi**2)
EQ21 = sp.Matrix([[1 + chi**2, 2 * chi, _k], [2 * chi, 1 + chi**2, _k], [_k, _k, (1 + chi**2) / (1 - chi**2)]])
EQ21_LABEL = "(J J^T)^-1"
EQ22_A = (1 + chi) ** 2 + (1 + chi**2) / (1 - chi**2)
EQ22_B = (1 + chi) ** 2
EQ22_CHARPOLY = (sigma - (1 - chi) ** 2) * (sigma**2 - EQ22_A * sigma + EQ22_B)
EQ22 = (1 - chi, sp.sqrt((EQ22_A + sp.sqrt(EQ22_A**2 - 4 * EQ22_B)) / 2), sp.sqrt((EQ22_A - sp.sqrt(EQ22_A**2 - 4 * EQ22_B)) / 2))
EQ23 = sp.Matrix([[1, 0, 0], [chi, 1, 0], [chi, 0, 1]])
EQ23_P = r - 1  # p of S+/S-
EQ24 = sp.sqrt(r * (2 - r))  # rho_1 (S+) / rho_2 (S-)
EQ24_RANGES = {"S+": "[1, rho_max]", "S-": "[rho_min, 1]"}
EQ25 = sp.Matrix([[2 + chi**2, chi, chi], [chi, 1, 0], [chi, 0, 1]])
EQ25_LABEL = "(J J^T)^-1"
EQ26_CHARPOLY = (sigma - 1) * (sigma**2 - 2 * (1 + chi**2) * sigma + 1)
EQ26 = (sp.Integer(1), sp.sqrt((1 + chi**2) + chi * sp.sqrt(2 + chi**2)), sp.sqrt((1 + chi**2) - chi * sp.sqrt(2 + chi**2)))

# ---- Section 5.2: global performance indices (eqs. 27-36), unit manipulator; mu is the symmetric bound
mu = sp.symbols("mu", positive=True)
rho_min, rho_max = sp.symbols("rho_min rho_max", positive=True)
EQ27_REGIONS = {"S-": "]0, rho_SR]", "R-": "]rho_SR, rho_RQ]", "Q-": "]rho_RQ, phi_QQ(rho_max)]", "Q+": "]phi_QQ(rho_max), 1["}
EQ27_SUBSCRIPTS = {"S-": 2, "R-": 2, "Q-": 2, "Q+": 1}  # lambda_k of (27): mu_min = 1/lambda_k at that point
EQ27_CONSTANTS = {"rho_SR": "0.1093", "rho_RQ": "0.2240", "mu_min_at_rho_SR": "0.3232", "mu_min_at_rho_RQ": "0.4210"}
EQ28A = ((1 - chi) / sp.sqrt(1 + 2 * chi**2), (1 + 2 * chi) / sp.sqrt(1 + 8 * chi**2), (0, sp.Rational(1, 4)))  # (rho_min, rho_max, chi range)
EQ28B = 3 * (3 - 2 * rho_min**2) / ((9 - 2 * rho_min**2) - 4 * rho_min * sp.sqrt(3 - 2 * rho_min**2))  # rho_max^2
EQ28_ENDS = ((1, 1), (sp.sqrt(sp.Rational(1, 2)), sp.sqrt(sp.Rational(3, 2))))
EQ28_MU = (1 / (1 + 2 * chi), (1, sp.Rational(2, 3)))  # mu_min along the curve and its range
EQ29_POINTS = {"R-": 1, "Q+": 1}  # mu_max = 1/lambda_1 at R- (rho_max <= phi_RQ) and at Q+
EQ30A = ((1 + 2 * chi) / sp.sqrt(1 + 4 * chi**2), (1 - chi) / sp.sqrt(1 + 2 * chi**2), (-sp.Rational(1, 2), 0))  # (rho_min, rho_max, chi range)
EQ30B = 9 * (3 - 2 * rho_max**2) / ((15 - 2 * rho_max**2) - 4 * rho_max * sp.sqrt(3 - 2 * rho_max**2))  # rho_min^2
EQ30_ENDS = ((1, 1), (0, sp.sqrt(sp.Rational(3, 2))))
EQ30_MU = (1 / (1 + 2 * chi), (1, sp.oo))
CHI_Q = (1 - r * sp.sqrt(3 - 2 * r**2)) / (2 * r**2 - 1)  # text before (31), r = rho
CHI_R = (1 - r * sp.sqrt(2 - r**2)) / (r**2 - 1)  # text before (33)
RHO_R_OF_CHI = (1 - chi) / sp.sqrt(1 + chi**2)  # text before (30a)
EQ31 = {"Q-": sp.Rational(1, 3) + 2 * rho_min / (3 * sp.sqrt(3 - 2 * rho_min**2)), "Q+": sp.Rational(2, 3) + sp.sqrt(3 - 2 * rho_max**2) / (3 * rho_max)}
EQ32 = {"Q-": (3 * mu - 1) / sp.sqrt(6 * mu**2 - 4 * mu + 2), "Q+": 1 / sp.sqrt(3 * mu**2 - 4 * mu + 2)}  # mu = mu_min
EQ33 = {"Q+": sp.Rational(1, 3) + 2 * rho_max / (3 * sp.sqrt(3 - 2 * rho_max**2)), "R-": sp.Rational(1, 2) + sp.sqrt(2 - rho_min**2) / (2 * rho_min)}
EQ34 = {"R-": 1 / sp.sqrt(2 * mu**2 - 2 * mu + 1), "Q+": (3 * mu - 1) / sp.sqrt(6 * mu**2 - 4 * mu + 2)}  # mu = mu_max
EQ36A = (3 - mu) / sp.sqrt(2 * mu**2 - 4 * mu + 6)
EQ36B = {"Q-": (3 * mu - 1) / sp.sqrt(6 * mu**2 - 4 * mu + 2), "R-": mu / sp.sqrt(mu**2 - 2 * mu + 2)}
MU_STAR = {"mu_star": "0.5387", "rho_min_at_mu_star": "0.4892", "rho_max_at_mu_star": "1.1700"}

# ---- Section 5.3 and 6: the cube, the three strategies, the numeric example, Table 4, the prototype
EQ38 = {"Q+": (3 - mu) / sp.sqrt(2 * mu**2 - 4 * mu + 6), "Q-": (
    (3 * mu - 1) / sp.sqrt(6 * mu**2 - 4 * mu + 2), mu / sp.sqrt(2 * mu**2 - 4 * mu + 3))}  # rho(Q-) = max of the pair
EQ39 = "rho in [rho(Q-), p(Q+) + 1] with rho(Q-) = p_min + sqrt(1 - 2 p_min^2)"
STRATEGY1_THRESHOLD = 1 - sp.sqrt(sp.sqrt(sp.Rational(3, 2)) - 1)  # singularities in W_rho for mu <= this (~0.53)
STRATEGY2_THRESHOLD = "0.54"  # strategy 2: W_rho out of specification for mu < 0.54
# Table 3: (rho_min, rho_max, p_min, p_max) of each strategy in the vertices Q+, Q- of its step (i),
# and the remark's threshold on mu (strategy 3's remark has none)
rho_Qp, rho_Qm, p_Qp, p_Qm = sp.symbols("rho_Q+ rho_Q- p_Q+ p_Q-", real=True)
TABLE3 = {
    1: ((rho_Qm, 1 + p_Qp, p_Qm, p_Qp), "mu <= 0.53: singularities outside the cube"),
    2: ((rho_Qm, rho_Qp, p_Qm, rho_Qp - 1), "mu < 0.54: out of specification outside the cube"),
    3: ((rho_Qm, rho_Qp, p_Qm, rho_Qp - 1), None),
}
TABLE3_THRESHOLDS = {1: "0.53", 2: "0.54"}
SEC6_MU = sp.Rational(1, 2)  # the numeric example: c = 1, 0.5 <= mu <= 2.0
SEC6 = {  # name: (interval, width, mu range) as printed; None where not printed
    "J-Space0": (("0.4082", "1.1785"), "0.7703", ("0.50", "2.16")),
    "C-Space0": (("-0.4082", "0.2357"), "0.6440", ("0.50", "2.00")),
    "J-Space1": (("0.4082", "1.2357"), "0.8275", ("0.50", "inf")),
    "C-Space2": (("-0.4082", "0.1785"), "0.5868", ("0.50", "2.00")),
    "J-Space3": (("0.4472", "1.1785"), "0.7313", ("0.52", "2.00")),
    "C-Space3": (("-0.3884", "0.1785"), "0.5669", ("0.52", "1.87")),
}
SEC6_SOFTWARE_LIMIT = ("3 rho(Q+)", ("0.50", "2.16"))  # strategy 1: rho_x + rho_y + rho_z <= 3 rho(Q+) restores [0.50, 2.16]
SEC6_ETA = ("c/delta_rho", ("1.553", "1.704", "1.764"))  # the stated scaling rule and its printed values
TABLE4 = {  # strategy: L, rho_min, rho_max, delta_rho, c/delta_rho, mu(W_p), mu(W_rho) (None: "singularity")
    1: ("1.553", "0.634", "1.919", "1.285", "0.7782", ("0.500", "2.000"), None),
    2: ("1.704", "0.696", "2.009", "1.313", "0.7618", ("0.500", "2.000"), ("0.500", "2.158")),
    3: ("1.764", "0.789", "2.079", "1.290", "0.7752", ("0.518", "1.869"), ("0.518", "2.000")),
}
PROTOTYPE = {"cube": 200, "L": ("310.6", "340.9", "352.8"), "rho_min": "126.8", "rho_max": "383.8", "3rho_Q": "1098.1",
             "mu_cube": ("0.50", "2.00"), "mu_outside": ("0.50", "2.16")}
SEC6_SHORTER = "0.12"  # strategy 1 links about 12% shorter than strategy 3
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
