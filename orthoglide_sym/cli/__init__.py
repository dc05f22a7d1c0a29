"""The `orthoglide` command (also `python -m orthoglide_sym`): one module a subcommand.

Every failure is one line on stderr and exit status 2; numbers are parsed with float(),
never evaluated. A reader that closes the output early (`orthoglide verify | head -1`) ends the
command quietly with status 1, as Python's documentation recommends for a broken pipe.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence

from .. import __version__
from ..errors import OrthoglideError
from . import certify, constants, design, dk, figures, ik, indices, qaxis, report, sensitivity, verify, workspace
from .support import Parser, UsageError

# in the order of the paper
SUBCOMMANDS = (verify, ik, dk, qaxis, indices, constants, design, certify, workspace, sensitivity, report, figures)


def parser() -> argparse.ArgumentParser:
    top = Parser(prog="orthoglide", description="Verified kinematics and design of the Orthoglide.")
    top.add_argument("--version", action="version", version=f"orthoglide-sym {__version__}")
    sub = top.add_subparsers(dest="command", required=True, parser_class=Parser)
    for command in SUBCOMMANDS:
        command.register(sub)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = parser().parse_args(argv)
        status = args.run(args)
    except (UsageError, OrthoglideError) as exc:
        print(f"orthoglide: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # so that the exit-time flush is silent too
        return 1
    return int(status or 0)
