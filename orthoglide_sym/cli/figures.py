"""`orthoglide figures`: the paper's figures as PNG and SVG (the optional extra `figures`: matplotlib)."""

from __future__ import annotations

import argparse
from pathlib import Path
from types import ModuleType
from typing import Any

from ..errors import InputError
from ..plotting.data import CAPTIONS
from ..progress import bar
from .support import command, output_folder, runs


def _figures() -> ModuleType:
    """The matplotlib part, imported only when figures are drawn."""
    try:
        from ..plotting import figures
    except ImportError as exc:
        raise InputError(f"drawing figures needs matplotlib ({exc}): pip install 'orthoglide-sym[figures]', "
                         "or run report with --no-figures") from None
    return figures


def draw(folder: Path, only: str | None, draft: bool, label: str = "figures") -> list[Path]:
    """Draw the figures (or only `only`) into `folder`, with a progress bar on a terminal; the paths written."""
    figures = _figures()
    try:
        written: list[Path] = figures.write_figures(folder, only, draft, progress=bar(label, quiet=False))
        return written
    except OSError as exc:
        raise InputError(f"--out: cannot write to {str(folder)!r}: {exc.strerror}") from None


def run(args: argparse.Namespace) -> None:
    for path in draw(output_folder("--out", args.out), args.only, args.draft):
        print(path)


def register(sub: Any) -> None:
    p = command(sub, "figures", "the paper's figures as PNG and SVG (needs the extra 'figures': matplotlib)",
                units="lengths on the axes in units of L (the paper's normalised manipulator, L = 1)",
                examples=["figures --out figures", "figures --out figures --only fig9a --draft"])
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--only", choices=list(CAPTIONS), metavar="NAME", help=f"one figure: {', '.join(CAPTIONS)}")
    p.add_argument("--draft", action="store_true", help="coarse, fast grids")
    runs(p, run)
