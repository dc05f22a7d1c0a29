"""The one progress bar of the command line: a line on stderr for long computations (off when stderr is not a terminal)."""

from __future__ import annotations

import sys
from typing import TextIO

WIDTH = 30


class Bar:
    """Callable as progress(done, total[, detail]); draws `label [#####.....]  50%  detail` in place, a newline at the end."""

    def __init__(self, label: str, stream: TextIO | None = None) -> None:
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.shown: tuple[int, str] | None = None

    def __call__(self, done: float, total: float, detail: str = "") -> None:
        fraction = min(max(done / total, 0.0), 1.0) if total > 0 else 1.0
        percent = int(100 * fraction)
        if (percent, detail) == self.shown:
            return
        self.shown = (percent, detail)
        filled = int(WIDTH * fraction)
        self.stream.write(f"\r{self.label} [{'#' * filled}{'.' * (WIDTH - filled)}] {percent:3d}%" + (f"  {detail}" if detail else ""))
        if done >= total:
            self.stream.write("\n")
        self.stream.flush()


def bar(label: str, quiet: bool) -> Bar | None:
    """A Bar on stderr, or None when `quiet` or stderr is not a terminal."""
    return None if quiet or not sys.stderr.isatty() else Bar(label)
