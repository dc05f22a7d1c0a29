"""Shared pieces of the command line: the one-line-error parser and safe number parsing."""

from __future__ import annotations

import argparse
import json
from collections.abc import Iterable
from typing import Any, NoReturn

from .errors import OrthoglideError
from .validate import real


class UsageError(Exception):
    """A malformed command line (reported in one line, exit status 2)."""


class Parser(argparse.ArgumentParser):
    def error(self, message: str) -> NoReturn:
        raise UsageError(message)


def number(text: str) -> float:
    """A finite real, for argparse (no eval: float() only)."""
    try:
        return real("value", text)
    except OrthoglideError:
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}") from None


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
    raise argparse.ArgumentTypeError(f"expected + or -, got {text!r}")
