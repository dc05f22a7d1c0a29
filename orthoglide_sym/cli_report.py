"""`orthoglide report` (the verification report) and `orthoglide figures` (the paper's figures)."""

from __future__ import annotations

import argparse
from pathlib import Path
from types import ModuleType
from typing import Any

from .cli_support import output_folder
from .errors import InputError
from .figure_data import CAPTIONS
from .report import write_report


def _figures() -> ModuleType:
    """The matplotlib part, imported only when figures are drawn (the optional extra `figures`)."""
    try:
        from . import figures
    except ImportError as exc:
        raise InputError(f"drawing figures needs matplotlib ({exc}): pip install 'orthoglide-sym[figures]', "
                         "or run report with --no-figures") from None
    return figures


def _draw(folder: Path, only: str | None, draft: bool) -> list[Path]:
    figures = _figures()
    try:
        written: list[Path] = figures.write_figures(folder, only, figures.DRAFT if draft else figures.FINE)
        return written
    except OSError as exc:
        raise InputError(f"--out: cannot write to {str(folder)!r}: {exc.strerror}") from None


def cmd_figures(args: argparse.Namespace) -> None:
    for path in _draw(output_folder("--out", args.out), args.only, args.draft):
        print(path)


def cmd_report(args: argparse.Namespace) -> None:
    out = output_folder("--out", args.out)
    names: list[str] = []
    if not args.no_figures:
        names = sorted({p.stem for p in _draw(output_folder("--out", args.out, "figures"), None, args.draft)}, key=list(CAPTIONS).index)
    try:
        paths = write_report(out, names)
    except OSError as exc:
        raise InputError(f"--out: cannot write to {str(out)!r}: {exc.strerror}") from None
    for path in paths:
        print(path)


def register(sub: Any) -> None:
    p = sub.add_parser("report", help="the verification report (Markdown and HTML) from the claim record, with the figures")
    p.add_argument("--out", required=True, help="output folder (report.md, report.html, figures/)")
    p.add_argument("--no-figures", action="store_true", help="do not draw the figures (no matplotlib needed)")
    p.add_argument("--draft", action="store_true", help="coarse, fast figures")
    p.set_defaults(run=cmd_report)

    p = sub.add_parser("figures", help="the paper's figures as PNG and SVG (needs the extra 'figures': matplotlib)")
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--only", choices=list(CAPTIONS), metavar="NAME", help=f"one figure: {', '.join(CAPTIONS)}")
    p.add_argument("--draft", action="store_true", help="coarse, fast grids")
    p.set_defaults(run=cmd_figures)
