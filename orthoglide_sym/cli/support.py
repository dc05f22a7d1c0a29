"""Shared pieces of the command line: the one-line-error parser and safe number parsing."""

from __future__ import annotations

import argparse
import json
import tempfile
from collections.abc import Iterable
from pathlib import Path
from typing import Any, NoReturn

from ..errors import InputError, OrthoglideError
from ..validate import cut, real, show


class UsageError(Exception):
    """A malformed command line (reported in one line, exit status 2)."""


class Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise UsageError(" ".join(map(cut, message.split(" "))))  # argparse repeats the values it refuses in full


def number(text: str) -> float:
    """A finite real written in ASCII, for argparse (no eval: float() only)."""
    try:
        return real("value", float(_ascii(text)))
    except (ValueError, OrthoglideError):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {show(text)}") from None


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


def fmt(values: Iterable[float]) -> str:
    return "(" + ", ".join(f"{v:.10g}" for v in values) + ")"


def sign(text: str) -> int:
    """+ / +1 / 1 or - / -1, for argparse."""
    if text in ("+", "+1", "1"):
        return 1
    if text in ("-", "-1"):
        return -1
    raise argparse.ArgumentTypeError(f"expected + or -, got {show(text)}")


def output_folder(option: str, text: str, sub: str | None = None) -> Path:
    """The folder `text` (/ `sub`), created if need be; InputError naming `option` when it cannot be written."""
    if not text.strip():
        raise InputError(f"{option} must name a folder, got {show(text)}")
    path = Path(text) / sub if sub else Path(text)
    try:
        path.mkdir(parents=True, exist_ok=True)
        tempfile.TemporaryFile(dir=path).close()
    except OSError as exc:
        raise InputError(f"{option}: cannot write to the folder {show(str(path))}: {exc.strerror or exc}") from None
    return path


def output_file(option: str, text: str) -> Path:
    """The file `text`, checked writable before any work (its folder must exist); InputError naming `option`."""
    path = Path(text)
    try:
        if not text.strip() or path.is_dir():
            raise InputError(f"{option} must name a file, got {show(text)}")
        tempfile.TemporaryFile(dir=path.parent).close()
    except OSError as exc:
        raise InputError(f"{option}: cannot write to the folder of {show(text)}: {exc.strerror or exc}") from None
    return path
