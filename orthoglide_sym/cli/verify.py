"""`orthoglide verify`: the claim record, every checked statement of the paper with its verdict."""

from __future__ import annotations

import argparse
import json
from typing import Any

from .. import claims


def run(args: argparse.Namespace) -> None:
    entries = claims.claims()
    if args.json:
        print(json.dumps(claims.record(), indent=2, ensure_ascii=False))
    else:
        print(claims.table(entries))


def register(sub: Any) -> None:
    p = sub.add_parser("verify", help="the claim record: every checked statement of the paper with its verdict")
    p.add_argument("--json", action="store_true", help="print the record as JSON")
    p.set_defaults(run=run)
