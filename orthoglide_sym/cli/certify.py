"""`orthoglide certify`: rigorous enclosures of the constants, Proposition 1, the Corollary, the prototype's
joint-space singularities, and the certified extremes of Section 5.2 that settle (27) and its branch conditions."""

from __future__ import annotations

import argparse
import json
import sys
from fractions import Fraction
from typing import Any

from .. import certify
from ..atomic import write_atomic
from ..certify.transmission import plural
from ..errors import InputError
from ..progress import bar
from ..validate import show
from .support import command, output_file, runs

WHAT = ("constants", "prop1", "corollary", "singularity", "sections", "all")
# the settings of the recorded certificates (derivations/certificates.json) and the default run
DEPTH = {"prop1": certify.MAX_DEPTH, "corollary": certify.MAX_DEPTH - 2}


def record(what: str, quiet: bool = True) -> tuple[dict[str, Any], list[certify.BoxReport]]:
    """The deterministic certificate content for `what`, and the box reports (with their timings)."""
    out: dict[str, Any] = {}
    reports = []
    if what in ("constants", "all"):
        out["constants"] = {
            name: {**e.as_dict(), "width": f"{float(e.width):.3e}", "method": e.method} for name, e in certify.enclose_constants().items()
        }
    if what in ("singularity", "all"):
        out["singularity"] = [r.as_dict() for r in certify.prototype_singularity()]
    for kind in certify.KINDS:
        if what in (kind, "all"):
            report = certify.certify_transmission(kind, max_depth=DEPTH[kind], progress=bar(kind, quiet))
            reports.append(report)
            out[kind] = report.as_dict()
    if what in ("sections", "all"):
        from ..certify.sections import record_sections

        out.update(record_sections(progress=bar("sections 5.2-5.3", quiet)))
    return out, reports


def _point(values: list[str]) -> str:
    return "(" + ", ".join(f"{float(Fraction(v)):.6f}" for v in values) + ")"


def _singularity_outcome(r: dict[str, Any]) -> str:
    boxes = plural(r["boxes_processed"], "box")
    if r["regular"]:
        return f"free of parallel and serial singularities, proved on {boxes}"
    if r["singular_point"]:
        return f"singular: the assembly margin of eq. (4) is negative at rho = {_point(r['singular_point'])}, a point of the set ({boxes})"
    return f"undecided: {plural(r['undecided'], 'box')} at the smallest size neither proved nor refuted ({boxes})"


def prose(data: dict[str, Any], reports: list[certify.BoxReport]) -> str:
    """The text output: one sentence or paragraph per result."""
    lines = []
    for name, e in data.get("constants", {}).items():
        lines.append(f"{name} lies in [{e['lower']}, {e['upper']}] (width {e['width']}): {e['method']}.")
    for r in data.get("singularity", []):
        lines.append(f"The joint space of {r['label']} is {_singularity_outcome(r)}.")
    lines += [r.summary() for r in reports]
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


def run(args: argparse.Namespace) -> None:
    if args.record == "-" and args.json:
        raise InputError("--record - and --json both print to standard output: give one of them")
    target = None if args.record in (None, "-") else output_file("--record", args.record)
    previous = {} if target is None or args.what == "all" else _existing_record(args.record, target)
    data, reports = record(args.what, args.quiet)
    certificate = json.dumps({**previous, **data}, indent=2) + "\n"
    if args.record == "-":
        sys.stdout.write(certificate)
        return
    if target is not None:
        try:
            write_atomic(target, certificate)
        except OSError as exc:
            raise InputError(f"--record: cannot write {show(args.record)}: {exc.strerror or exc}") from None
    if args.json:
        if args.what == "constants":
            print(json.dumps({k: {"lower": v["lower"], "upper": v["upper"]} for k, v in data["constants"].items()}, indent=2))
        else:
            for report in reports:
                data[report.kind]["seconds"] = round(report.seconds, 3)
            print(json.dumps(data, indent=2))
        return
    print(prose(data, reports))


def register(sub: Any) -> None:
    p = command(sub, "certify", "rigorous enclosures (arb balls): the constants, Proposition 1, the Corollary, the prototype's singularities, "
                "and the certified extremes of Section 5.2 that settle (27) and its branch conditions (sections)",
                units="joint values in units of L (L = 1); the prototype's joint spaces as designed for mu = 0.5",
                examples=["certify --what constants", "certify --what singularity --json", "certify --record derivations/certificates.json",
                          "certify --what sections --record derivations/certificates.json"])
    p.add_argument("--what", choices=WHAT, default="all", help="what to certify (default all; sections: the switch points of (27), "
                   "the branch conditions and the grid of certified indices, tens of minutes)")
    p.add_argument("--json", action="store_true", help="print as JSON (constants: {name: {lower, upper}})")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--record", metavar="FILE", help="also write the deterministic certificate (no timings) to FILE (a regular file, "
                   "replaced whole; with a single --what, that entry of the existing record FILE is replaced); '-' prints it instead "
                   "of the summary")
    runs(p, run)
