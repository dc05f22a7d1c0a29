"""The record's formulas typeset: LaTeX and presentation MathML, with the symbols named as the paper writes them.

The SymPy symbols of `model` keep their short names (px, rx, ...), which every generated module uses;
the printers show them as p_x, rho_x through one symbol-name map, `SYMBOL_NAMES`. A statement of the
record is prose (str), a formula (a SymPy object), or `Prose` mixing both in reading order; `parts` turns
it into what the report renders: text, or a formula as LaTeX (for Markdown and notebooks) and as
MathML (for the HTML page, which browsers typeset natively, with no script and no network).
"""

from __future__ import annotations

import html
import re
from dataclasses import dataclass
from typing import Any

import sympy as sp
from sympy.printing.mathml import MathMLPresentationPrinter

from .model import px, py, pz, rx, ry, rz


@dataclass(frozen=True, init=False)
class Prose:
    """Text and formulas in reading order: Prose("rho_1 in [", sp.sqrt(2) / 2, ", 1)")."""

    pieces: tuple[str | sp.Basic | sp.MatrixBase, ...]

    def __init__(self, *pieces: str | sp.Basic | sp.MatrixBase) -> None:
        object.__setattr__(self, "pieces", pieces)


Statement = str | sp.Basic | sp.MatrixBase | Prose

# SymPy-style names (base_subscript) for the printers: p_x prints as p with subscript x, rho_x as ρ with x
SYMBOL_NAMES = {px: "p_x", py: "p_y", pz: "p_z", rx: "rho_x", ry: "rho_y", rz: "rho_z"}
_LATEX_NAMES = {s: sp.latex(sp.Symbol(name)) for s, name in SYMBOL_NAMES.items()}
_KEPT_ENTITIES = {"&lt;", "&gt;", "&amp;", "&quot;"}


class _MathML(MathMLPresentationPrinter):
    """SymPy's presentation MathML printer with the symbol-name map (SymPy's own ignores `symbol_names`)."""

    def _print_Symbol(self, sym: sp.Symbol, style: str = "plain") -> Any:
        return super()._print_Symbol(sp.Symbol(SYMBOL_NAMES.get(sym, sym.name)), style)


def latex(expr: Any, **settings: Any) -> str:
    """LaTeX (math mode, unless `settings` say otherwise) of a formula, symbols named as in the paper."""
    return str(sp.latex(expr, symbol_names=_LATEX_NAMES, **settings))


def mathml(expr: sp.Basic | sp.MatrixBase) -> str:
    """A `<math>` element of presentation MathML (MathML Core: no mfenced), characters instead of named entities."""
    body = _MathML({"mat_delim": "["}).doprint(expr)
    body = re.sub(r"&#?\w+;", lambda m: m.group(0) if m.group(0) in _KEPT_ENTITIES else html.unescape(m.group(0)), body)
    return "<math>" + body.replace("<mo>-</mo>", "<mo>\u2212</mo>") + "</math>"


def _pieces(statement: Statement) -> tuple[Any, ...]:
    return statement.pieces if isinstance(statement, Prose) else (statement,)


def text(statement: Statement) -> str:
    """Plain-text form of a statement: prose as is, formulas as SymPy's `sstr`."""
    return "".join(p if isinstance(p, str) else sp.sstr(p, order="lex") for p in _pieces(statement))


def parts(statement: Statement) -> list[dict[str, str]] | None:
    """The statement as parts {"text": prose} and {"latex": ..., "mathml": ...}; None for prose only."""
    pieces = _pieces(statement)
    if all(isinstance(p, str) for p in pieces):
        return None
    return [{"text": p} if isinstance(p, str) else {"latex": latex(p), "mathml": mathml(p)} for p in pieces if not (isinstance(p, str) and not p)]


def init_printing() -> None:
    """SymPy's notebook display (LaTeX, typeset by Jupyter) with the paper's symbol names."""
    sp.init_printing(use_latex="mathjax", latex_printer=latex)
