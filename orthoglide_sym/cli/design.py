"""`orthoglide design`: the three strategies of Table 3 for a cube (Sections 5.3 and 6)."""

from __future__ import annotations

import argparse
from typing import Any

from ..design import Design, design
from .support import emit, number


def _strategy(text: str) -> int:
    if text not in ("1", "2", "3"):
        raise argparse.ArgumentTypeError(f"expected 1, 2 or 3, got {text!r}")
    return int(text)


def _pair(values: tuple[float, float] | None) -> str:
    return "singular" if values is None else f"{values[0]:.3f} ... {values[1]:.3f}"


def table(d: Design) -> str:
    """Table 4's layout, plus the cube's placement and the software constraint of strategy 1."""
    head = ["strategy", "L", "rho_min", "rho_max", "delta_rho", "c/delta_rho", "p_min", "p_max", "mu(W_p)", "mu(W_rho)"]
    rows = []
    for s in d.strategies:
        joint = _pair(s.mu_joint_space)
        if s.rho_sum_max is not None:
            joint += f" (with rho_x+rho_y+rho_z <= {s.rho_sum_max:.5g}: {_pair(s.mu_joint_space_constrained)})"
        elif s.joint_space_singular:
            joint += " (no limit on rho_x+rho_y+rho_z removes it)"
        rows.append([f"#{s.strategy}", f"{s.L:.5g}", f"{s.rho_min:.5g}", f"{s.rho_max:.5g}", f"{s.delta_rho:.5g}",
                     f"{s.c_over_delta_rho:.4f}", f"{s.p_min:.5g}", f"{s.p_max:.5g}", _pair(s.mu_cube), joint])
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(len(head) - 1)]
    lines = [f"Orthoglide designs for a {d.cube:g} x {d.cube:g} x {d.cube:g} cube, {d.spec.describe()} "
             "(lengths in the unit of the cube; p in the frame of eq. 1)"]
    for r in [head, *rows]:
        lines.append("  ".join(v.ljust(w) for v, w in zip(r, widths)) + "  " + r[-1])
    return "\n".join(lines)


def run(args: argparse.Namespace) -> None:
    d = design(args.cube, strategy=args.strategy, mu=args.mu, mu_min=args.mu_min, mu_max=args.mu_max,
               manipulability=args.manipulability, condition=args.condition)
    data: dict[str, Any] = {"cube": d.cube}
    if d.spec.index == "transmission":
        data["mu"] = [d.spec.low, d.spec.high]
    else:
        data[d.spec.index] = d.spec.low if d.spec.index == "manipulability" else d.spec.high
    data["strategies"] = [s.as_dict() for s in d.strategies]
    text = table(d)
    if args.certify:
        from .certified import certified_design  # python-flint only when asked for

        certificates, lines = certified_design(d)
        for entry, certificate in zip(data["strategies"], certificates):
            entry["certificate"] = certificate
        text += "\n" + "\n".join(lines)
    emit(args, data, text)


def register(sub: Any) -> None:
    p = sub.add_parser("design", help="link length and joint limits for a cube, by the three strategies of Table 3")
    p.add_argument("--cube", type=number, required=True, help="edge C of the prescribed cubic workspace")
    p.add_argument("--mu", type=number, help="symmetric transmission bounds [MU, 1/MU], 0 < MU < 1")
    p.add_argument("--mu-min", type=number, help="lower transmission bound A (0 < A < 1), with --mu-max")
    p.add_argument("--mu-max", type=number, help="upper transmission bound B (B > 1), with --mu-min")
    p.add_argument("--manipulability", type=number, help="lower bound D on the manipulability (0 < D < 1)")
    p.add_argument("--condition", type=number, help="upper bound K on the condition number (K > 1)")
    p.add_argument("--strategy", type=_strategy, help="1, 2 or 3 (default: all three)")
    p.add_argument("--certify", action="store_true",
                   help="also prove the design's transmission factors over its cube and joint space (arb branch and bound; needs python-flint)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=run)
