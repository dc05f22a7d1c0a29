"""Shared pieces of the command line: the one-line-error parser, its subcommands' help, safe number parsing."""

from __future__ import annotations

import argparse
import json
import math
import re
from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING, Any, NoReturn

from ..errors import InputError
from ..validate import labelled

if TYPE_CHECKING:
    from pathlib import Path

NEGATIVE_NUMBER = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$|^-(inf|infinity|nan)$", re.IGNORECASE)
"""What argparse reads as a (negative) value, not as an option: -1, -0.5, -.5, -1e-5, -1E+3, -inf."""


class UsageError(Exception):
    """A malformed command line (reported in one line, exit status 2)."""


class Parser(argparse.ArgumentParser):
    """One-line errors; negative numbers in any float() form are values (`orthoglide ik -1e-5 0 0`); records
    each option's flag, by which the messages of the runtime then name the argument (see `command`)."""

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        self.flags: dict[str, str] = {}
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = NEGATIVE_NUMBER

    def add_argument(self, *args: Any, **kwargs: Any) -> argparse.Action:
        action = super().add_argument(*args, **kwargs)
        if action.option_strings:
            self.flags[action.dest] = action.option_strings[0]
        return action

    def error(self, message: str) -> NoReturn:
        raise UsageError(message)


def command(sub: Any, name: str, summary: str, *, units: str, examples: Sequence[str]) -> Parser:
    """A subcommand's parser whose --help ends with the units of its lengths and examples."""
    lines = [f"units: {units}", "", "examples:", *(f"  orthoglide {e}" for e in examples)]
    return sub.add_parser(name, help=summary, description=summary[0].upper() + summary[1:] + ".", epilog="\n".join(lines),  # type: ignore[no-any-return]
                          formatter_class=argparse.RawDescriptionHelpFormatter)


def runs(p: Parser, run: Callable[[argparse.Namespace], None], **names: str) -> None:
    """Set the subcommand's work: within it, the runtime's messages name each argument by its flag (--mu for mu),
    and the API's arguments that no flag gives by `names` (what gives them: design="design of --cube and --mu")."""

    def labelled_run(args: argparse.Namespace) -> None:
        with labelled(p.flags | names):
            run(args)

    p.set_defaults(run=labelled_run)


def number(text: str) -> float:
    """A finite real, for argparse (no eval: float() only)."""
    try:
        x = float(text)
    except ValueError:
        x = math.nan
    if not math.isfinite(x):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return x


def emit(args: argparse.Namespace, data: dict[str, Any], text: str) -> None:
    print(json.dumps(data, indent=2) if args.json else text)


def fmt(values: Iterable[float], digits: int = 10) -> str:
    return "(" + ", ".join(f"{v:.{digits}g}" for v in values) + ")"


def sign(text: str) -> int:
    """+ / +1 / 1 or - / -1, for argparse."""
    if text in ("+", "+1", "1"):
        return 1
    if text in ("-", "-1"):
        return -1
    raise argparse.ArgumentTypeError(f"expected + or -, got {text!r}")


def output_folder(option: str, text: str, sub: str | None = None) -> Path:
    """The folder `text` (/ `sub`), created if need be; InputError naming `option` when it cannot be written."""
    import tempfile  # here, as below: the commands that write nothing start without them
    from pathlib import Path

    if not text.strip():
        raise InputError(f"{option} must name a folder, got {text!r}")
    path = Path(text) / sub if sub else Path(text)
    try:
        path.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
    except OSError as exc:
        raise InputError(f"{option}: cannot write to the folder {str(path)!r}: {exc.strerror or exc}") from None
    return path


def output_file(option: str, text: str) -> Path:
    """The file `text`, checked writable before any work (its folder must exist); InputError naming `option`."""
    import tempfile
    from pathlib import Path

    path = Path(text)
    try:
        if not text.strip() or path.is_dir():
            raise InputError(f"{option} must name a file, got {text!r}")
        tempfile.TemporaryFile(dir=path.parent).close()
    except OSError as exc:
        raise InputError(f"{option}: cannot write to the folder of {text!r}: {exc.strerror or exc}") from None
    return path
