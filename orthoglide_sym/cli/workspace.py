"""`orthoglide workspace volume`: V0 (Fig. 3) and the dextrous fractions of V0 (Table 2)."""

from __future__ import annotations

import argparse
import math
from typing import Any

from .. import workspace
from ..progress import bar
from ..validate import in_interval, integer, show
from .support import Parser, command, emit, number, runs, whole


def samples(text: str) -> int:
    """An integer from MIN_SAMPLES to MAX_SAMPLES written in ASCII, for argparse (int() only)."""
    try:
        return integer("value", whole(text), workspace.MIN_SAMPLES, workspace.MAX_SAMPLES)
    except ValueError:  # InputError is one
        raise argparse.ArgumentTypeError(
            f"expected an integer from {workspace.MIN_SAMPLES} to {workspace.MAX_SAMPLES}, got {show(text)}"
        ) from None


def seed(text: str) -> int:
    """An integer from 0 to MAX_SEED written in ASCII, for argparse (int() only)."""
    try:
        return integer("value", whole(text), 0, workspace.MAX_SEED)
    except ValueError:  # InputError is one
        raise argparse.ArgumentTypeError(f"expected an integer from 0 to 2^64 - 1, got {show(text)}") from None


def _decimals(error: float) -> int:
    """Decimals of a fraction shown with its error bar: at least 5, down to the bar's second significant digit."""
    return max(5, 1 - math.floor(math.log10(error))) if error > 0 else 5


def run(args: argparse.Namespace) -> None:
    mu_min = None if args.mu_min is None else in_interval("mu_min", args.mu_min, 0.0, 1.0)
    mu_max = None if args.mu_max is None else in_interval("mu_max", args.mu_max, 1.0, math.inf)
    result = workspace.volume(mu_min, mu_max, args.method, args.samples, bar("volume", args.quiet), args.seed)
    bounds = " and ".join(
        f"lambda {op} {value:g}" for op, value in ((">=", mu_min), ("<=", mu_max)) if value is not None
    )
    what = f"dextrous region ({bounds})" if bounds else "V0 (the singularity-free workspace)"
    of = "V0" if bounds else "the sphere's volume"
    reading = "the part reached from p0 along rays" if args.method == "rays" else "the whole set"
    text = (
        f"{what} = {result.fraction:.{_decimals(result.error)}f} +- {result.error:.2g} of {of}\n"
        f"({reading}; {result.samples} ray directions, seed {result.seed}; the error is a 95% half-width)"
    )
    emit(args, result.to_dict(), text)


def register(sub: Any) -> None:
    p = command(sub, "workspace", "volumes of the singularity-free and dextrous workspaces (Fig. 3, Table 2)",
                units="volumes as fractions (of the sphere |p| < L, or of V0): no length unit", examples=["workspace volume --mu-min 0.5 --mu-max 2"])
    inner = p.add_subparsers(dest="workspace_command", metavar="SUBCOMMAND", required=True, parser_class=Parser)
    v = command(inner, "volume", "V0 as a fraction of the sphere, or a dextrous region as a fraction of V0",
                units="volumes as fractions (of the sphere |p| < L, or of V0): no length unit",
                examples=["workspace volume", "workspace volume --mu-min 0.5 --mu-max 2 --method set --samples 2048 --json"])
    v.add_argument("--mu-min", type=number, metavar="A", help="lower bound on the transmission factors, in (0, 1)")
    v.add_argument("--mu-max", type=number, metavar="B", help="upper bound on the transmission factors, > 1")
    v.add_argument("--method", choices=workspace.METHODS, default="rays", help="rays from p0 (the paper's, default) or the whole set")
    v.add_argument("--samples", type=samples, default=workspace.DEFAULT_SAMPLES, metavar="N", help="ray directions (default %(default)s)")
    v.add_argument("--seed", type=seed, default=0, metavar="S", help="seed of the random rotations of the directions (default 0)")
    v.add_argument("--json", action="store_true")
    v.add_argument("--quiet", action="store_true", help="no progress bar")
    runs(v, run)
