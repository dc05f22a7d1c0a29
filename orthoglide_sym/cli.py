"""The `orthoglide` command (also `python -m orthoglide_sym`).

Every failure is one line on stderr and exit status 2; numbers are parsed with float(),
never evaluated. A reader that closes the output early (`orthoglide verify | head -1`) ends the
command quietly with status 1, as Python's documentation recommends for a broken pipe.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Sequence
from typing import Any

import numpy as np

from . import __version__, claims, cli_certify, cli_design, cli_indices, cli_qaxis, cli_report, cli_workspace, jacobian, kinematics
from .cli_support import Parser, UsageError, emit, fmt, number, sign
from .errors import OrthoglideError
from .validate import positive


def cmd_verify(args: argparse.Namespace) -> None:
    entries = claims.claims()
    if args.json:
        print(json.dumps(claims.record(), indent=2, ensure_ascii=False))
    else:
        print(claims.table(entries))


def cmd_ik(args: argparse.Namespace) -> None:
    L = positive("--L", args.L)
    p = np.array(args.point)
    rho = kinematics.inverse_kinematics(p, L, tuple(args.branch))
    within_limits = bool(np.all((rho > 0) & (rho <= 2 * L)))
    inside_sphere = bool(np.dot(p, p) < L**2)
    data = {"p": p.tolist(), "rho": rho.tolist(), "L": L, "branch": list(args.branch), "joint_limits_2": within_limits, "inside_sphere": inside_sphere}
    text = (
        f"rho = {fmt(rho)}  (L = {L:g}, branch s = {tuple(args.branch)})\n"
        f"joint limits (2) 0 < rho <= 2L: {'met' if within_limits else 'violated'}; "
        f"|p| < L: {'yes' if inside_sphere else 'no'}"
    )
    emit(args, data, text)


def cmd_dk(args: argparse.Namespace) -> None:
    L = positive("--L", args.L)
    rho = np.array(args.rho)
    p = kinematics.direct_kinematics(rho, L, args.mode)
    det = float(np.linalg.det(jacobian.inverse_jacobian(p, L))) if np.dot(p, p) < L**2 else None
    data = {"rho": rho.tolist(), "p": p.tolist(), "L": L, "mode": args.mode, "det_inverse_jacobian": det}
    text = f"p = {fmt(p)}  (L = {L:g}, assembly mode m = {args.mode:+d})"
    if det is not None:
        text += f"\ndet J^-1 = {det:.10g}"
    emit(args, data, text)


def register_backbone(sub: Any) -> None:
    """verify, ik, dk."""
    p = sub.add_parser("verify", help="the claim record: every checked statement of the paper with its verdict")
    p.add_argument("--json", action="store_true", help="print the record as JSON")
    p.set_defaults(run=cmd_verify)

    p = sub.add_parser("ik", help="inverse kinematics, eq. (3)")
    p.add_argument("point", nargs=3, type=number, metavar="P", help="tool point: px py pz")
    p.add_argument("--L", type=number, default=1.0, help="link length (default 1)")
    p.add_argument("--branch", nargs=3, type=sign, default=[1, 1, 1], metavar="S", help="configuration indices, + or - (default + + +)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=cmd_ik)

    p = sub.add_parser("dk", help="direct kinematics, eq. (4)")
    p.add_argument("rho", nargs=3, type=number, metavar="RHO", help="joint values: rho_x rho_y rho_z")
    p.add_argument("--L", type=number, default=1.0, help="link length (default 1)")
    p.add_argument("--mode", type=sign, default=-1, help="assembly mode m, + or - (default -, the isotropic point's)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=cmd_dk)


# Each area of the command registers its subcommands here, in the order of the paper.
REGISTRARS = [
    register_backbone,
    cli_qaxis.register,
    cli_indices.register,
    cli_design.register,
    cli_certify.register,
    cli_workspace.register,
    cli_report.register,
]


def parser() -> argparse.ArgumentParser:
    top = Parser(prog="orthoglide", description="Verified kinematics and design of the Orthoglide.")
    top.add_argument("--version", action="version", version=f"orthoglide-sym {__version__}")
    sub = top.add_subparsers(dest="command", required=True, parser_class=Parser)
    for register in REGISTRARS:
        register(sub)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = parser().parse_args(argv)
        args.run(args)
    except UsageError as exc:
        print(f"orthoglide: error: {exc}", file=sys.stderr)
        return 2
    except OrthoglideError as exc:
        print(f"orthoglide: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # so that the exit-time flush is silent too
        return 1
    return 0
