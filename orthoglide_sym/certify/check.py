"""Re-verify the recorded certificates of Propositions 1-2 and the Corollary without searching.

`check_record(data)` runs, for each proposition section of a record written by
`orthoglide certify --record`, every leaf's named test again and checks that the leaves cover the
stated domain up to the stated symmetry. It returns the outcome per section: None when everything
holds, else a one-line description of the first failing or missing leaf.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from ..validate import show
from . import largest_cube, transmission
from .leaves import CertificateError

CHECKS: dict[str, Callable[[dict[str, Any]], str | None]] = {
    "prop1": lambda section: transmission.check("prop1", section),
    "corollary": lambda section: transmission.check("corollary", section),
    "prop2": largest_cube.check,
}


@dataclass(frozen=True)
class Checked:
    """The outcome of re-verifying one section."""

    name: str
    failure: str | None
    leaves: int
    mu_range: tuple[str, str]
    symmetry: str
    seconds: float


def _consistent(name: str, section: dict[str, Any]) -> str | None:
    """The record's own summary must claim a complete proof and count its leaves."""
    if section.get("undecided") or section.get("refuted") or section.get("holds") is not True:
        return f"{name}: the record itself lists undecided or refuted boxes (holds is not true)"
    if section.get("certified") != len(section.get("leaves", [])):
        return f"{name}: certified = {section.get('certified')!r} but {len(section.get('leaves', []))} leaves are listed"
    return None


def check_record(record: Any) -> list[Checked]:
    """Check every proposition section of the record, as read from its JSON file (CertificateError when it does not
    parse as one); stops at the first section that fails."""
    if not isinstance(record, dict):
        raise CertificateError(f"the record must be a JSON object, got {type(record).__name__}")
    missing = [name for name in CHECKS if name not in record]
    if missing:
        raise CertificateError(f"the record has no section {', '.join(missing)}")
    out = []
    for name, run in CHECKS.items():
        section = record[name]
        if not isinstance(section, dict):
            raise CertificateError(f"{name}: expected an object")
        if not isinstance(section.get("leaves"), list):
            raise CertificateError(f"{name}: leaves must be a list of boxes, got {show(section.get('leaves'))}")
        start = time.perf_counter()
        try:
            failure = _consistent(name, section) or run(section)
        except (ValueError, TypeError, KeyError, ArithmeticError) as exc:  # a hostile record: a reversed range, a wrong type
            raise CertificateError(f"{name}: the record is malformed ({show(str(exc))})") from None
        mu = section.get("mu_range", ["?", "?"])
        leaves = len(section.get("leaves", []))
        out.append(Checked(name, failure, leaves, (str(mu[0]), str(mu[-1])), str(section.get("symmetry", "")), time.perf_counter() - start))
        if failure is not None:
            break
    return out
