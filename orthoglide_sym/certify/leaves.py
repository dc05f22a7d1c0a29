"""Certificates made of leaves: exact rational boxes, each closed by a named test, that cover a stated domain.

A certificate lists every leaf of its branch and bound as exact rationals (mu first), with the test that
closed it. A second, simpler program (`check`) re-runs each named test on its leaf, without searching,
and checks that the leaves cover the domain: `uncovered` finds a point of the domain (up to the stated
symmetry, given as the predicate `meets`) in no leaf. The record is JSON with one leaf per line.
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any

from ..errors import OrthoglideError
from .boxes import Box


class CertificateError(OrthoglideError):
    """A recorded certificate is malformed (not a failed proof: a file that does not parse as one)."""


def _rational(text: Any, where: str) -> Fraction:
    if not isinstance(text, str):
        raise CertificateError(f"{where}: expected a rational string, got {text!r}")
    try:
        return Fraction(text)
    except (ValueError, ZeroDivisionError):
        raise CertificateError(f"{where}: {text!r} is not a rational") from None


def box_from_json(data: Any, dimension: int, where: str) -> Box:
    """The box of a record, checked: `dimension` pairs [lower, upper] of rational strings, lower < upper."""
    if not isinstance(data, list) or len(data) != dimension or not all(isinstance(p, list) and len(p) == 2 for p in data):
        raise CertificateError(f"{where}: expected {dimension} pairs [lower, upper], got {json.dumps(data)[:80]}")
    bounds = tuple((_rational(lo, where), _rational(hi, where)) for lo, hi in data)
    if any(lo >= hi for lo, hi in bounds):
        raise CertificateError(f"{where}: an interval is empty or a point: {json.dumps(data)}")
    return Box(bounds)


def describe(box: Box) -> str:
    return " x ".join(f"[{lo}, {hi}]" for lo, hi in box.bounds)


def _contains(outer: Box, inner: Box) -> bool:
    return all(a <= c and d <= b for (a, b), (c, d) in zip(outer.bounds, inner.bounds))


def _overlaps(u: Box, v: Box) -> bool:
    return all(a < d and c < b for (a, b), (c, d) in zip(u.bounds, v.bounds))


def uncovered(leaves: Sequence[Box], domain: Box, meets: Callable[[Box], bool]) -> Box | None:
    """A sub-box of `domain` that meets the region (`meets`: the box meets its interior) and lies in no leaf, or None.

    Recursive cuts at the leaves' own end points: a region inside one leaf is covered, a region that does
    not meet the interior of the region to cover is empty, a region no leaf overlaps is uncovered. The
    union of finitely many closed boxes is closed, so covering the interior covers its closure.
    """
    stack: list[tuple[Box, list[Box]]] = [(domain, [b for b in leaves if _overlaps(b, domain)])]
    while stack:
        region, inside = stack.pop()
        if not meets(region) or any(_contains(b, region) for b in inside):
            continue
        if not inside:
            return region
        low, high = region.split(*_cut(region, inside))
        stack.append((high, [b for b in inside if _overlaps(b, high)]))
        stack.append((low, [b for b in inside if _overlaps(b, low)]))
    return None


def _cut(region: Box, inside: list[Box]) -> tuple[int, Fraction]:
    """A cut of `region` along a leaf end point strictly inside it: one that no leaf straddles if there is one
    (the cuts of the branch and bound itself), nearest the middle, else the first end point found."""
    fallback = None
    for k, (lo, hi) in enumerate(region.bounds):
        ends = sorted({e for b in inside for e in b.bounds[k] if lo < e < hi}, key=lambda e: abs(2 * e - lo - hi))
        for e in ends:
            if all(b.bounds[k][1] <= e or b.bounds[k][0] >= e for b in inside):
                return k, e
        if ends and fallback is None:
            fallback = (k, ends[0])
    if fallback is None:  # every leaf spans the region in every coordinate: one contains it (handled by the caller)
        raise AssertionError("no cut in a region that no leaf contains")
    return fallback


@dataclass
class Search:
    """Outcome of a branch and bound that closes boxes by named tests."""

    leaves: list[tuple[Box, str]] = field(default_factory=list)
    undecided: list[Box] = field(default_factory=list)
    refuted: list[dict[str, Any]] = field(default_factory=list)
    processed: int = 0
    deepest: int = 0
    seconds: float = 0.0

    def tally(self) -> dict[str, int]:
        out: dict[str, int] = {}
        for _, test in self.leaves:
            out[test] = out.get(test, 0) + 1
        return dict(sorted(out.items()))


Closer = Callable[[Box], tuple[str | None, Sequence[float]]]


def branch_and_bound(
    roots: Sequence[Box],
    close: Closer,
    meets: Callable[[Box], bool],
    max_depth: int,
    refute: Callable[[Box], dict[str, Any] | None],
    progress: Callable[[float, float, str], None] | None = None,
) -> Search:
    """Depth first: `close(box)` returns (test, weights); a box no test closes is bisected along the largest weight,
    keeping the halves that meet the region; at max_depth it is tried by `refute` (a counterexample) or left undecided."""
    out = Search()
    start = time.perf_counter()
    for index, root in enumerate(roots):
        stack = [(root, 0)]
        while stack:
            box, depth = stack.pop()
            out.processed += 1
            out.deepest = max(out.deepest, depth)
            test, weights = close(box)
            if test is not None:
                out.leaves.append((box, test))
            elif depth >= max_depth:
                counterexample = refute(box)
                if counterexample is not None:
                    out.refuted.append(counterexample)
                else:
                    out.undecided.append(box)
            else:
                k = max(range(box.dimension), key=lambda i: weights[i])
                stack.extend((half, depth + 1) for half in reversed(box.split(k)) if meets(half))
        if progress is not None:
            progress(index + 1, len(roots), f"{out.processed} boxes, {len(out.leaves)} leaves")
    out.seconds = time.perf_counter() - start
    return out


def dumps(data: Any, indent: int = 0) -> str:
    """JSON with dicts indented and each list of boxes (or of short values) on lines of its own, one item a line."""
    pad, inner = "  " * indent, "  " * (indent + 1)
    if isinstance(data, dict):
        if not data:
            return "{}"
        items = [f"{inner}{json.dumps(k)}: {dumps(v, indent + 1)}" for k, v in data.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(data, list) and data and all(isinstance(v, (dict, list)) for v in data):
        if all(isinstance(v, list) for v in data):
            return "[\n" + ",\n".join(inner + json.dumps(v, separators=(",", ":")) for v in data) + "\n" + pad + "]"
        return "[\n" + ",\n".join(inner + dumps(v, indent + 1) for v in data) + "\n" + pad + "]"
    return json.dumps(data)
