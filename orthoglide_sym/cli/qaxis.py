"""`orthoglide qaxis`: joint limits from one dexterity bound on the Q-axis (Section 4)."""

from __future__ import annotations

import argparse
from typing import Any

from ..qaxis import QAxisLimits, QAxisPoint, qaxis_limits
from .support import command, emit, number, runs

_INDICES = (
    ("manipulability w (8)", "manipulability"),
    ("condition number (13)", "condition"),
    ("transmission min (15)", "transmission_min"),
    ("transmission max (15)", "transmission_max"),
)


def _describe(limits: QAxisLimits) -> str:
    if limits.criterion == "manipulability":
        return f"manipulability w >= {limits.bounds[0]:g}"
    if limits.criterion == "condition":
        return f"condition number <= {limits.bounds[0]:g}"
    return "transmission factors in [{:.10g}, {:.10g}]".format(*limits.bounds)


def _text(limits: QAxisLimits) -> str:
    ends: tuple[QAxisPoint, QAxisPoint] = (limits.q_plus, limits.q_minus)
    lines = [
        f"Q-axis limits for {_describe(limits)} (L = {limits.L:g})",
        f"chi1 = {limits.chi1:.10g}  chi2 = {limits.chi2:.10g}",
        f"rho in [{limits.rho_min:.10g}, {limits.rho_max:.10g}]",
        f"p   in [{limits.p_min:.10g}, {limits.p_max:.10g}]",
        f"{'':24}{'Q+ (chi1, rho_max)':>20}{'Q- (chi2, rho_min)':>20}",
    ]
    for label, key in _INDICES:
        lines.append(f"{label:24}" + "".join(f"{getattr(end, key):>20.10g}" for end in ends))
    return "\n".join(lines)


def run(args: argparse.Namespace) -> None:
    limits = qaxis_limits(mu=args.mu, transmission=args.transmission, mu_min=args.mu_min, mu_max=args.mu_max,
                          manipulability=args.manipulability, condition=args.condition, L=args.L)
    emit(args, limits.to_dict(), _text(limits))


def register(sub: Any) -> None:
    p = command(sub, "qaxis", "joint limits from one dexterity bound along the Q-axis (Section 4)",
                units="the joint and Cartesian limits (rho, p) in the unit of L; chi and the indices have none",
                examples=["qaxis --mu 0.5", "qaxis --mu-min 0.4 --mu-max 2 --L 310.6", "qaxis --condition 3 --json"])
    p.add_argument("--mu", type=number, metavar="MU", help="symmetric transmission bounds [MU, 1/MU], 0 < MU < 1 (eq. 15)")
    p.add_argument("--transmission", type=number, metavar="MU", help="another name for --mu")
    p.add_argument("--mu-min", type=number, metavar="A", help="lower transmission bound, 0 < A < 1, with --mu-max")
    p.add_argument("--mu-max", type=number, metavar="B", help="upper transmission bound, B > 1, with --mu-min")
    p.add_argument("--manipulability", type=number, metavar="D", help="lower bound on the manipulability, 0 < D < 1 (eq. 10)")
    p.add_argument("--condition", type=number, metavar="K", help="upper bound on the condition number, K > 1 (eq. 12)")
    p.add_argument("--L", type=number, default=1.0, help="link length (default 1)")
    p.add_argument("--json", action="store_true")
    runs(p, run)
