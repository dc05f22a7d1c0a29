"""`orthoglide sensitivity`: the prototype's cube transmission factors with a joint encoder offset (Section 6)."""

from __future__ import annotations

import argparse
from typing import Any

from .. import sensitivity
from ..validate import in_interval, positive
from .support import emit, number


def run(args: argparse.Namespace) -> None:
    design = sensitivity.prototype_design(positive("--cube", args.cube), in_interval("--mu", args.mu, 0.0, 1.0))
    result = sensitivity.encoder_offset(args.offset, args.joints, design)
    low, high = result.mu_cube
    text = (
        f"encoder offset {result.offset:+g} mm on joint(s) {result.joints}: transmission factors over the "
        f"commanded cube in [{low:.4f}, {high:.4f}]\n"
        f"(design strategy #1, {args.cube:g} mm cube, mu = {args.mu:g}: L = {design.L:.1f} mm)"
    )
    emit(args, result.to_dict(), text)


def register(sub: Any) -> None:
    s = sub.add_parser("sensitivity", help="transmission factors over the cube with a joint encoder offset (Section 6)")
    s.add_argument("--offset", type=number, required=True, metavar="MM", help="encoder offset in mm (signed)")
    s.add_argument("--joints", default="xyz", help="offset joints, letters of xyz (default xyz)")
    s.add_argument("--cube", type=number, default=200.0, metavar="MM", help="cube edge of the design (default 200)")
    s.add_argument("--mu", type=number, default=0.5, help="design transmission-factor bound, factors in [mu, 1/mu] (default 0.5)")
    s.add_argument("--json", action="store_true")
    s.set_defaults(run=run)
