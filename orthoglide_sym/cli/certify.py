"""`orthoglide certify`: rigorous enclosures of the constants, Proposition 1, the Corollary, and the
prototype's joint-space singularity-freeness."""

from __future__ import annotations

import argparse
import json
import sys
from fractions import Fraction
from typing import Any

from .. import certify
from ..atomic import write_atomic
from ..errors import InputError
from ..progress import bar
from ..validate import show
from .support import command, output_file, runs

WHAT = ("constants", "prop1", "corollary", "singularity", "all")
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
    return out, reports


def _singularity_outcome(r: dict[str, Any]) -> str:
    if r["regular"]:
        return "singularity-free (certified)"
    if r["singular_point"]:
        return "singular: G > 1 at rho = (" + ", ".join(f"{float(Fraction(v)):.6f}" for v in r["singular_point"]) + ")"
    return f"undecided ({r['undecided']} boxes at the smallest size)"


def run(args: argparse.Namespace) -> None:
    if args.record is not None and args.what != "all":
        raise InputError("--record writes the whole certificate: use it with --what all")
    if args.record == "-" and args.json:
        raise InputError("--record - and --json both print to standard output: give one of them")
    target = None if args.record in (None, "-") else output_file("--record", args.record)
    data, reports = record(args.what, args.quiet)
    certificate = json.dumps(data, indent=2) + "\n"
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
    lines = []
    for name, e in data.get("constants", {}).items():
        lines.append(f"{name}: [{e['lower']}, {e['upper']}] (width {e['width']})")
    for r in data.get("singularity", []):
        lines.append(f"{r['label']}: W_rho {_singularity_outcome(r)}; {r['boxes_processed']} boxes")
    lines += [r.summary() for r in reports]
    print("\n".join(lines))


def register(sub: Any) -> None:
    p = command(sub, "certify", "rigorous enclosures (arb balls): the constants, Proposition 1, the Corollary, the prototype's singularity-freeness",
                units="joint values in units of L (L = 1); the prototype's joint spaces as designed for mu = 0.5",
                examples=["certify --what constants", "certify --what singularity --json", "certify --record derivations/certificates.json"])
    p.add_argument("--what", choices=WHAT, default="all", help="what to certify (default all)")
    p.add_argument("--json", action="store_true", help="print as JSON (constants: {name: {lower, upper}})")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument("--record", metavar="FILE", help="also write the deterministic certificate (no timings) to FILE (a regular file, "
                   "replaced whole); '-' prints it instead of the summary")
    runs(p, run)
