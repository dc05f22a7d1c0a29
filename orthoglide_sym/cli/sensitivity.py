"""`orthoglide sensitivity`: the prototype's cube transmission factors with a joint encoder offset (Section 6)."""

from __future__ import annotations

import argparse
from typing import Any

from .. import sensitivity
from .support import command, emit, fmt, number, runs


def run(args: argparse.Namespace) -> None:
    design = sensitivity.prototype_design(args.cube, args.mu)
    result = sensitivity.encoder_offset(args.offset, args.joints, design)
    low, high = result.mu_cube
    text = (
        f"encoder offset {result.offset:+g} mm on joint(s) {result.joints}: transmission factors over the "
        f"commanded cube in [{low:.4f}, {high:.4f}]\n"
        f"smallest at the commanded point {fmt(result.at_min, 5)} mm, largest at {fmt(result.at_max, 5)} mm\n"
        f"(design strategy 1 for a {design.p_max - design.p_min:g} mm cube, mu = {args.mu:g}: L = {design.L:.1f} mm)"
    )
    emit(args, result.to_dict(), text)


def register(sub: Any) -> None:
    p = command(sub, "sensitivity", "transmission factors over the designed cube with a joint encoder offset (Section 6)",
                units="every length (the offset, the cube, L, the joint limits, the points) in mm",
                examples=["sensitivity --offset 1", "sensitivity --offset -1e-3 --joints x --json", "sensitivity --offset 0.5 --cube 150 --mu 0.4"])
    p.add_argument("--offset", type=number, required=True, metavar="MM", help="encoder offset (signed)")
    p.add_argument("--joints", default="xyz", help="offset joints, letters of xyz (default xyz)")
    p.add_argument("--cube", type=number, default=200.0, metavar="MM", help="cube edge of the design (default 200)")
    p.add_argument("--mu", type=number, default=0.5, help="design transmission-factor bound, factors in [mu, 1/mu] (default 0.5)")
    p.add_argument("--json", action="store_true")
    runs(p, run, design="design of --cube and --mu")
