"""`orthoglide design`: the three strategies of Table 3 for a cube (Sections 5.3 and 6), or a sweep of them."""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
from typing import Any

from ..design import Design, Excess, Sweep, sweep
from ..errors import InputError
from ..validate import show
from .support import Parser, command, number, runs

CRITERIA = ("mu", "transmission", "mu_min", "mu_max", "manipulability", "condition")
WIDTH = 100  # the text table fits this many columns


def _strategy(text: str) -> int:
    if text not in ("1", "2", "3"):
        raise argparse.ArgumentTypeError(f"expected 1, 2 or 3, got {show(text)}")
    return int(text)


def _scale(cube: float) -> int:
    """The power of 1000 the table's lengths are shown in: 1 for cubes from 0.1 to 1e5 (of any unit), else one showing the cube from 1 to 1000."""
    return 0 if 0.1 <= cube < 1e5 else 3 * math.floor(math.log10(cube) / 3)


def _range(values: tuple[float, float] | None) -> str:
    return "singular" if values is None else f"{values[0]:.3f}-{values[1]:.3f}"


def table(d: Design) -> str:
    """Table 4's layout: one row a strategy, one precision a column (lengths to 4 significant digits of the cube)."""
    power = _scale(d.cube)
    shown = 10.0 ** (math.log10(d.cube) - power)  # the cube as shown: lengths are shown as v / cube * shown (10^power may underflow)
    decimals = max(0, 3 - math.floor(math.log10(shown) + 1e-12))

    def length(v: float) -> str:
        return f"{v / d.cube * shown:.{decimals}f}"

    head = ["strategy", "L", "rho_min", "rho_max", "drho", "C/drho", "p_min", "p_max", "mu(W_p)", "mu(W_rho)"]
    rows, notes = [], []
    for s in d.strategies:
        joint = _range(s.mu_joint_space)
        if s.rho_sum_max is not None:
            joint = _range(s.mu_joint_space_constrained) + " *"
            notes += [f"* strategy {s.strategy}: W_rho* is W_rho cut by rho_x+rho_y+rho_z <= {length(s.rho_sum_max)} "
                      "(the software limit of Section 6)", "  (W_rho itself holds the parallel singularity)"]
        elif s.joint_space_singular:
            notes.append(f"strategy {s.strategy}: W_rho holds the parallel singularity, and no limit on rho_x+rho_y+rho_z removes it")
        lengths = [s.L, s.rho_min, s.rho_max, s.delta_rho]
        rows.append([str(s.strategy), *map(length, lengths), f"{s.c_over_delta_rho:.4f}", *map(length, (s.p_min, s.p_max)), _range(s.mu_cube), joint])
    notes += [_excess(e, d) for e in d.joint_space_excess()]
    widths = [max(len(r[i]) for r in [head, *rows]) for i in range(len(head))]
    where = "the cube's unit" if not power else f"the cube's unit times 1e{power:+d}"
    lines = [f"Designs for a {d.cube:g} x {d.cube:g} x {d.cube:g} cube, {d.spec.describe()} (Table 3)",
             f"lengths in {where}; drho = rho_max - rho_min; p in the frame of eq. (1)", ""]
    for r in [head, *rows]:
        lines.append("  ".join(v.rjust(w) if k else v.ljust(w) for k, (v, w) in enumerate(zip(r, widths))).rstrip())
    if notes:
        lines += ["", *notes]
    return "\n".join(_wrap(line) for line in lines)


def _excess(e: Excess, d: Design) -> str:
    what = {"transmission": "mu", "manipulability": "manipulability", "condition": "condition number"}[d.spec.index]
    where = "W_rho*" if e.software_limit else "W_rho"
    direction = "down to" if e.side == "low" else "up to"
    return f"strategy {e.strategy}: {where} exceeds the bounds, {what} {direction} {e.value:.3f} against {e.bound:g} (not its cube)"


def _wrap(line: str) -> str:
    """A line longer than WIDTH broken at spaces, the continuation indented."""
    if len(line) <= WIDTH:
        return line
    out, current = [], ""
    for word in line.split(" "):
        if current and len(current) + 1 + len(word) > WIDTH:
            out.append(current)
            current = "  " + word
        else:
            current = f"{current} {word}" if current else word
    return "\n".join([*out, current])


def csv_table(records: list[dict[str, Any]]) -> str:
    """The flat records as CSV: a header, one row a strategy of each design (full precision; empty for None)."""
    out = io.StringIO()
    writer = csv.DictWriter(out, fieldnames=list(records[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows({k: ("" if v is None else repr(v) if isinstance(v, float) else v) for k, v in r.items()} for r in records)
    return out.getvalue().rstrip("\n")


def run(args: argparse.Namespace) -> None:
    if args.certify and args.csv:
        raise InputError("--certify prints its certificates with the text table or --json, not --csv")
    given = {name: getattr(args, name) for name in CRITERIA}
    designs: Sweep[Design] = sweep(args.cube, strategy=args.strategy, **given)
    several = len(designs) > 1
    if args.csv:
        print(csv_table(designs.to_records()))
        return
    data, texts = [d.to_dict() for d in designs], [table(d) for d in designs]
    if args.certify:
        from .certified import certified_design  # python-flint only when asked for

        for d, entry, k in zip(designs, data, range(len(texts))):
            certificates, lines = certified_design(d)
            for strategy, certificate in zip(entry["strategies"], certificates):
                strategy["certificate"] = certificate
            texts[k] += "\n" + "\n".join(lines)
    if args.json:
        print(json.dumps(data if several else data[0], indent=2))
    else:
        print("\n\n".join(texts))


def register(sub: Any) -> None:
    p: Parser = command(
        sub, "design", "link length and joint limits for a cube, by the three strategies of Table 3",
        units="the cube edge C in any unit (mm in the paper); every length printed is in that unit",
        examples=["design --cube 200 --mu 0.5", "design --cube 200 --mu-min 0.4 --mu-max 2 --strategy 3",
                  "design --cube 200 --mu 0.3 0.4 0.5 --csv     (a sweep: one design a value)",
                  "design --cube 100 200 400 --mu 0.5 --json"],
    )
    value = dict(type=number, nargs="+")
    p.add_argument("--cube", **value, required=True, metavar="C", help="edge of the prescribed cubic workspace (several: a sweep)")
    p.add_argument("--mu", **value, metavar="MU", help="symmetric transmission bounds [MU, 1/MU], 0 < MU < 1 (eq. 35)")
    p.add_argument("--transmission", **value, metavar="MU", help="another name for --mu")
    p.add_argument("--mu-min", **value, metavar="A", help="lower transmission bound, 0 < A < 1, with --mu-max (eq. 15)")
    p.add_argument("--mu-max", **value, metavar="B", help="upper transmission bound, B > 1, with --mu-min")
    p.add_argument("--manipulability", **value, metavar="D", help="lower bound on the manipulability, 0 < D < 1 (eq. 10)")
    p.add_argument("--condition", **value, metavar="K", help="upper bound on the condition number, K > 1 (eq. 12)")
    p.add_argument("--strategy", type=_strategy, metavar="N", help="1, 2 or 3 (default: all three)")
    output = p.add_mutually_exclusive_group()
    output.add_argument("--json", action="store_true", help="print JSON: one design, or a list of them for several values")
    output.add_argument("--csv", action="store_true", help="print a CSV table: one row a strategy of each design, full precision")
    p.add_argument("--certify", action="store_true", help="also prove each design's transmission factors over its cube and joint "
                   "space (arb branch and bound, about a minute for three strategies; needs python-flint)")
    runs(p, run)
