"""`orthoglide certify`: rigorous enclosures of the constants, certificates of Propositions 1-2 and the Corollary,
the prototype's joint-space singularities, and the certified extremes of Section 5.2 that settle (27) and its
branch conditions; `--check FILE` re-verifies a recorded certificate of the propositions."""

from __future__ import annotations

import argparse
import dataclasses
import json
import re
import sys
from fractions import Fraction
from pathlib import Path
from typing import Any

from .. import certify
from ..atomic import write_atomic
from ..certify import largest_cube, leaves, transmission
from ..errors import InputError
from ..progress import bar
from ..validate import show
from .support import command, output_file, runs

PROPOSITIONS = ("prop1", "corollary", "prop2")
WHAT = ("constants", *PROPOSITIONS, "singularity", "sections", "all")


def plural(n: int, word: str) -> str:
    """'1 box', '2 boxes', 'no box'."""
    if n == 0:
        return f"no {word}"
    return f"{n} {word}" if n == 1 else f"{n} {word}es" if word.endswith("x") else f"{n} {word}s"


def _proposition(kind: str, mu_range: tuple[Fraction, Fraction], quiet: bool) -> tuple[dict[str, Any], certify.Search]:
    progress = bar(kind, quiet)
    if kind == "prop2":
        search = certify.certify_largest_cube(mu_range, progress=progress)
        return largest_cube.record(mu_range, largest_cube.MAX_DEPTH, search), search
    search = certify.certify_transmission(kind, mu_range, progress=progress)
    return transmission.record(kind, mu_range, transmission.MAX_DEPTH, search), search


def record(what: str, quiet: bool = True, mu_range: tuple[Fraction, Fraction] | None = None) -> tuple[dict[str, Any], list[tuple[str, certify.Search]]]:
    """The deterministic certificate content for `what`, and the searches (with their timings)."""
    out: dict[str, Any] = {}
    searches = []
    if what in ("constants", "all"):
        out["constants"] = {
            name: {**e.as_dict(), "width": f"{float(e.width):.3e}", "method": e.method} for name, e in certify.enclose_constants().items()
        }
    if what in ("singularity", "all"):
        out["singularity"] = [r.as_dict() for r in certify.prototype_singularity()]
    for kind in PROPOSITIONS:
        if what in (kind, "all"):
            out[kind], search = _proposition(kind, mu_range or certify.DOMAIN, quiet)
            searches.append((kind, search))
    if what in ("sections", "all"):
        from ..certify.sections import record_sections

        out.update(record_sections(progress=bar("sections 5.2-5.3", quiet)))
    return out, searches


def _point(values: list[str]) -> str:
    return "(" + ", ".join(f"{float(Fraction(v)):.6f}" for v in values) + ")"


def _singularity_outcome(r: dict[str, Any]) -> str:
    boxes = plural(r["boxes_processed"], "box")
    if r["regular"]:
        return f"free of parallel and serial singularities, proved on {boxes}"
    if r["singular_point"]:
        return f"singular: the assembly margin of eq. (4) is negative at rho = {_point(r['singular_point'])}, a point of the set ({boxes})"
    return f"undecided: {plural(r['undecided'], 'box')} at the smallest size neither proved nor refuted ({boxes})"


def _summary(kind: str, section: dict[str, Any], seconds: float) -> str:
    lo, hi = section["mu_range"]
    tests = ", ".join(f"{k} {v}" for k, v in section["by_test"].items())
    return (
        f"{kind}: mu in [{lo}, {hi}]: {section['certified']} leaves ({tests}), {len(section['undecided'])} undecided, "
        f"{len(section['refuted'])} refuted; {section['boxes_processed']} boxes, depth {section['depth']}; {seconds:.1f} s"
    )


def prose(data: dict[str, Any], searches: list[tuple[str, certify.Search]]) -> str:
    """The text output: one sentence or paragraph per result."""
    lines = []
    for name, e in data.get("constants", {}).items():
        lines.append(f"{name} lies in [{e['lower']}, {e['upper']}] (width {e['width']}): {e['method']}.")
    for r in data.get("singularity", []):
        lines.append(f"The joint space of {r['label']} is {_singularity_outcome(r)}.")
    lines += [_summary(kind, data[kind], search.seconds) for kind, search in searches]
    if "sections" in data:
        from ..certify.sections import describe

        lines += describe(data["sections"])
    return "\n".join(lines)


def _existing_record(name: str, target: Any) -> dict[str, Any]:
    """The record that `--record` with a single `--what` updates (its other entries are kept)."""
    try:
        previous = json.loads(target.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        previous = None
    if not isinstance(previous, dict) or "constants" not in previous:
        raise InputError(f"--record with a single --what updates an existing certificate record; {show(name)} is not one (use --what all)")
    return previous


def _check(args: argparse.Namespace) -> int:
    try:
        data = json.loads(Path(args.check).read_text(encoding="utf-8"))
    except OSError as exc:
        raise InputError(f"--check: cannot read {show(args.check)}: {exc.strerror or exc}") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"--check: {show(args.check)} is not a JSON record ({exc})") from None
    try:
        results = certify.check_record(data)
    except certify.CertificateError as exc:
        print(f"certificate FAILS: {exc}")
        return 1
    holds = all(r.failure is None for r in results)
    if args.json:
        print(json.dumps({"holds": holds, "sections": [dataclasses.asdict(r) for r in results]}, indent=2))
        return 0 if holds else 1
    lines = []
    for r in results:
        if r.failure is None:
            lines.append(f"{r.name}: {r.leaves} leaves re-verified, covering mu in [{r.mu_range[0]}, {r.mu_range[1]}] up to {r.symmetry} ({r.seconds:.1f} s)")
        else:
            lines.append(f"certificate FAILS: {r.failure}")
    print("\n".join(lines))
    return 0 if holds else 1


RATIONAL = re.compile(r"[+]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?(/[0-9]+)?")
"""What --mu-min and --mu-max read: a decimal number or a fraction p/q, in ASCII digits."""
MAX_DIGITS = 40
"""The most digits of an end of the mu range (numerator and denominator, as a reduced fraction)."""


def _mu_range(args: argparse.Namespace) -> tuple[Fraction, Fraction] | None:
    if args.mu_min is None and args.mu_max is None:
        return None
    if args.what not in PROPOSITIONS:
        raise InputError("--mu-min and --mu-max choose the range of one proposition: use them with --what prop1, corollary or prop2")
    lo, hi = certify.DOMAIN
    values = []
    for option, text, default in (("--mu-min", args.mu_min, lo), ("--mu-max", args.mu_max, hi)):
        if text is None:
            values.append(default)
            continue
        try:
            if not RATIONAL.fullmatch(text):  # ASCII digits only, as everywhere on the command line (Fraction reads '١' and '1_0')
                raise ValueError(text)
            value = Fraction(text)
        except (ValueError, ZeroDivisionError):
            raise InputError(f"{option} must be a number or a fraction p/q in ASCII digits, got {show(text)}") from None
        if max(value.numerator, value.denominator) >= 10**MAX_DIGITS:
            raise InputError(f"{option} takes at most {MAX_DIGITS} digits in its numerator and denominator, got {show(text)}")
        values.append(value)
    if not 0 < values[0] < values[1] < 1:
        raise InputError(f"--mu-min and --mu-max must satisfy 0 < mu-min < mu-max < 1, got {show(values[0])} and {show(values[1])}")
    return values[0], values[1]


def run(args: argparse.Namespace) -> int:
    if args.check is not None:
        if args.record is not None or args.what != "all" or args.mu_min is not None or args.mu_max is not None:
            raise InputError("--check verifies a recorded certificate: use it alone (with --json or --quiet at most)")
        return _check(args)
    if args.record == "-" and args.json:
        raise InputError("--record - and --json both print to standard output: give one of them")
    mu_range = _mu_range(args)
    target = None if args.record in (None, "-") else output_file("--record", args.record)
    previous = {} if target is None or args.what == "all" else _existing_record(args.record, target)
    data, searches = record(args.what, args.quiet, mu_range)
    status = 0 if all(data[kind].get("holds") is not False for kind, _ in searches) else 1  # 1: a box undecided or refuted
    certificate = leaves.dumps({**previous, **data}) + "\n"
    if args.record == "-":
        sys.stdout.write(certificate)
        return status
    if target is not None:
        try:
            write_atomic(target, certificate)
        except OSError as exc:
            raise InputError(f"--record: cannot write {show(args.record)}: {exc.strerror or exc}") from None
    if args.json:
        if args.what == "constants":
            print(json.dumps({k: {"lower": v["lower"], "upper": v["upper"]} for k, v in data["constants"].items()}, indent=2))
        else:
            for kind, search in searches:
                data[kind]["seconds"] = round(search.seconds, 3)
            print(json.dumps(data, indent=2))
        return status
    print(prose(data, searches))
    return status


def register(sub: Any) -> None:
    p = command(
        sub,
        "certify",
        "rigorous enclosures (arb balls): the constants, Propositions 1-2, the Corollary, the prototype's singularities, "
        "and the certified extremes of Section 5.2 that settle (27) and its branch conditions (sections)",
        units="joint values in units of L (L = 1); the prototype's joint spaces as designed for mu = 0.5",
        examples=[
            "certify --what constants",
            "certify --what prop1 --mu-min 0.3 --mu-max 0.95 --json",
            "certify --record derivations/certificates.json",
            "certify --check derivations/certificates.json",
            "certify --what sections --record derivations/certificates.json",
        ],
    )
    p.add_argument("--what", choices=WHAT, default="all", help="what to certify (default all; sections: the switch points of (27), "
                   "the branch conditions and the grid of certified indices, tens of minutes); exit 1 when a proposition searched keeps a box "
                   "undecided or refuted")
    p.add_argument("--mu-min", metavar="A", help="with --what prop1, corollary or prop2: the lower end of mu (a number or p/q)")
    p.add_argument("--mu-max", metavar="B", help="with --what prop1, corollary or prop2: the upper end of mu")
    p.add_argument("--json", action="store_true", help="print as JSON (constants: {name: {lower, upper}})")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--record", metavar="FILE", help="also write the deterministic certificate (no timings) to FILE (a regular file, "
                   "replaced whole; with a single --what, that entry of the existing record FILE is replaced); '-' prints it instead "
                   "of the summary")
    p.add_argument("--check", metavar="FILE", help="re-verify the leaves of Propositions 1-2 and the Corollary recorded in FILE without searching (the other "
                   "entries are not re-checked): exit 0 if all hold, 1 if not")
    runs(p, run)
