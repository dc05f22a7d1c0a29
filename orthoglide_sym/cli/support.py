"""Shared pieces of the command line: the one-line-error parser, its subcommands' help, safe number parsing."""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING, Any, NoReturn

from ..errors import InputError
from ..validate import cut, labelled, show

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
        raise UsageError(" ".join(map(cut, message.split(" "))))  # argparse repeats the values it refuses in full


def command(sub: Any, name: str, summary: str, *, units: str, examples: Sequence[str]) -> Parser:
    """A subcommand's parser whose --help ends with the units of its lengths and examples."""
    lines = [f"units: {units}", "", "examples:", *(f"  orthoglide {e}" for e in examples)]
    return sub.add_parser(name, help=summary, description=summary[0].upper() + summary[1:] + ".", epilog="\n".join(lines),  # type: ignore[no-any-return]
                          formatter_class=argparse.RawDescriptionHelpFormatter)


def runs(p: Parser, run: Callable[[argparse.Namespace], int | None], **names: str) -> None:
    """Set the subcommand's work: within it, the runtime's messages name each argument by its flag (--mu for mu),
    and the API's arguments that no flag gives by `names` (what gives them: design="design of --cube and --mu").
    `run` returns None or an exit status."""

    def labelled_run(args: argparse.Namespace) -> int | None:
        with labelled(p.flags | names):
            return run(args)

    p.set_defaults(run=labelled_run)


def number(text: str) -> float:
    """A finite real written in ASCII, for argparse (no eval: float() only)."""
    try:
        x = float(_ascii(text))
    except ValueError:
        x = math.nan
    if not math.isfinite(x):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {show(text)}")
    return x


def whole(text: str) -> int:
    """An integer written in ASCII (int() only); ValueError otherwise."""
    return int(_ascii(text))


def _ascii(text: str) -> str:
    """`text` if it is ASCII: float() and int() also read other scripts' digits ('١' is 1), which the command line refuses."""
    if not text.isascii():
        raise ValueError("not ASCII")
    return text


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
    raise argparse.ArgumentTypeError(f"expected + or -, got {show(text)}")


def output_folder(option: str, text: str, files: Iterable[str]) -> Path:
    """The folder `text`, ready for `files` (paths relative to it): every target checked before any is
    written (see `atomic`), then the folders created; InputError naming `option` when one cannot be written."""
    import tempfile  # here, as below: the commands that write nothing start without them
    from pathlib import Path

    if not text.strip() or text == "-" or "\0" in text:
        raise InputError(f"{option} must name a folder, got {show(text)}")
    folder = Path(text)
    targets = [folder / name for name in files]
    for writable in {_nearest_existing(option, t.parent) for t in [folder / "_", *targets]}:
        try:
            tempfile.TemporaryFile(dir=writable).close()
        except OSError as exc:
            raise InputError(f"{option}: cannot write to the folder {show(str(writable))}: {exc.strerror or exc}") from None
    for target in targets:
        _check(option, target)
    try:
        for parent in {t.parent for t in targets} | {folder}:
            parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"{option}: cannot create the folder {show(exc.filename or text)}: {exc.strerror or exc}") from None
    return folder


def output_file(option: str, text: str) -> Path:
    """The file `text`, checked writable before any work (its folder must exist); InputError naming `option`."""
    import tempfile
    from pathlib import Path

    if not text.strip() or "\0" in text:
        raise InputError(f"{option} must name a file, got {show(text)}")
    path = Path(text)
    try:
        tempfile.TemporaryFile(dir=path.parent).close()
    except OSError as exc:
        raise InputError(f"{option}: cannot write to the folder of {show(text)}: {exc.strerror or exc}") from None
    _check(option, path)
    return path


def _check(option: str, target: Path) -> None:
    """InputError naming `option` unless `target` is absent or a regular file (atomic.check_target)."""
    from ..atomic import check_target

    try:
        check_target(target)
    except OSError as exc:
        raise InputError(f"{option}: cannot write {show(str(target))}: {exc.strerror or exc}") from None


def _nearest_existing(option: str, path: Path) -> Path:
    """The deepest existing folder on the way to `path`; InputError if a file blocks the way."""
    while not os.path.lexists(path) and path != path.parent:
        path = path.parent
    if not os.path.isdir(path):
        raise InputError(f"{option}: cannot write to the folder {show(str(path))}: it is not a folder")
    return path


def print_paths(paths: Iterable[Path]) -> None:
    """One path a line, as the file system spells it: a name the output's encoding lacks goes out as its bytes."""
    text = "".join(f"{path}\n" for path in paths)
    try:
        sys.stdout.write(text)
    except UnicodeEncodeError:  # e.g. the undecodable byte of a name, held as a lone surrogate
        sys.stdout.flush()
        sys.stdout.buffer.write(os.fsencode(text))
