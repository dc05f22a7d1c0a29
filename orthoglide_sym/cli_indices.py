"""`orthoglide indices` and `orthoglide constants` (Section 5.2)."""

from __future__ import annotations

import argparse
from typing import Any

from .cli_support import emit, fmt, number
from .constants import constants
from .indices import global_indices


def cmd_indices(args: argparse.Namespace) -> None:
    g = global_indices(args.rho_min, args.rho_max, args.L)
    data = {
        "rho_min": g.rho_min,
        "rho_max": g.rho_max,
        "L": g.L,
        "mu_min": g.mu_min,
        "mu_max": g.mu_max,
        "critical_min": g.critical_min,
        "critical_max": g.critical_max,
        "where_min": list(g.where_min),
        "where_max": None if g.where_max is None else list(g.where_max),
        "singular": g.singular,
    }
    lines = [f"W_rho for rho in [{g.rho_min:g}, {g.rho_max:g}], L = {g.L:g}"]
    lines.append(f"mu_min = {g.mu_min:.10g} at {g.critical_min}, rho = {fmt(g.where_min)}")
    if g.singular:
        lines.append("mu_max: W_rho holds a parallel singularity (rho_max >= sqrt(3/2) L): no finite bound")
    else:
        lines.append(f"mu_max = {g.mu_max:.10g} at {g.critical_max}, rho = {fmt(g.where_max or ())}")
    emit(args, data, "\n".join(lines))


def cmd_constants(args: argparse.Namespace) -> None:
    values = constants(args.digits)
    width = max(map(len, values))
    emit(args, dict(values), "\n".join(f"{k.ljust(width)}  {v}" for k, v in values.items()))


def _digits(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer, got {text!r}") from None


def register(sub: Any) -> None:
    p = sub.add_parser("indices", help="mu_min and mu_max over the joint-bounded workspace W_rho (Section 5.2)")
    p.add_argument("--rho-min", type=number, required=True, help="lower joint limit")
    p.add_argument("--rho-max", type=number, required=True, help="upper joint limit")
    p.add_argument("--L", type=number, default=1.0, help="link length (default 1)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=cmd_indices)

    p = sub.add_parser("constants", help="the paper's named constants, from the derivations")
    p.add_argument("--digits", type=_digits, default=30, help="significant digits, 1 to 60 (default 30)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=cmd_constants)
