"""`orthoglide report`: the verification report (Markdown and HTML) from the claim record, with the figures."""

from __future__ import annotations

import argparse
from typing import Any

from ..errors import InputError
from ..plotting.data import CAPTIONS
from ..report import write_report
from .figures import draw
from .support import command, output_folder, runs


def run(args: argparse.Namespace) -> None:
    out = output_folder("--out", args.out)
    names: list[str] = []
    if not args.no_figures:
        names = sorted({p.stem for p in draw(output_folder("--out", args.out, "figures"), None, args.draft, "report")}, key=list(CAPTIONS).index)
    try:
        paths = write_report(out, names)
    except OSError as exc:
        raise InputError(f"--out: cannot write to {str(out)!r}: {exc.strerror}") from None
    for path in paths:
        print(path)


def register(sub: Any) -> None:
    p = command(sub, "report", "the verification report (Markdown and HTML) from the claim record, with the figures",
                units="lengths in units of L (the paper's normalised manipulator, L = 1), as in the claim record",
                examples=["report --out report", "report --out report --draft", "report --out report --no-figures"])
    p.add_argument("--out", required=True, help="output folder (report.md, report.html, figures/)")
    p.add_argument("--no-figures", action="store_true", help="do not draw the figures (no matplotlib needed)")
    p.add_argument("--draft", action="store_true", help="coarse, fast figures")
    runs(p, run)
