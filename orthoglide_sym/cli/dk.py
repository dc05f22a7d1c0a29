"""`orthoglide dk`: direct kinematics, eq. (4)."""

from __future__ import annotations

import argparse
from typing import Any

import numpy as np

from .. import jacobian, kinematics
from ..generated import kinematics as _gk
from ..validate import positive
from .support import emit, fmt, number, sign


def run(args: argparse.Namespace) -> None:
    L = positive("--L", args.L)
    rho = np.array(args.rho)
    p = kinematics.direct_kinematics(rho, L, args.mode)
    det = float(np.linalg.det(jacobian.inverse_jacobian(p, L))) if _gk.sphere_margin(*p, L) > 0 else None
    data = {"rho": rho.tolist(), "p": p.tolist(), "L": L, "mode": args.mode, "det_inverse_jacobian": det}
    text = f"p = {fmt(p)}  (L = {L:g}, assembly mode m = {args.mode:+d})"
    if det is not None:
        text += f"\ndet J^-1 = {det:.10g}"
    emit(args, data, text)


def register(sub: Any) -> None:
    p = sub.add_parser("dk", help="direct kinematics, eq. (4)")
    p.add_argument("rho", nargs=3, type=number, metavar="RHO", help="joint values: rho_x rho_y rho_z")
    p.add_argument("--L", type=number, default=1.0, help="link length (default 1)")
    p.add_argument("--mode", type=sign, default=-1, help="assembly mode m, + or - (default -, the isotropic point's)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(run=run)
