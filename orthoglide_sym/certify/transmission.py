"""Proposition 1 and the Corollary by branch and bound over boxes of (mu, t)."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from ..errors import InputError
from ..validate import callback, exact, integer, one_of, show
from . import matrices as mx
from .balls import ball, load_flint
from .boxes import DIMENSION
from .constants import enclose_constants

BOX_PREC = 53  # bits for the boxes: rigour does not depend on it, only tightness
KINDS = ("prop1", "corollary")
MU_RANGE = (Fraction(3, 10), Fraction(19, 20))
MU_CELLS = 13  # initial cells of the mu range (cut at mu = 1/2 where chi2 changes branch)
MAX_DEPTH = 12  # bisections below a cell: the smallest box allowed
MAX_DEPTH_LIMIT, MAX_CELLS = 24, 1000  # accepted max_depth and cells (the work grows like 2^depth per cell)
EPSILON = Fraction(1, 20)  # relaxation (1 - eps) tried on the undecided boxes at the smallest size
MU_WEIGHT = 4  # a box's mu side counts this many times its width when choosing the side to bisect: p moves fast with mu


def cube(kind: str, m: Any, branch: str) -> tuple[Any, Any]:
    """(p_min, p_max) of the cube for the symmetric bounds [mu, 1/mu], mu in the ball (or series) m.

    prop1: vertices Q+, Q- of the Q-axis technique, chi1 = (mu - 1)/2, chi2 = min(1 - mu, (1/mu - 1)/2)
    (`branch` "upper" for mu >= 1/2, else "lower"). corollary: vertices Q*+, Q- of strategy 3, p_max =
    rho(Q+) - 1 (eq. 36a), p_min = the Q coordinate at rho_min = max(Q- bound, R- bound) of (36b)
    (`branch` "Q-" for mu >= mu*, "R-" below, "max" on the sliver enclosing mu*).
    Generated: prop1_upper_cube, prop1_lower_cube, corollary_q_cube, corollary_r_cube.
    """
    g = mx.generated()
    if kind == "prop1":
        return g.prop1_upper_cube(m) if branch == "upper" else g.prop1_lower_cube(m)  # type: ignore[no-any-return]
    if branch == "max":  # the Q coordinate (17) increases with rho: the larger bound gives the larger p_min
        (q_min, p_max), (r_min, _) = g.corollary_q_cube(m), g.corollary_r_cube(m)
        return q_min.max(r_min), p_max
    return g.corollary_q_cube(m) if branch == "Q-" else g.corollary_r_cube(m)  # type: ignore[no-any-return]


def gram(p: tuple[Any, Any, Any]) -> Any:
    """M = J^-1 J^-T at p (generated gram_from_point), or None where it is not finite (a serial singularity in the ball)."""
    try:
        m = mx.gram_cartesian(p)
    except (ValueError, ZeroDivisionError):  # a series denominator whose enclosure holds 0
        return None
    entries = [e if isinstance(e, load_flint().arb) else e.coeffs()[0] for row in m for e in row]
    return m if all(e.is_finite() for e in entries) else None


def _minors(b: list[list[Any]]) -> tuple[Any, Any, Any]:
    """Leading principal minors of the symmetric 3x3 b."""
    d2 = b[0][0] * b[1][1] - b[0][1] * b[0][1]
    d3 = (
        b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[1][2])
        - b[0][1] * (b[0][1] * b[2][2] - b[1][2] * b[0][2])
        + b[0][2] * (b[0][1] * b[1][2] - b[1][1] * b[0][2])
    )
    return b[0][0], d2, d3


def _shifted(m: list[list[Any]], c: Any, sign: int) -> list[list[Any]]:
    """sign (M - c I)."""
    return [[sign * (m[i][j] - (c if i == j else 0)) for j in range(3)] for i in range(3)]


def within(m: list[list[Any]], low: Any, high: Any) -> str:
    """'yes' if all singular values of J^-1 lie in (low, high) for every matrix of the ball matrix M (Sylvester on
    M - low^2 I and high^2 I - M), 'no' if some leading minor is certainly negative (not for a box: only for a point), else '?'."""
    lo_minors = _minors(_shifted(m, low * low, 1))
    hi_minors = _minors(_shifted(m, high * high, -1))
    if all(d > 0 for d in lo_minors + hi_minors):
        return "yes"
    if any(d < 0 for d in lo_minors + hi_minors):
        return "no"
    return "?"


@dataclass
class BoxReport:
    """Outcome of a branch and bound over (mu, t) boxes."""

    kind: str
    mu_range: tuple[Fraction, Fraction]
    factor: Fraction  # the bounds checked are [factor mu, 1/(factor mu)]: 1 for the statement itself
    max_depth: int
    certified: int = 0
    relaxed: list[list[str]] = field(default_factory=list)  # boxes certified only with the bounds relaxed by (1 - eps)
    undecided: list[list[str]] = field(default_factory=list)
    refuted: list[list[str]] = field(default_factory=list)  # boxes whose centre violates the bounds
    processed: int = 0
    deepest: int = 0
    seconds: float = 0.0
    near: dict[str, int] = field(default_factory=dict)  # boxes not certified at the smallest size, by the nearest cube vertex in t

    @property
    def holds(self) -> bool:
        return not (self.relaxed or self.undecided or self.refuted)

    def summary(self) -> str:
        """One paragraph of prose: what was proved, what was not, by nearest vertex."""
        lo, hi = self.mu_range
        name = {"prop1": "Proposition 1", "corollary": "the Corollary"}[self.kind]
        bounds = "[mu, 1/mu]" if self.factor == 1 else f"[{self.factor} mu, 1/({self.factor} mu)]"
        near = ", ".join(f"{VERTEX_NAMES.get(v, 't = ' + v)} {n}" for v, n in sorted(self.near.items(), key=lambda kv: -kv[1]))
        return (
            f"{name} (transmission factors in {bounds} over its cube) for mu in [{lo}, {hi}]: {plural(self.certified, 'box')} proved, "
            f"{plural(len(self.relaxed), 'box')} proved only with the bounds relaxed by the factor 1 - {EPSILON}, "
            f"{plural(len(self.undecided), 'box')} undecided (neither proved nor refuted), {plural(len(self.refuted), 'box')} refuted; "
            f"{plural(self.processed, 'box')} processed, to depth {self.deepest} of {self.max_depth}"
            + (f"; the boxes not proved lie nearest to {near}" if near else "")
            + f" ({self.seconds:.1f} s)."
        )

    def as_dict(self) -> dict[str, Any]:
        """Deterministic content (no timing)."""
        return {
            "kind": self.kind,
            "mu_range": [str(v) for v in self.mu_range],
            "factor": str(self.factor),
            "epsilon": str(EPSILON),
            "max_depth": self.max_depth,
            "mu_cells": MU_CELLS,
            "boxes_processed": self.processed,
            "depth": self.deepest,
            "certified": self.certified,
            "relaxed": self.relaxed,
            "undecided": self.undecided,
            "refuted": self.refuted,
            "uncertified_by_nearest_vertex": self.near,
            "holds": self.holds,
        }


Box = tuple[Fraction, Fraction, tuple[Fraction, ...], tuple[Fraction, ...]]
VERTEX_NAMES = {"000": "Q- (t = 000)", "111": "Q+ (t = 111)"}


def plural(n: int, word: str) -> str:
    """'1 box', '2 boxes', 'no box'."""
    if n == 0:
        return f"no {word}"
    return f"{n} {word}" if n == 1 else f"{n} {word}es" if word.endswith("x") else f"{n} {word}s"


def _describe(box: Box) -> list[str]:
    mlo, mhi, tlo, thi = box
    return [f"mu [{float(mlo):.6g}, {float(mhi):.6g}]"] + [f"t [{float(a):.4g}, {float(b):.4g}]" for a, b in zip(tlo, thi)]


def _minors_at(kind: str, m: Any, t: tuple[Any, Any, Any], factor: Any, branch: str) -> tuple[Any, ...] | None:
    """Leading minors of M - (factor mu)^2 I and (factor mu)^-2 I - M at mu = m (a ball or a series in mu), p of t."""
    p_min, p_max = cube(kind, m, branch)
    g = gram(tuple(p_min + v * (p_max - p_min) for v in t))
    if g is None:
        return None
    low = m * factor
    return _minors(_shifted(g, low * low, 1)) + _minors(_shifted(g, 1 / (low * low), -1))


def _evaluate(kind: str, box: Box, factor: Fraction, branch: str) -> str:
    """'yes' if every minor is certainly positive over the box.

    Centred form in mu: d(mu, t) in d(mu_c, T) + d'(Mu, T) [-h, h] (d' by series), which keeps the
    correlation between the cube's mu and the bound's mu that plain interval evaluation loses; the
    plain enclosure d(Mu, T) is intersected with it.
    """
    flint = load_flint()
    mlo, mhi, tlo, thi = box
    f = flint.arb(flint.fmpq(factor.numerator, factor.denominator))
    t = tuple(ball(a, b) for a, b in zip(tlo, thi))
    mu = ball(mlo, mhi)
    plain = _minors_at(kind, mu, t, f, branch)
    if plain is None:
        return "?"
    if all(d > 0 for d in plain):
        return "yes"
    if branch == "max":
        return "?"
    centre = (mlo + mhi) / 2
    at_centre = _minors_at(kind, ball(centre, centre), t, f, branch)
    try:
        slopes = _minors_at(kind, flint.arb_series([mu, 1], prec=2), t, f, branch)
    except ValueError:  # flint: a series denominator whose enclosure holds 0 (wide boxes, found at small mu)
        return "?"
    if at_centre is None or slopes is None:
        return "?"
    h = ball(-(mhi - mlo) / 2, (mhi - mlo) / 2)
    return "yes" if all(c + s.coeffs()[1] * h > 0 for c, s in zip(at_centre, slopes)) else "?"


def _refuted(kind: str, box: Box, factor: Fraction, branch: str) -> bool:
    """Does the centre of the box (or a vertex Q+, Q- it touches), at the box's middle mu, certainly violate the bounds?"""
    flint = load_flint()
    mlo, mhi, tlo, thi = box
    mid = (mlo + mhi) / 2
    f = flint.arb(flint.fmpq(factor.numerator, factor.denominator))
    points = [tuple((a + b) / 2 for a, b in zip(tlo, thi))] + [c for c in ((0, 0, 0), (1, 1, 1)) if all(a <= v <= b for v, a, b in zip(c, tlo, thi))]
    for t in points:
        minors = _minors_at(kind, ball(mid, mid), tuple(ball(Fraction(v), Fraction(v)) for v in t), f, branch)
        if minors is not None and any(d < 0 for d in minors):
            return True
    return False


def _nearest_vertex(box: Box) -> str:
    """The cube vertex nearest the box centre, as t = (0/1, 0/1, 0/1): "111" is Q+, "000" is Q-."""
    _, _, tlo, thi = box
    return "".join("1" if a + b > 1 else "0" for a, b in zip(tlo, thi))


def _split(box: Box) -> tuple[Box, Box]:
    """Bisect the widest side (mu counted four times its width: p moves fast with mu)."""
    mlo, mhi, tlo, thi = box
    widths = [MU_WEIGHT * (mhi - mlo)] + [b - a for a, b in zip(tlo, thi)]
    k = max(range(4), key=lambda i: widths[i])
    if k == 0:
        mid = (mlo + mhi) / 2
        return (mlo, mid, tlo, thi), (mid, mhi, tlo, thi)
    i = k - 1
    mid = (tlo[i] + thi[i]) / 2
    return (mlo, mhi, tlo, thi[:i] + (mid,) + thi[i + 1 :]), (mlo, mhi, tlo[:i] + (mid,) + tlo[i + 1 :], thi)


def _fundamental(box: Box) -> bool:
    """Does the box meet t_x <= t_y <= t_z (the permutation-symmetric cube's fundamental domain)?"""
    _, _, tlo, thi = box
    return tlo[0] <= thi[1] and tlo[1] <= thi[2]


def _cells(kind: str, mu_range: tuple[Fraction, Fraction], cells: int) -> list[tuple[Fraction, Fraction, str]]:
    """Cells (a, b, branch) of the mu range: equal parts, cut where the cube's formula changes branch
    (mu = 1/2 for prop1; the certified enclosure of mu* for the corollary, whose sliver uses the plain max)."""
    lo, hi = mu_range
    cuts = {lo + (hi - lo) * k / cells for k in range(cells + 1)}
    if kind == "prop1":
        cuts |= {Fraction(1, 2)} & {c for c in [Fraction(1, 2)] if lo < c < hi}
        return [(a, b, "upper" if a >= Fraction(1, 2) else "lower") for a, b in _pairs(sorted(cuts))]
    star = enclose_constants()["mu_star"]
    s_lo, s_hi = Fraction(star.lower), Fraction(star.upper)
    cuts |= {c for c in (s_lo, s_hi) if lo < c < hi}
    return [(a, b, "Q-" if a >= s_hi else "R-" if b <= s_lo else "max") for a, b in _pairs(sorted(cuts))]


def _pairs(cuts: list[Fraction]) -> list[tuple[Fraction, Fraction]]:
    return list(zip(cuts, cuts[1:]))


def certify_transmission(
    kind: str,
    mu_range: tuple[Fraction, Fraction] = MU_RANGE,
    *,
    factor: Fraction = Fraction(1),
    max_depth: int = MAX_DEPTH,
    cells: int = MU_CELLS,
    progress: Callable[[float, float, str], None] | None = None,
) -> BoxReport:
    """Branch and bound: transmission factors within [factor mu, 1/(factor mu)] over the cube of `kind` for mu in mu_range.

    Boxes undecided at `max_depth` are tried with the bounds relaxed by (1 - EPSILON); those that
    still fail, and boxes whose centre violates the bounds (refuted), are listed.
    """
    one_of("kind", kind, KINDS)
    if not isinstance(mu_range, (tuple, list)) or len(mu_range) != 2:
        raise InputError(f"mu_range must be a pair (mu_min, mu_max), got {show(mu_range)}")
    lo, hi = exact("mu_range[0]", mu_range[0]), exact("mu_range[1]", mu_range[1])
    if not 0 < lo < hi < 1:
        raise InputError(f"mu_range must satisfy 0 < mu_min < mu_max < 1, got [{show(lo)}, {show(hi)}]")
    mu_range = (lo, hi)
    factor = exact("factor", factor)
    if not 0 < factor * hi < 1:
        raise InputError(f"factor must be positive with factor * mu_max < 1, got {show(factor)}")
    max_depth = integer("max_depth", max_depth, 0, MAX_DEPTH_LIMIT)
    cells = integer("cells", cells, 1, MAX_CELLS)
    progress = callback("progress", progress)
    flint = load_flint()
    old = flint.ctx.prec
    flint.ctx.prec = BOX_PREC
    report = BoxReport(kind, mu_range, factor, max_depth)
    start = time.perf_counter()
    try:
        parts = _cells(kind, mu_range, cells)
        total = hi - lo
        done = Fraction(0)
        for a, b, branch in parts:
            stack: list[tuple[Box, int]] = [((a, b, (Fraction(0),) * DIMENSION, (Fraction(1),) * DIMENSION), 0)]
            while stack:
                box, depth = stack.pop()
                report.processed += 1
                report.deepest = max(report.deepest, depth)
                outcome = _evaluate(kind, box, factor, branch)
                if outcome == "yes":
                    report.certified += 1
                elif _refuted(kind, box, factor, branch):
                    report.refuted.append(_describe(box))
                elif depth >= max_depth:
                    vertex = _nearest_vertex(box)
                    report.near[vertex] = report.near.get(vertex, 0) + 1
                    relaxed = _evaluate(kind, box, factor * (1 - EPSILON), branch) == "yes"
                    (report.relaxed if relaxed else report.undecided).append(_describe(box))
                else:
                    stack.extend((half, depth + 1) for half in _split(box) if _fundamental(half))
            done += b - a
            if progress is not None:
                progress(float(done), float(total), f"{report.processed} boxes")
    finally:
        flint.ctx.prec = old
    report.seconds = time.perf_counter() - start
    return report
