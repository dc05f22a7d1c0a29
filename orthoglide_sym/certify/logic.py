"""Three-valued outcomes of a rigorous test: proved, refuted, or undecided.

A test on balls never guesses: `PROVED` means the statement holds for every point the balls
contain, `REFUTED` that it fails at a point that was exhibited (a witness), and `UNDECIDED`
that the enclosures were too wide to tell. Undecided is not refuted.
"""

from __future__ import annotations

import enum
from typing import Any


class Outcome(enum.Enum):
    PROVED = "proved"
    REFUTED = "refuted"
    UNDECIDED = "undecided"

    def __bool__(self) -> bool:  # an Outcome is never used as a truth value by accident
        raise TypeError("an Outcome is three-valued: compare it with Outcome.PROVED")


def positive(x: Any) -> Outcome:
    """Is the ball x > 0? PROVED if every point of it is, REFUTED if every point is <= 0."""
    if x > 0:
        return Outcome.PROVED
    if x <= 0:
        return Outcome.REFUTED
    return Outcome.UNDECIDED


def all_of(outcomes: list[Outcome]) -> Outcome:
    """PROVED if every outcome is, REFUTED if one is, else UNDECIDED."""
    if any(o is Outcome.REFUTED for o in outcomes):
        return Outcome.REFUTED
    return Outcome.PROVED if all(o is Outcome.PROVED for o in outcomes) else Outcome.UNDECIDED
