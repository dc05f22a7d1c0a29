"""`orthoglide codegen`: the generated code of a target, for use outside this package (the C99 target)."""

from __future__ import annotations

import argparse
from importlib import resources
from typing import Any

from ..atomic import write_atomic
from ..errors import InputError
from ..validate import show
from .support import command, output_folder, print_paths, runs

TARGETS = {"c": "c"}
"""Target -> its folder in orthoglide_sym.generated (generated/ in the repository)."""


def sources(target: str) -> dict[str, bytes]:
    """File name -> contents of the target's generated files (shipped in the package)."""
    folder = resources.files("orthoglide_sym.generated").joinpath(TARGETS[target])
    return {f.name: f.read_bytes() for f in sorted(folder.iterdir(), key=lambda f: f.name) if f.is_file()}


def run(args: argparse.Namespace) -> None:
    files = sources(args.target)
    out = output_folder("--out", args.out, files)  # every target checked before any is written
    written = []
    for name, data in files.items():
        try:
            write_atomic(out / name, data)
        except OSError as exc:
            raise InputError(f"--out: cannot write {show(str(out / name))}: {exc.strerror or exc}") from None
        written.append(out / name)
    print_paths(written)


def register(sub: Any) -> None:
    p = command(sub, "codegen", "write the generated C99 code (orthoglide.h, orthoglide.c, a controller-loop example)",
                units="the generated functions take lengths in any one unit (that of L)",
                examples=["codegen --target c --out orthoglide-c"])
    p.add_argument("--target", required=True, choices=sorted(TARGETS), help="the language: c (C99, <math.h> only)")
    p.add_argument("--out", required=True, help="output folder")
    runs(p, run)
