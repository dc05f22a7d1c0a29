"""The `orthoglide` command (also `python -m orthoglide_sym`): one module a subcommand.

Bad input is one line on stderr and exit status 2; numbers are parsed with float() or int(), in
ASCII only, never evaluated. Output that cannot be written (a full disk, a character the output's
encoding lacks) is one line and status 1; a reader that closes the output early (`orthoglide
verify | head -1`) ends the command quietly with status 1, as Python's documentation recommends
for a broken pipe; an interrupt (Ctrl-C) is one line and status 130 (128 + SIGINT).
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from importlib import import_module

from .. import __version__
from ..errors import OrthoglideError
from .support import Parser, UsageError

# in the order of the paper
SUBCOMMANDS = (
    "verify", "ik", "dk", "qaxis", "indices", "constants", "design", "certify", "workspace", "sensitivity", "report", "figures", "notebooks", "codegen"
)


def parser(argv: Sequence[str] = ()) -> argparse.ArgumentParser:
    """The parser; when argv names a subcommand, of it alone (only its module is imported)."""
    top = Parser(prog="orthoglide", description="Verified kinematics and design of the Orthoglide.")
    top.add_argument("--version", action="version", version=f"orthoglide-sym {__version__}")
    sub = top.add_subparsers(dest="command", required=True, parser_class=Parser)
    named = next((a for a in argv if not a.startswith("-")), None)
    for name in [named] if named in SUBCOMMANDS else SUBCOMMANDS:
        import_module(f"{__name__}.{name}").register(sub)
    return top


def main(argv: Sequence[str] | None = None) -> int:
    try:
        argv = sys.argv[1:] if argv is None else list(argv)
        args = parser(argv).parse_args(argv)
        status = args.run(args)  # None, or an exit status (certify --check: 1 when a certificate fails)
        sys.stdout.flush()  # a write error of buffered output shows here, not at exit
    except (UsageError, OrthoglideError) as exc:
        print(f"orthoglide: error: {exc}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        _discard_stdout()
        return 1
    except (OSError, UnicodeEncodeError) as exc:
        reason = exc.strerror if isinstance(exc, OSError) and exc.strerror else exc
        print(f"orthoglide: error: cannot write the output: {reason}", file=sys.stderr)
        _discard_stdout()
        return 1
    except KeyboardInterrupt:
        print(("\n" if sys.stderr.isatty() else "") + "orthoglide: interrupted", file=sys.stderr)  # off the progress bar's line
        return 130
    return int(status or 0)


def _discard_stdout() -> None:
    """Point standard output at the null device, so that the exit-time flush of what is left is silent too."""
    try:
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
    except (OSError, ValueError):  # no file descriptor: an in-memory stream, nothing flushes it at exit
        pass
