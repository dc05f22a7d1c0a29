"""`orthoglide constants`: the paper's named constants, from the derivations (Sections 5.2-5.3)."""

from __future__ import annotations

import argparse
from typing import Any

from ..constants import constants
from ..validate import show
from .support import command, emit, runs, whole


def run(args: argparse.Namespace) -> None:
    values = constants(args.digits)
    width = max(map(len, values))
    emit(args, dict(values), "\n".join(f"{k.ljust(width)}  {v}" for k, v in values.items()))


def _digits(text: str) -> int:
    try:
        return whole(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {show(text)}") from None


def register(sub: Any) -> None:
    p = command(sub, "constants", "the paper's named constants (mu*, rho_SR, rho_RQ, ...), from the derivations",
                units="joint values (rho_*) in units of L (L = 1); the transmission factors (mu*) have none",
                examples=["constants", "constants --digits 50 --json"])
    p.add_argument("--digits", type=_digits, default=30, help="significant digits, 1 to 60 (default 30)")
    p.add_argument("--json", action="store_true")
    runs(p, run)
