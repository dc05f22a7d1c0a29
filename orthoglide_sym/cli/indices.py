"""`orthoglide indices`: mu_min and mu_max over the joint-bounded workspace W_rho (Section 5.2)."""

from __future__ import annotations

import argparse
from typing import Any

from ..indices import global_indices
from .support import command, emit, fmt, number, runs


def run(args: argparse.Namespace) -> None:
    g = global_indices(args.rho_min, args.rho_max, args.L)
    lines = [f"W_rho for rho in [{g.rho_min:g}, {g.rho_max:g}], L = {g.L:g}"]
    lines.append(f"mu_min = {g.mu_min:.10g} at {g.critical_min}, rho = {fmt(g.where_min)}")
    if g.singular:
        lines.append("mu_max: W_rho holds a parallel singularity (rho_max >= sqrt(3/2) L): no finite bound")
    else:
        lines.append(f"mu_max = {g.mu_max:.10g} at {g.critical_max}, rho = {fmt(g.where_max or ())}")
    data = g.to_dict()
    if args.certify:
        from .certified import certified_indices  # python-flint only when asked for

        data["certified"], text = certified_indices(g.rho_min, g.rho_max, g.L)
        lines += text
    emit(args, data, "\n".join(lines))


def register(sub: Any) -> None:
    p = command(sub, "indices", "mu_min and mu_max over the joint-bounded workspace W_rho (Section 5.2)",
                units="the joint limits (and the points printed) in the unit of L; the transmission factors have none",
                examples=["indices --rho-min 0.4472 --rho-max 1.1785", "indices --rho-min 138.9 --rho-max 366 --L 310.6 --json"])
    p.add_argument("--rho-min", type=number, required=True, help="lower joint limit")
    p.add_argument("--rho-max", type=number, required=True, help="upper joint limit")
    p.add_argument("--L", type=number, default=1.0, help="link length (default 1)")
    p.add_argument("--certify", action="store_true",
                   help="also prove enclosures of mu_min and mu_max (arb branch and bound, width <= 1e-8; needs python-flint)")
    p.add_argument("--json", action="store_true")
    runs(p, run)
