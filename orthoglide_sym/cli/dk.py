"""`orthoglide dk`: direct kinematics, eq. (4)."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from .. import jacobian, kinematics
from ..generated import kinematics as _gk
from ..validate import positive
from .support import command, emit, fmt, number, runs, sign


def run(args: argparse.Namespace) -> None:
    L = positive("L", args.L)
    rho = np.array(args.rho)
    p = kinematics.direct_kinematics(rho, L, args.mode)
    det = float(np.linalg.det(jacobian.inverse_jacobian(p, L))) if _gk.sphere_margin(*p, L) > 0 else None
    data = {"rho": rho.tolist(), "p": p.tolist(), "L": L, "mode": args.mode, "det_inverse_jacobian": det}
    text = f"p = {fmt(p)}  (L = {L:g}, assembly mode m = {args.mode:+d})"
    if det is not None:
        text += f"\ndet J^-1 = {det:.10g}"
    emit(args, data, text)


def register(sub: Any) -> None:
    p = command(sub, "dk", "direct kinematics, eq. (4): the tool point of joint values", units="every length (rho, p) in the unit of L",
                examples=["dk 1 0.9 1.1", "dk 310.6 300 320 --L 310.6 --json", "dk 1 1 1 --mode +"])
    p.add_argument("rho", nargs=3, type=number, metavar="RHO", help="joint values: rho_x rho_y rho_z")
    p.add_argument("--L", type=number, default=1.0, help="link length (default 1)")
    p.add_argument("--mode", type=sign, default=-1, help="assembly mode m, + or - (default -, the isotropic point's)")
    p.add_argument("--json", action="store_true")
    runs(p, run)
