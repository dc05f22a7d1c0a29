"""`orthoglide ik`: inverse kinematics, eq. (3)."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from .. import kinematics
from ..generated import kinematics as _gk
from ..validate import positive
from .support import command, emit, fmt, number, runs, sign


def run(args: argparse.Namespace) -> None:
    L = positive("L", args.L)
    p = np.array(args.point)
    rho = kinematics.inverse_kinematics(p, L, tuple(args.branch))
    within_limits = bool(np.all((rho > 0) & (rho <= 2 * L)))
    inside_sphere = bool(_gk.sphere_margin(*p, L) > 0)
    data = {"p": p.tolist(), "rho": rho.tolist(), "L": L, "branch": list(args.branch), "joint_limits_2": within_limits, "inside_sphere": inside_sphere}
    text = (
        f"rho = {fmt(rho)}  (L = {L:g}, branch s = {tuple(args.branch)})\n"
        f"joint limits (2) 0 < rho <= 2L: {'met' if within_limits else 'violated'}; "
        f"|p| < L: {'yes' if inside_sphere else 'no'}"
    )
    emit(args, data, text)


def register(sub: Any) -> None:
    p = command(sub, "ik", "inverse kinematics, eq. (3): the joint values of a tool point", units="every length (p, rho) in the unit of L",
                examples=["ik 0.1 -0.2 0.3", "ik -1e-5 0 0 --L 310.6 --json", "ik 0.1 0.2 0.3 --branch + - +"])
    p.add_argument("point", nargs=3, type=number, metavar="P", help="tool point: px py pz")
    p.add_argument("--L", type=number, default=1.0, help="link length (default 1)")
    p.add_argument("--branch", nargs=3, type=sign, default=[1, 1, 1], metavar="S", help="configuration indices, + or - (default + + +)")
    p.add_argument("--json", action="store_true")
    runs(p, run)
