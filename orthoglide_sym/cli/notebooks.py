"""`orthoglide notebooks`: the proof-checking notebooks executed in a Jupyter kernel, written as .ipynb (a source checkout)."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from ..notebooks import SOURCE, selected, write_notebooks
from ..progress import bar
from .support import command, output_folder, print_paths, runs


def run(args: argparse.Namespace) -> None:
    source = Path(args.source)
    out = output_folder("--out", args.out, [f"{path.stem}.ipynb" for path in selected(source, args.only)])
    print_paths(write_notebooks(out, args.only, source, bar("notebooks", quiet=False)))


def register(sub: Any) -> None:
    p = command(sub, "notebooks", "the proof-checking notebooks executed in a Jupyter kernel, as .ipynb (needs the extra 'notebooks' "
                "and the source repository)", units="lengths in units of L, as in the notebooks",
                examples=["notebooks --out executed", "notebooks --out executed --only section4"])
    p.add_argument("--out", required=True, help="output folder (NAME.ipynb)")
    p.add_argument("--only", metavar="NAME", help="only the notebook whose name starts with NAME (section2 ... section6)")
    p.add_argument("--source", default=str(SOURCE), help="folder of the notebooks (default: notebooks/ of the source checkout)")
    runs(p, run)
