"""`orthoglide verify`: the claim record, every checked statement of the paper with its verdict."""

from __future__ import annotations

import argparse
import json
from typing import Any

from .. import claims
from .support import command, runs


def run(args: argparse.Namespace) -> None:
    entries = claims.claims()
    if args.json:
        print(json.dumps(claims.record(), indent=2, ensure_ascii=False))
    else:
        print(claims.table(entries))


def register(sub: Any) -> None:
    p = command(sub, "verify", "the claim record: every checked statement of the paper with its verdict",
                units="the claims' lengths are in units of L (the paper's normalised manipulator, L = 1)",
                examples=["verify", "verify --json"])
    p.add_argument("--json", action="store_true", help="print the record as JSON")
    runs(p, run)
