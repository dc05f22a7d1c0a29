"""The paper's figures, one function a figure: `fig3`, `fig5`, `fig6`, `fig7`, `fig9a`, `fig9b`, `fig10`, `fig11a`, `fig11b`.

Each takes `ax=None` (Fig. 3: `axes=None`, two Axes) and its parameters, draws, and returns the matplotlib
Figure; `write_figures(out)` writes them all as PNG and SVG. Importing this package imports no matplotlib
(the optional extra `figures`) and chooses no backend: the drawing module (`figures`) is imported when one
of these names is first used. The numbers behind each figure are in `data` (numpy only).
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

__all__ = ["fig3", "fig5", "fig6", "fig7", "fig9a", "fig9b", "fig10", "fig11a", "fig11b", "write_figures", "FIGURES"]


def __getattr__(name: str) -> Any:
    if name in __all__:
        return getattr(import_module(".figures", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
