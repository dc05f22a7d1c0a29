"""`orthoglide codegen`: the generated code of a target, for use outside this package (the C99 target)."""

from __future__ import annotations

import argparse
from importlib import resources
from pathlib import Path
from typing import Any

from ..atomic import write_atomic
from ..errors import InputError
from .support import output_folder

TARGETS = {"c": "c"}
"""Target -> its folder in orthoglide_sym.generated (generated/ in the repository)."""


def sources(target: str) -> dict[str, bytes]:
    """File name -> contents of the target's generated files (shipped in the package)."""
    folder = resources.files("orthoglide_sym.generated").joinpath(TARGETS[target])
    return {f.name: f.read_bytes() for f in sorted(folder.iterdir(), key=lambda f: f.name) if f.is_file()}


def run(args: argparse.Namespace) -> None:
    files = sources(args.target)
    out = output_folder("--out", args.out)
    targets = [out / name for name in files]
    for path in targets:  # every target checked before any is written
        if path.exists() and not path.is_file():
            raise InputError(f"--out: {str(path)!r} exists and is not a regular file")
    for path in targets:
        try:
            write_atomic(Path(path), files[path.name])
        except OSError as exc:
            raise InputError(f"--out: cannot write {str(path)!r}: {exc.strerror or exc}") from None
        print(path)


def register(sub: Any) -> None:
    p = sub.add_parser("codegen", help="write the generated C99 code (orthoglide.h, orthoglide.c, a controller-loop example)")
    p.add_argument("--target", required=True, choices=sorted(TARGETS), help="the language: c (C99, <math.h> only)")
    p.add_argument("--out", required=True, help="output folder")
    p.set_defaults(run=run)
