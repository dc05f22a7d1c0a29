"""Named Hypothesis strategies for points of the Orthoglide's workspaces.

Anchors: the isotropic point p0 = 0 (rho0 = L), the sphere |p| = L, the parallel
singularity det J^-1 = 0 and the serial one (a bar orthogonal to its axis). `margin`
keeps samples that far (relative) from the singular surfaces.
"""

from __future__ import annotations

import numpy as np
from hypothesis import assume
from hypothesis import strategies as st
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

unit = st.floats(-1.0, 1.0, allow_nan=False)
link_lengths = st.floats(0.1, 10.0, allow_nan=False)


@st.composite
def workspace_points(draw, margin: float = 1e-3, L: float | None = None):
    """(p, rho, L): a point of the singularity-free workspace W0 (|p| < L, assembly mode m = -1),
    at least `margin` away from the serial and parallel singularities."""
    L = draw(link_lengths) if L is None else L
    p = np.array([draw(unit), draw(unit), draw(unit)]) * L
    assume(p @ p < (1 - margin) ** 2 * L**2)
    rho = np.array(gk.inverse_kinematics(*p, L, 1, 1, 1))
    assume(np.all(rho - p > margin * L))  # away from the serial singularity
    numerator = gj.parallel_singularity_numerator(*p, *rho)
    assume(numerator < -margin * L**3)  # m = -1 and away from det J^-1 = 0
    return p, rho, L


@st.composite
def branch_points(draw, margin: float = 1e-3):
    """(p, s, L): a point inside the cylinders C_L with any configuration index s in {+-1}^3.

    Half of the points are drawn from the first octant beyond the sphere (G_L), where all
    eight branches have positive joint values."""
    L = draw(link_lengths)
    octant = draw(st.booleans())
    p = np.array([draw(st.floats(0.3, 0.8) if octant else unit) for _ in range(3)]) * L
    radicand = L**2 - (p @ p - p**2)
    assume(np.all(radicand > margin * L**2))
    s = tuple(draw(st.sampled_from((1, -1))) for _ in range(3))
    return p, s, L


# Q-axis joint values rho = (k, k, k) with L = n (exact doubles): 3 n^2 - 2 k^2 = j makes the margin of eq. (4)
# 4 j / k^2, as small as 1/k^2 (a Pell equation: (n, k) -> (5n + 4k, 6n + 5k) keeps j), so that |det J^-1| at
# the exact solution of the doubles falls on either side of SINGULAR_TOLERANCE, or the doubles lie just outside R_L.
PELL = [
    (4381729054565, 5366500187406),  # j = 3
    (13949249426656, 17084271695059),  # j = 46
    (16722853955299, 20481229616783),  # j = 25
    (21104583009864, 25847729804189),  # j = 46
    (1003026435839, 1228451483164),  # j = -29: outside R_L by a margin of 1e-22
    (1445670959040, 1770578092804),  # j = -32
]
