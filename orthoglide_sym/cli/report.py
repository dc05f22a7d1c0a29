"""`orthoglide report`: the verification report (Markdown and HTML) from the claim record, with the figures."""

from __future__ import annotations

import argparse
from typing import Any

from ..errors import InputError
from ..plotting.data import CAPTIONS
from ..report import write_report
from ..validate import show
from .figures import draw, figures_module, files
from .support import command, output_folder, print_paths, runs

PAGES = ("report.md", "report.html")
"""The files write_report writes into --out (the figures go to --out/figures/)."""


def run(args: argparse.Namespace) -> None:
    figures = None if args.no_figures else figures_module()
    out = output_folder("--out", args.out, [*PAGES, *(f"figures/{name}" for name in ([] if figures is None else files(figures, None)))])
    names: list[str] = []
    if figures is not None:
        names = sorted({p.stem for p in draw(figures, out / "figures", None, args.draft, "report")}, key=list(CAPTIONS).index)
    try:
        paths = write_report(out, names)
    except OSError as exc:
        raise InputError(f"--out: cannot write to {show(str(out))}: {exc.strerror or exc}") from None
    print_paths(paths)


def register(sub: Any) -> None:
    p = command(sub, "report", "the verification report (Markdown and HTML) from the claim record, with the figures",
                units="lengths in units of L (the paper's normalised manipulator, L = 1), as in the claim record",
                examples=["report --out report", "report --out report --draft", "report --out report --no-figures"])
    p.add_argument("--out", required=True, help="output folder (report.md, report.html, figures/)")
    p.add_argument("--no-figures", action="store_true", help="do not draw the figures (no matplotlib needed)")
    p.add_argument("--draft", action="store_true", help="coarse, fast figures")
    runs(p, run)
