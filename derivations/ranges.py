"""The extremes over a whole box that the claims of Sections 5.3-6 rely on: the one place they come from.

A claim that states a range (mu over a joint box W_rho or a cube W_p, the joint values a cube spans,
the assembly margin of a cut joint box) takes it from here, never from the vertices or critical
points the paper names. Each extreme is an enclosure [lower, upper] with the point where it is
attained, and the range carries the method its claims record.

Today every enclosure comes from `numeric.search` over the whole box (double precision, so lower ==
upper == the best value found, method "numeric"). A certificate replaces it in `_enclose` alone:
look the box up among the enclosures recorded in derivations/certificates.json (read by `certified`)
and, when it is there, return its outward-rounded [lower, upper] with method "certified"; the claims
then check both ends against the printed roundings and record "certified" without other change.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

from . import numeric
from .claims import rounds_to
from .numeric import Box

SEARCH = (
    f"search over the whole box (double precision): {numeric.FACE_GRID}x{numeric.FACE_GRID} grids on two opposite faces "
    f"(the others by symmetry), an {numeric.INTERIOR_GRID}^3 interior grid and the plane of the cut, then a pattern search "
    f"from the {numeric.STARTS} best samples down to steps of {numeric.SMALLEST_STEP:g}"
)


@dataclass(frozen=True)
class Extreme:
    """An enclosure [lower, upper] of an extreme over the box, attained at `where`."""

    lower: float
    upper: float
    where: tuple[float, float, float]

    def rounds_to(self, printed: str) -> bool:
        """Do both ends of the enclosure round to the printed decimal string?"""
        return rounds_to(self.lower, printed) and rounds_to(self.upper, printed)

    def __float__(self) -> float:
        return (self.lower + self.upper) / 2


@dataclass(frozen=True)
class Range:
    """The smallest and the largest value of a quantity over a box, and how they were obtained."""

    low: Extreme
    high: Extreme
    method: str
    how: str


@cache
def _enclose(box: Box, quantity: str) -> Range:
    low, high = numeric.search(box, quantity)
    return Range(Extreme(low.value, low.value, low.where), Extreme(high.value, high.value, high.where), "numeric", SEARCH)


def transmission(box: Box) -> Range:
    """The smallest and the largest transmission factor over the box (reachable joint values only)."""
    return _enclose(box, "transmission")


def joint_values(cube: Box) -> Range:
    """The smallest and the largest joint value over a Cartesian cube, by (3)."""
    return _enclose(cube, "joints")


def assembly_margin(box: Box) -> Extreme:
    """The smallest assembly margin (B^2 - 4AC)/B^2 of (4) over a joint box: <= 0 iff the box meets the parallel singularity."""
    return _enclose(box, "margin").low
