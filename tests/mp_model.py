"""A second, tiny implementation of the Orthoglide model at mpmath precision, written from eq. (1) only.

Used as the independent reference for the constants: the direct kinematics by Newton's method
on eq. (1) started at the isotropic point (which stays on its assembly mode), the inverse
Jacobian from differentiating eq. (1) by hand, and mpmath's SVD.
"""

import mpmath


def direct_kinematics(rho):
    """p solving (p - rho_i e_i)^2 = 1 for i = x, y, z, on the isotropic point's assembly mode."""
    rho = [mpmath.mpf(r) for r in rho]

    def residual(x, y, z):
        p = (x, y, z)
        return [sum(((p[j] - rho[i]) if j == i else p[j]) ** 2 for j in range(3)) - 1 for i in range(3)]

    # continuation from the isotropic point p = 0, rho = (1, 1, 1): Newton steps along the segment keep the branch
    p = [mpmath.mpf(0)] * 3
    target = rho
    for k in range(1, 9):
        rho = [1 + (t - 1) * mpmath.mpf(k) / 8 for t in target]
        p = list(mpmath.findroot(residual, p))
    return p


def singular_values(rho):
    """Singular values of J^-1 (descending) at joint values rho: row i of J^-1 is (p - rho_i e_i)/(p_i - rho_i)."""
    p = direct_kinematics(rho)
    rows = []
    for i in range(3):
        bar = [p[j] - (rho[i] if j == i else 0) for j in range(3)]
        rows.append([b / bar[i] for b in bar])
    return sorted(mpmath.svd_r(mpmath.matrix(rows), compute_uv=False), reverse=True)


def r_point(rho):
    """Joint values of the edge point R (p = (a, a, 0)) with rho_x = rho_y = rho."""
    a = (rho - mpmath.sqrt(2 - rho**2)) / 2  # solves (a - rho)^2 + a^2 = 1 through a = 0 at rho = 1
    return (rho, rho, mpmath.sqrt(1 - 2 * a**2))


def s_point(rho):
    """Joint values of the face point S (p = (a, 0, 0)) with rho_x = rho."""
    a = rho - 1
    return (rho, mpmath.sqrt(1 - a**2), mpmath.sqrt(1 - a**2))
