"""A one-line progress bar on stderr for long computations (off when stderr is not a terminal)."""

from __future__ import annotations

import sys
from typing import TextIO

WIDTH = 30


class Bar:
    """Callable as progress(done, total); draws `label [#####.....]  50%` in place, and a newline at the end."""

    def __init__(self, label: str, stream: TextIO | None = None) -> None:
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.shown = -1

    def __call__(self, done: int, total: int) -> None:
        percent = 100 * done // max(total, 1)
        if percent == self.shown:
            return
        self.shown = percent
        filled = WIDTH * done // max(total, 1)
        self.stream.write(f"\r{self.label} [{'#' * filled}{'.' * (WIDTH - filled)}] {percent:3d}%")
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


def bar(label: str, quiet: bool) -> Bar | None:
    """A Bar on stderr, or None when `quiet` or stderr is not a terminal."""
    return None if quiet or not sys.stderr.isatty() else Bar(label)
