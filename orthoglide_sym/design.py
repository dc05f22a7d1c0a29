"""The three design strategies of Table 3 (Sections 5.3 and 6): link length and joint limits for a cube.

Stage (i) works on the unit manipulator (L = 1): the Q-axis technique of Section 4 gives the
vertices Q+, Q-, and each strategy turns them into joint limits and a cube; stage (ii)
scales everything by L = C / (p_max - p_min), the cube edge over the normalised edge (the
paper writes c/delta_rho, which does not reproduce its own Table 4: claim sec6-scaling).
The transmission ranges reported are searched over the actual workspaces (`extremes`),
never taken from the closed forms.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from . import criteria
from .criteria import Criterion
from .errors import InfeasibleDesignError
from .extremes import Box, extreme
from .generated import critical_points as _cp
from .generated import global_indices as _gi
from .indices import is_singular
from .qaxis import limits_for
from .render import table_html
from .validate import MAX_LENGTH, integer, length

__all__ = ["design", "criterion", "Design", "StrategyDesign", "Criterion", "STRATEGIES"]

STRATEGIES = (1, 2, 3)
BISECTION_STEPS = 40
SPEC_TOLERANCE = 1e-9


def meets(spec: Criterion, box: Box) -> bool:
    """Does the whole box (W_rho or W_p) meet the specification?"""
    if box.coordinates == "joint" and is_singular(box):
        return False
    ok = True
    if spec.low is not None:
        ok &= extreme(box, spec.index, "min").value >= spec.low * (1 - SPEC_TOLERANCE)
    if ok and spec.high is not None:
        ok &= extreme(box, spec.index, "max").value <= spec.high * (1 + SPEC_TOLERANCE)
    return bool(ok)


def criterion(**given: Any) -> Criterion:
    """Exactly one specification (`criteria.criterion`), checked to leave a Q-axis segment in double precision."""
    spec = criteria.criterion(**given)
    limits_for(spec)
    return spec


# ------------------------------------------------------------------------------------------- geometry


def cube_joint_range(p_min: float, p_max: float) -> tuple[float, float]:
    """Joint values spanned by the cube [p_min, p_max]^3 (p_min <= 0 <= p_max), eq. (39) generalised.

    The smallest, p_min + sqrt(1 - 2 max(p_min^2, p_max^2)), is at a vertex next to Q-; the largest,
    p_max + 1, at the face point S+ of the cube (the other two coordinates 0).
    """
    m = max(p_min**2, p_max**2)
    return p_min + float(np.sqrt(1.0 - 2.0 * m)), p_max + 1.0


def largest_cube(rho_min: float, rho_max: float) -> tuple[float, float]:
    """The largest cube inside W_rho (Proposition 2): p_max = rho_max - 1 and the smallest p_min it allows.

    With |p_min| >= p_max the binding vertex is Q-, p_min = p(Q-) of eq. (17); otherwise the vertex
    (p_min, p_max, p_max) binds, p_min = rho_min - sqrt(1 - 2 p_max^2).
    """
    p_max = rho_max - 1.0
    p_min = float(_cp.q_point_coordinate(rho_min))
    if -p_min < p_max:
        p_min = rho_min - float(np.sqrt(1.0 - 2.0 * p_max**2))
    return p_min, p_max


def bisect_monotone(ok: Callable[[float], bool], bad: float, good: float) -> float:
    """The point of [bad, good] closest to `bad` where ok holds, assuming ok is monotone along the segment."""
    for _ in range(BISECTION_STEPS):
        mid = (bad + good) / 2
        bad, good = (bad, mid) if ok(mid) else (mid, good)
    return good


def joint_space_limits(spec: Criterion, q: Any) -> tuple[float, float]:
    """Strategy 3, step (i): joint limits whose whole W_rho meets the specification.

    From the Q-axis limits, rho_min is raised (bisection: W_rho shrinks as rho_min grows) until W_rho
    meets it; if even rho_min -> 1 does not, rho_max is lowered likewise. For the symmetric transmission
    bounds this reproduces eq. (36), checked in the tests.
    """
    lo, hi = q.rho_min, q.rho_max
    if meets(spec, Box(lo, hi)):
        return lo, hi
    if not meets(spec, Box(1.0 - 1e-9, hi)):
        hi = bisect_monotone(lambda h: meets(spec, Box(1.0 - 1e-9, h)), hi, 1.0 + 1e-9)
    lo = bisect_monotone(lambda r: meets(spec, Box(r, hi)), lo, 1.0 - 1e-9)
    if not meets(spec, Box(lo, hi)):
        raise InfeasibleDesignError(f"{spec.names or spec.index}: no joint limits found whose whole workspace meets {spec.describe()}")
    return lo, hi


# ------------------------------------------------------------------------------------------- designs


@dataclass(frozen=True)
class StrategyDesign:
    """One row of Table 4 (lengths in the unit of the cube).

    rho_sum_max is the software limit rho_x + rho_y + rho_z <= rho_sum_max that makes a singular W_rho
    regular; it is None when W_rho is regular, and also when W_rho is singular and no such limit
    helps (strategy 1 with mu below ~0.2929).
    """

    strategy: int
    L: float
    rho_min: float
    rho_max: float
    delta_rho: float
    p_min: float
    p_max: float
    c_over_delta_rho: float
    mu_cube: tuple[float, float]
    mu_joint_space: tuple[float, float] | None
    joint_space_singular: bool
    rho_sum_max: float | None
    mu_joint_space_constrained: tuple[float, float] | None

    def as_dict(self) -> dict[str, Any]:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}


@dataclass(frozen=True)
class Design:
    cube: float
    spec: Criterion
    strategies: tuple[StrategyDesign, ...]

    def _repr_html_(self) -> str:
        """Jupyter's display: a table, one row per strategy (lengths in the unit of the cube)."""
        rows = [s.as_dict() for s in self.strategies]
        caption = f"Designs for a cube of edge {self.cube:g}, {self.spec.describe()} (lengths in the unit of the cube)"
        return table_html(caption, list(rows[0]), [list(r.values()) for r in rows])


def _range(box: Box, index: str = "transmission") -> tuple[float, float]:
    return (extreme(box, index, "min").value, extreme(box, index, "max").value)


def unit_limits(strategy: int, spec: Criterion) -> tuple[float, float, float, float, float | None]:
    """(rho_min, rho_max, p_min, p_max, rho_sum_max) of the unit manipulator, Table 3."""
    q = limits_for(spec)
    if strategy == 1:
        # cube with vertices Q+, Q-; joint limits widened to contain it, eq. (39)
        p_min, p_max = q.p_min, q.p_max
        rho_min, rho_max = cube_joint_range(p_min, p_max)
        # the software limit of Section 6 (the cube reaches 3 rho(Q+) at Q+); it removes the singularities only
        # for mu above ~0.2929 (tests): below, no limit on the joint sum helps and none is reported
        sum_max: float | None = 3.0 * q.rho_max
        if not is_singular(Box(rho_min, rho_max)) or is_singular(Box(rho_min, rho_max, rho_sum_max=sum_max)):
            sum_max = None
        return rho_min, rho_max, p_min, p_max, sum_max
    if strategy == 2:
        rho_min, rho_max = q.rho_min, q.rho_max
    elif spec.symmetric:
        mu = spec.low
        rho_min, rho_max = float(_gi.symmetric_rho_min(mu)), float(_gi.symmetric_rho_max(mu))  # eq. (36)
    else:
        rho_min, rho_max = joint_space_limits(spec, q)
    p_min, p_max = largest_cube(rho_min, rho_max)
    return rho_min, rho_max, p_min, p_max, None


def strategy_design(strategy: int, spec: Criterion, cube: float) -> StrategyDesign:
    rho_min, rho_max, p_min, p_max, sum_max = unit_limits(strategy, spec)
    if not (p_min < p_max and rho_min < rho_max):
        raise InfeasibleDesignError(
            f"{spec.names or spec.index} too tight for double precision ({spec.describe()}): strategy {strategy}'s unit cube has no edge"
        )
    L = cube / (p_max - p_min)  # stage (ii): scale so that the cube edge is `cube`
    if L > MAX_LENGTH:
        raise InfeasibleDesignError(f"strategy {strategy} needs L = {L:g} for this cube, beyond {MAX_LENGTH:g}: take a smaller cube")
    joint = Box(rho_min, rho_max)
    singular = is_singular(joint)
    constrained = Box(rho_min, rho_max, rho_sum_max=sum_max) if sum_max is not None else None
    return StrategyDesign(
        strategy=strategy,
        L=L,
        rho_min=rho_min * L,
        rho_max=rho_max * L,
        delta_rho=(rho_max - rho_min) * L,
        p_min=p_min * L,
        p_max=p_max * L,
        c_over_delta_rho=cube / ((rho_max - rho_min) * L),
        mu_cube=_range(Box(p_min, p_max, "cartesian")),
        mu_joint_space=None if singular else _range(joint),
        joint_space_singular=singular,
        rho_sum_max=None if sum_max is None else sum_max * L,
        mu_joint_space_constrained=None if constrained is None else _range(constrained),
    )


def design(cube: Any, *, strategy: Any = None, **spec: Any) -> Design:
    """Designs for a cube of edge `cube` and one specification (see `criterion`), one per strategy.

    `strategy` is 1, 2 or 3 (default: all three).
    """
    c = length("cube", cube)
    chosen = STRATEGIES if strategy is None else (integer("strategy", strategy, STRATEGIES[0], STRATEGIES[-1]),)
    s = criterion(**spec)
    return Design(c, s, tuple(strategy_design(k, s, c) for k in chosen))
