"""The proof-checking notebooks (notebooks/*.py, jupytext percent scripts), executed in a Jupyter kernel.

This needs the extra `notebooks` (jupytext, nbclient, nbformat, ipykernel) and a source checkout: the
notebooks re-derive with `derivations` and SymPy, which the installed package does not ship. Each runs
in a kernel started in its own folder, as Jupyter starts it, and is written out executed (.ipynb).
"""

from __future__ import annotations

import re
import subprocess
from collections.abc import Callable
from pathlib import Path
from typing import Any

from .atomic import write_atomic
from .errors import InputError, OrthoglideError
from .validate import show

SOURCE = Path(__file__).resolve().parent.parent / "notebooks"  # in a source checkout
TIMEOUT = 300  # seconds a cell may take


class NotebookError(OrthoglideError):
    """A notebook raised in one of its cells."""


def sources(folder: Path = SOURCE) -> list[Path]:
    """The notebooks of a section each, in order (section2_*.py ... section6_*.py)."""
    found = sorted(folder.glob("section*.py")) if folder.is_dir() else []
    if not found:
        raise InputError(f"no notebooks in {str(folder)!r}: they are in the source repository (notebooks/), not in the installed package")
    return found


def selected(folder: Path = SOURCE, only: str | None = None) -> list[Path]:
    """The notebooks of `folder`, or the one whose name starts with `only`; InputError naming --only if none does."""
    chosen = [p for p in sources(folder) if only is None or p.stem.startswith(only)]
    if not chosen:
        raise InputError(f"--only: no notebook named {show(only)}; there are {', '.join(p.stem for p in sources(folder))}")
    return chosen


def execute(path: Path, cwd: Path | None = None) -> Any:
    """The notebook `path` executed in a fresh python3 kernel started in `cwd` (default: its folder); the nbformat notebook."""
    try:
        import jupytext
        from nbclient import NotebookClient
        from nbclient.exceptions import CellExecutionError
    except ImportError as exc:
        raise InputError(f"running notebooks needs the extra 'notebooks' ({exc}): pip install 'orthoglide-sym[notebooks]'") from None
    notebook = jupytext.read(path)
    client = NotebookClient(notebook, timeout=TIMEOUT, kernel_name="python3", resources={"metadata": {"path": str(cwd or path.parent)}})
    try:
        client.execute(stderr=subprocess.DEVNULL)  # the kernel's own log (a cell's errors are in its outputs)
    except CellExecutionError as exc:
        lines = re.sub(r"\x1b\[[0-9;]*m", "", str(exc)).strip().splitlines()
        raise NotebookError(f"{path.name} failed: {lines[-1] if lines else type(exc).__name__}") from None
    return notebook


def write_notebooks(out: Path, only: str | None = None, folder: Path = SOURCE,
                    progress: Callable[[float, float, str], None] | None = None) -> list[Path]:
    """Execute every notebook of `folder` (or the one whose name starts with `only`) into out/NAME.ipynb."""
    import nbformat

    chosen = selected(folder, only)
    written = []
    for k, path in enumerate(chosen):
        if progress:
            progress(k, len(chosen), path.stem)
        target = out / f"{path.stem}.ipynb"
        write_atomic(target, nbformat.writes(execute(path)))
        written.append(target)
    if progress:
        progress(len(chosen), len(chosen), "done")
    return written
