"""Which bound a design or a Q-axis segment reaches, and where: the expectations of the tests that assert a
result is tight at the right end (not merely at one of its ends).

On the Q-axis the transmission factors are 1/(1 + 2chi) (along the axis) and 1/(1 - chi) (across it), the
reciprocals of the eigenvalues of Section 4.2. At Q+ (chi1 < 0) the smallest is 1/(1 - chi1) and the largest
1/(1 + 2chi1); at Q- (chi2 > 0) the smallest is 1/(1 + 2chi2) and the largest 1/(1 - chi2).
"""


def qaxis_binding(lam_min, lam_max):
    """{"+": "min" or "max", "-": ...}: the bound of [lam_min, lam_max] that fixes Q+ and Q-.

    Q+: 1/(1 - chi1) >= lam_min gives chi1 >= 1 - 1/lam_min and 1/(1 + 2chi1) <= lam_max gives chi1 >= (1/lam_max - 1)/2;
    the larger fixes chi1. Q-: chi2 <= (1/lam_min - 1)/2 (the smallest factor) and chi2 <= 1 - 1/lam_max (the largest);
    the smaller fixes chi2.
    """
    plus = "min" if 1 - 1 / lam_min > (1 / lam_max - 1) / 2 else "max"
    minus = "min" if (1 / lam_min - 1) / 2 < 1 - 1 / lam_max else "max"
    return {"+": plus, "-": minus}


def strategy1_cube_range(mu):
    """(smallest, largest) factor over strategy 1's cube for the bounds [mu, 1/mu] (Proposition 1: at its vertices Q+, Q-).

    Q+: chi1 = (mu - 1)/2, its largest factor 1/mu. Q-: chi2 = (1/mu - 1)/2 for mu >= 1/2, its smallest factor mu;
    below 1/2, chi2 = 1 - mu, its largest factor 1/mu and its smallest 1/(3 - 2mu), above mu and below 2/(3 - mu),
    the smallest factor at Q+.
    """
    return (mu if mu >= 0.5 else 1 / (3 - 2 * mu)), 1 / mu
