"""`orthoglide figures`: the paper's figures as PNG and SVG (the optional extra `figures`: matplotlib)."""

from __future__ import annotations

import argparse
from pathlib import Path
from types import ModuleType
from typing import Any

from ..errors import InputError
from ..plotting.data import CAPTIONS
from ..progress import bar
from ..validate import show
from .support import command, output_folder, print_paths, runs


def figures_module() -> ModuleType:
    """The matplotlib part, imported only when figures are drawn (and before any file is touched)."""
    try:
        from ..plotting import figures
    except ImportError as exc:
        raise InputError(f"drawing figures needs matplotlib ({exc}): pip install 'orthoglide-sym[figures]', "
                         "or run report with --no-figures") from None
    return figures


def files(figures: ModuleType, only: str | None) -> list[str]:
    """The names of the files that drawing every figure (or only `only`) writes."""
    return [f"{name}.{fmt}" for name in figures.FIGURES if only in (None, name) for fmt in figures.FORMATS]


def draw(figures: ModuleType, folder: Path, only: str | None, draft: bool, label: str = "figures") -> list[Path]:
    """Draw the figures (or only `only`) into `folder`, checked by `output_folder`, with a progress bar on a
    terminal; the paths written."""
    try:
        written: list[Path] = figures.write_figures(folder, only, draft, progress=bar(label, quiet=False))
        return written
    except OSError as exc:
        raise InputError(f"--out: cannot write to {show(str(folder))}: {exc.strerror or exc}") from None


def run(args: argparse.Namespace) -> None:
    figures = figures_module()
    print_paths(draw(figures, output_folder("--out", args.out, files(figures, args.only)), args.only, args.draft))


def register(sub: Any) -> None:
    p = command(sub, "figures", "the paper's figures as PNG and SVG (needs the extra 'figures': matplotlib)",
                units="lengths on the axes in units of L (the paper's normalised manipulator, L = 1)",
                examples=["figures --out figures", "figures --out figures --only fig9a --draft"])
    p.add_argument("--out", required=True, help="output folder")
    p.add_argument("--only", choices=list(CAPTIONS), metavar="NAME", help=f"one figure: {', '.join(CAPTIONS)}")
    p.add_argument("--draft", action="store_true", help="coarse, fast grids")
    runs(p, run)
