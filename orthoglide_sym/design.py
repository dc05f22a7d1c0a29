"""The three design strategies of Table 3 (Sections 5.3 and 6): link length and joint limits for a cube.

Stage (i) works on the unit manipulator (L = 1): the Q-axis technique of Section 4 gives the
vertices Q+, Q-, and each strategy turns them into joint limits and a cube; stage (ii)
scales everything by L = C / (p_max - p_min), the cube edge over the normalised edge (the
paper writes c/delta_rho, which does not reproduce its own Table 4: claim sec6-scaling).
The transmission ranges reported are searched over the actual workspaces (`extremes`),
never taken from the closed forms. `sweep` designs many cubes or specifications at once, every
search of all of them batched together.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from . import criteria
from .criteria import Criterion
from .errors import InfeasibleDesignError, InputError
from .extremes import Box, search
from .generated import global_indices as _gi
from .generated import strategies as _gs
from .indices import is_singular
from .qaxis import QAxisLimits, limits_for
from .render import table_html
from .sweeps import Scalar, Sweep, broadcast
from .validate import MAX_LENGTH, integer, label, length

__all__ = ["design", "sweep", "criterion", "Design", "StrategyDesign", "Criterion", "Sweep", "STRATEGIES"]

STRATEGIES = (1, 2, 3)
BISECTION_STEPS = 40
SPEC_TOLERANCE = 1e-9
LARGEST_UPPER_BOUND = 1e6
"""The largest upper transmission bound designed (mu >= 1e-6): toward the singularity strategy 1's cube search loses
accuracy (at mu_max = 1e6 its bound holds to 1e-10 relative, at 1e7 it is overshot by 2e-9)."""


def meets(pairs: Sequence[tuple[Criterion, Box]]) -> list[bool]:
    """Does each whole box (W_rho or W_p) meet its specification? All searched together."""
    ranges = search([(box, spec.index) for spec, box in pairs])
    return [
        not (box.coordinates == "joint" and is_singular(box)) and spec.holds(low.value, high.value, SPEC_TOLERANCE)
        for (spec, box), (low, high) in zip(pairs, ranges)
    ]


def criterion(**given: Any) -> Criterion:
    """Exactly one specification (`criteria.criterion`), checked to leave a Q-axis segment in double precision."""
    spec = criteria.criterion(**given)
    limits_for(spec)
    return spec


def bisect_monotone(ok: Callable[[float], bool], bad: float, good: float) -> float:
    """The point of [bad, good] closest to `bad` where ok holds, assuming ok is monotone along the segment."""
    return bisect_all(lambda mids: [ok(mids[0])], [bad], [good])[0]


def bisect_all(ok: Callable[[list[float]], list[bool]], bad: list[float], good: list[float]) -> list[float]:
    """`bisect_monotone` of many segments at once: ok(mids) tells, for one point of each segment, whether it holds."""
    for _ in range(BISECTION_STEPS):
        mids = [(b + g) / 2 for b, g in zip(bad, good)]
        holds = ok(mids)
        bad = [b if h else m for b, m, h in zip(bad, mids, holds)]
        good = [m if h else g for g, m, h in zip(good, mids, holds)]
    return good


def joint_space_limits(spec: Criterion, q: Any) -> tuple[float, float]:
    """Strategy 3, step (i): joint limits whose whole W_rho meets the specification.

    From the Q-axis limits, rho_min is raised (bisection: W_rho shrinks as rho_min grows) until W_rho
    meets it; if even rho_min -> 1 does not, rho_max is lowered likewise. For the symmetric transmission
    bounds this reproduces eq. (36), checked in the tests.
    """
    return joint_space_limits_all([spec], [q])[0]


def joint_space_limits_all(specs: Sequence[Criterion], qs: Sequence[QAxisLimits]) -> list[tuple[float, float]]:
    """`joint_space_limits` of many specifications, each bisection step searched for all of them together."""
    top = 1.0 - 1e-9
    lo, hi = [q.rho_min for q in qs], [q.rho_max for q in qs]
    todo = [i for i, ok in enumerate(meets([(s, Box(a, b)) for s, a, b in zip(specs, lo, hi)])) if not ok]
    lower = [i for i, ok in zip(todo, meets([(specs[i], Box(top, hi[i])) for i in todo])) if not ok]
    tops = bisect_all(lambda h: meets([(specs[i], Box(top, m)) for i, m in zip(lower, h)]), [hi[i] for i in lower], [1.0 + 1e-9] * len(lower))
    for i, h in zip(lower, tops):
        hi[i] = h
    lows = bisect_all(lambda r: meets([(specs[i], Box(m, hi[i])) for i, m in zip(todo, r)]), [lo[i] for i in todo], [top] * len(todo))
    for i, r in zip(todo, lows):
        lo[i] = r
    for i, ok in zip(todo, meets([(specs[i], Box(lo[i], hi[i])) for i in todo])):
        if not ok:
            raise InfeasibleDesignError(f"{specs[i].names or specs[i].index}: no joint limits found whose whole workspace meets {specs[i].describe()}")
    return list(zip(lo, hi))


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

    def to_dict(self) -> dict[str, Any]:
        """The fields, pairs as lists (JSON)."""
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}

    def record(self) -> dict[str, Scalar]:
        """The fields as one flat row: each range (low, high) as two columns NAME_min, NAME_max (None where singular)."""
        row: dict[str, Scalar] = {}
        for k, v in self.__dict__.items():
            if k.startswith("mu_"):
                row[f"{k}_min"], row[f"{k}_max"] = (None, None) if v is None else v
            else:
                row[k] = v
        return row


class Excess(NamedTuple):
    """A strategy whose W_rho (cut by its software limit, if it has one) leaves the specification: the
    extreme `value` of the specification's index there, past `bound` on the `side` "low" or "high"."""

    strategy: int
    side: str
    value: float
    bound: float
    software_limit: bool


@dataclass(frozen=True)
class Design:
    """The designs of one cube (edge `cube`, any unit) and one specification, one per strategy asked for."""

    cube: float
    spec: Criterion
    strategies: tuple[StrategyDesign, ...]

    def joint_space_excess(self) -> list[Excess]:
        """The strategies whose regular W_rho (cut by the software limit where there is one) leaves the bounds.

        Only the cube is designed to meet them (strategies 1 and 2); for the transmission factors the ranges
        are those reported, for the other indices they are searched here."""
        ranges = {s.strategy: s.mu_joint_space or s.mu_joint_space_constrained for s in self.strategies}
        regular = [s for s in self.strategies if ranges[s.strategy] is not None]
        if self.spec.index != "transmission":
            boxes = [Box(s.rho_min / s.L, s.rho_max / s.L, rho_sum_max=None if s.rho_sum_max is None else s.rho_sum_max / s.L) for s in regular]
            found = search([(b, self.spec.index) for b in boxes])
            ranges = {s.strategy: (low.value, high.value) for s, (low, high) in zip(regular, found)}
        excess = []
        for s in regular:
            low, high = ranges[s.strategy] or (np.nan, np.nan)
            limit = s.rho_sum_max is not None
            if self.spec.low is not None and low < self.spec.low * (1 - SPEC_TOLERANCE):
                excess.append(Excess(s.strategy, "low", low, self.spec.low, limit))
            if self.spec.high is not None and high > self.spec.high * (1 + SPEC_TOLERANCE):
                excess.append(Excess(s.strategy, "high", high, self.spec.high, limit))
        return excess

    def to_dict(self) -> dict[str, Any]:
        """{cube, the bounds (`Criterion.to_dict`), strategies: [StrategyDesign.to_dict(), ...]}."""
        return {"cube": self.cube, **self.spec.to_dict(), "strategies": [s.to_dict() for s in self.strategies]}

    def records(self) -> list[dict[str, Scalar]]:
        """One flat row a strategy: the cube, the bounds, then `StrategyDesign.record`."""
        return [{"cube": self.cube, **self.spec.to_dict(), **s.record()} for s in self.strategies]

    def _repr_html_(self) -> str:
        """Jupyter's display: `records` as a table, one row per strategy (lengths in the unit of the cube)."""
        rows = self.records()
        caption = f"Designs for a cube of edge {self.cube:g}, {self.spec.describe()} (lengths in the unit of the cube)"
        return table_html(caption, list(rows[0]), [list(r.values()) for r in rows])


class Unit(NamedTuple):
    """Stage (i) of one strategy: the unit manipulator's limits (L = 1), Table 3."""

    rho_min: float
    rho_max: float
    p_min: float
    p_max: float
    rho_sum_max: float | None  # strategy 1's software limit of Section 6, when W_rho is singular


def unit_limits(strategy: int, spec: Criterion) -> tuple[float, float, float, float, float | None]:
    """(rho_min, rho_max, p_min, p_max, rho_sum_max) of the unit manipulator, Table 3."""
    u = units([spec], (strategy,))[0][0]
    return u.rho_min, u.rho_max, u.p_min, u.p_max, u.rho_sum_max


def stage_one(strategy: int, spec: Criterion, q: QAxisLimits, joint_space: tuple[float, float] | None) -> Unit:
    """A strategy's unit limits from the Q-axis limits q (strategy 3 of general bounds: from `joint_space_limits`)."""
    if strategy == 1:
        # cube with vertices Q+, Q-; joint limits widened to the range it spans, eq. (39)
        p_min, p_max = q.p_min, q.p_max
        rho_min, rho_max = (float(v) for v in _gs.cube_joint_range(p_min, p_max))
        # the software limit of Section 6 (the joint sum at Q+), tried where W_rho is singular
        sum_max = float(_gs.software_joint_sum_limit(q.rho_max)) if is_singular(Box(rho_min, rho_max)) else None
        return Unit(rho_min, rho_max, p_min, p_max, sum_max)
    if strategy == 2:
        rho_min, rho_max = q.rho_min, q.rho_max
    elif spec.symmetric:
        mu = spec.low
        rho_min, rho_max = float(_gi.symmetric_rho_min(mu)), float(_gi.symmetric_rho_max(mu))  # eq. (36)
    else:
        assert joint_space is not None
        rho_min, rho_max = joint_space
    p_min, p_max = (float(v) for v in _gs.largest_cube(rho_min, rho_max))  # Proposition 2
    return Unit(rho_min, rho_max, p_min, p_max, None)


def units(specs: Sequence[Criterion], chosen: Sequence[int]) -> list[list[Unit]]:
    """Stage (i) of every chosen strategy for every specification, the searches of all of them together."""
    qs = [limits_for(s) for s in specs]
    general = [i for i, s in enumerate(specs) if 3 in chosen and not s.symmetric]
    joint = dict(zip(general, joint_space_limits_all([specs[i] for i in general], [qs[i] for i in general])))
    table = [[stage_one(k, s, q, joint.get(i)) for k in chosen] for i, (s, q) in enumerate(zip(specs, qs))]
    # the software limit removes the singularities only for mu above ~0.2929 (tests): below, no limit on the
    # joint sum helps and none is reported
    cut = [(i, j) for i, row in enumerate(table) for j, u in enumerate(row) if u.rho_sum_max is not None]
    margins = search([(Box(table[i][j].rho_min, table[i][j].rho_max, rho_sum_max=table[i][j].rho_sum_max), "assembly_margin") for i, j in cut])
    for (i, j), (low, _) in zip(cut, margins):
        if low.value <= 0:
            u = table[i][j]
            table[i][j] = Unit(u.rho_min, u.rho_max, u.p_min, u.p_max, None)
    for s, row in zip(specs, table):
        for k, u in zip(chosen, row):
            if not (u.p_min < u.p_max and u.rho_min < u.rho_max):
                raise InfeasibleDesignError(f"{s.names or s.index} too tight for double precision ({s.describe()}): strategy {k}'s unit cube has no edge")
    return table


class _Ranges(NamedTuple):
    """Transmission ranges of a unit design over its cube, its W_rho (None: singular) and its cut W_rho."""

    cube: tuple[float, float]
    joint: tuple[float, float] | None
    cut: tuple[float, float] | None


def ranges(table: Sequence[Sequence[Unit]]) -> list[list[_Ranges]]:
    """The transmission ranges of every unit design, all searched together (never from the closed forms)."""
    queries: list[tuple[Box, str]] = []
    for row in table:
        for u in row:
            queries.append((Box(u.p_min, u.p_max, "cartesian"), "transmission"))
            if not is_singular(Box(u.rho_min, u.rho_max)):
                queries.append((Box(u.rho_min, u.rho_max), "transmission"))
            if u.rho_sum_max is not None:
                queries.append((Box(u.rho_min, u.rho_max, rho_sum_max=u.rho_sum_max), "transmission"))
    found = iter((low.value, high.value) for low, high in search(queries))
    return [
        [_Ranges(next(found), None if is_singular(Box(u.rho_min, u.rho_max)) else next(found), None if u.rho_sum_max is None else next(found)) for u in row]
        for row in table
    ]


def scaled(strategy: int, u: Unit, r: _Ranges, cube: float) -> StrategyDesign:
    """Stage (ii): the unit design scaled by L = C / (p_max - p_min), so that the cube edge is `cube`."""
    L = cube / (u.p_max - u.p_min)
    if L > MAX_LENGTH:
        raise InfeasibleDesignError(f"strategy {strategy} needs L = {L:g} for this cube, beyond {MAX_LENGTH:g}: take a smaller {label('cube')}")
    return StrategyDesign(
        strategy=strategy,
        L=L,
        rho_min=u.rho_min * L,
        rho_max=u.rho_max * L,
        delta_rho=(u.rho_max - u.rho_min) * L,
        p_min=u.p_min * L,
        p_max=u.p_max * L,
        c_over_delta_rho=cube / ((u.rho_max - u.rho_min) * L),
        mu_cube=r.cube,
        mu_joint_space=r.joint,
        joint_space_singular=r.joint is None,
        rho_sum_max=None if u.rho_sum_max is None else u.rho_sum_max * L,
        mu_joint_space_constrained=r.cut,
    )


def designs(cubes: Sequence[float], specs: Sequence[Criterion], chosen: Sequence[int]) -> list[Design]:
    """The designs of checked cubes and specifications (pairs), in order; each distinct specification is designed once."""
    distinct = list(dict.fromkeys(specs))
    for spec in distinct:
        if spec.index == "transmission" and spec.high is not None and spec.high > LARGEST_UPPER_BOUND:
            raise InputError(f"{spec.names}: the upper transmission bound (1/mu, or mu_max) must be at most {LARGEST_UPPER_BOUND:g}, so mu at "
                             f"least {1 / LARGEST_UPPER_BOUND:g} (got {spec.high:.6g}); beyond it strategy 1's search no longer resolves "
                             f"the bound to {SPEC_TOLERANCE:g}")
    table = units(distinct, chosen)
    found = dict(zip(distinct, zip(table, ranges(table))))
    return [Design(c, s, tuple(scaled(k, u, r, c) for k, u, r in zip(chosen, *found[s]))) for c, s in zip(cubes, specs)]


def _strategies(strategy: Any) -> tuple[int, ...]:
    return STRATEGIES if strategy is None else (integer("strategy", strategy, STRATEGIES[0], STRATEGIES[-1]),)


def design(cube: Any, *, strategy: Any = None, **spec: Any) -> Design:
    """Designs for a cube of edge `cube` and one specification (see `criterion`), one per strategy.

    `strategy` is 1, 2 or 3 (default: all three).
    """
    c = length("cube", cube)
    chosen = _strategies(strategy)
    return designs([c], [criterion(**spec)], chosen)[0]


def sweep(cube: Any, *, strategy: Any = None, **spec: Any) -> Sweep[Design]:
    """`design` for many inputs: `cube` and the specification's values may each be a number or a sequence.

    Sequences of the same length are taken pairwise, a single value repeats: sweep(200, mu=[0.4, 0.5]),
    sweep([100, 200], mu=0.5), sweep(200, mu_min=[0.4, 0.5], mu_max=2). One Design per input, in order;
    `to_records()` gives one flat row per strategy of each.
    """
    n, lists = broadcast({"cube": cube, **spec})
    chosen = _strategies(strategy)
    cubes = [length("cube", c) for c in lists.pop("cube", [cube] * n)]
    specs = [criterion(**{k: v[i] for k, v in lists.items()}) for i in range(n)]
    return Sweep(designs(cubes, specs, chosen))
