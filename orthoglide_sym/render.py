"""A small document model and its two renderers: Markdown for GitHub, and one HTML page with MathML.

The report (`report.py`) walks the claim record once into blocks; `markdown(blocks)` and `html(blocks)`
render the same blocks, so the two files cannot drift apart. Formulas arrive typeset (`Math`: the
LaTeX and the presentation MathML that the derivations printed); browsers render MathML natively, so
the page runs no script and makes no request. Standard library only.
"""

from __future__ import annotations

import html as _html
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

# ---------------------------------------------------------------------------- inline content


@dataclass(frozen=True)
class Text:
    text: str


@dataclass(frozen=True)
class Math:
    """A formula: LaTeX (math mode) for Markdown, a `<math>` element for HTML."""

    latex: str
    mathml: str


@dataclass(frozen=True)
class Link:
    """A link to an anchor of the same document."""

    text: str
    target: str


@dataclass(frozen=True)
class Badge:
    """A verdict, optionally linking to an anchor."""

    verdict: str
    target: str | None = None


Inline = Text | Math | Link | Badge
Inlines = tuple[Inline, ...]


def inlines(parts: Sequence[dict[str, str]] | None, plain: str | None) -> Inlines:
    """A statement of the claim record: its typeset parts (`*_math`), or its plain text when it is prose."""
    if not parts:
        return (Text(plain),) if plain else ()
    return tuple(Text(p["text"]) if "text" in p else Math(p["latex"], p["mathml"]) for p in parts)


# ---------------------------------------------------------------------------- blocks


@dataclass(frozen=True)
class Heading:
    level: int
    text: str
    anchor: str | None = None


@dataclass(frozen=True)
class Paragraph:
    text: Inlines


@dataclass(frozen=True)
class Table:
    header: tuple[str, ...]
    rows: tuple[tuple[Inlines, ...], ...]
    css: str = ""


@dataclass(frozen=True)
class Entry:
    """One claim: an anchored title, its verdict and method, labelled statements, and its evidence (collapsed).

    `fields` are (label, content) pairs; the Markdown file lists them all, the HTML page shows those named by
    the `columns` of its `Entries` as columns and the others under the title.
    """

    anchor: str
    label: str
    title: str
    verdict: str
    method: str
    fields: tuple[tuple[str, Inlines], ...]
    evidence: str
    links: tuple[Link, ...] = ()


@dataclass(frozen=True)
class Entries:
    """Claims shown together: a table on the HTML page (its column labels in `columns`), a list in Markdown."""

    columns: tuple[str, ...]
    entries: tuple[Entry, ...]


@dataclass(frozen=True)
class Figure:
    caption: str
    path: str  # relative to the Markdown file
    alternative: str  # relative path of the vector version
    embedded: str  # data URI for the HTML page


@dataclass(frozen=True)
class Document:
    title: str
    blocks: tuple[Heading | Paragraph | Table | Entries | Figure, ...] = field(default_factory=tuple)


# ---------------------------------------------------------------------------- Markdown (GitHub)

_MD_SPECIAL = re.compile(r"([\\`*\[\]<>|$#]|(?<![A-Za-z0-9])_|_(?![A-Za-z0-9]))")  # an underscore inside a word is no emphasis


def _md_text(text: str) -> str:
    return _MD_SPECIAL.sub(r"\\\1", text).replace("\n", " ")


def _md_display(latex: str) -> bool:
    return "\\begin" in latex or len(latex) > 90


def _md_inline(item: Inline) -> str:
    if isinstance(item, Text):
        return _md_text(item.text)
    if isinstance(item, Math):
        return f"$`{item.latex}`$"  # GitHub's inline math that Markdown does not touch
    if isinstance(item, Link):
        return f"[{_md_text(item.text)}](#{item.target})"
    return f"[**{item.verdict}**](#{item.target})" if item.target else f"**{item.verdict}**"


def _md_inlines(items: Inlines) -> str:
    return "".join(_md_inline(i) for i in items)


def _md_statement(label: str, items: Inlines) -> list[str]:
    """A labelled statement: a lone long formula as a display block, anything else on one line."""
    if len(items) == 1 and isinstance(items[0], Math) and _md_display(items[0].latex):
        return [f"*{label}*", "", "```math", items[0].latex.replace("\n", " "), "```", ""]
    return [f"*{label}*: {_md_inlines(items)}", ""]


def _md_entry(e: Entry) -> list[str]:
    head = f"{_md_inline(Badge(e.verdict))} ({_md_text(e.method)})"
    if e.links:
        head += " · " + ", ".join(_md_inline(link) for link in e.links)
    lines = [f'<a id="{e.anchor}"></a>', "", f"#### {_md_text(e.label)}: {_md_text(e.title)}", "", head, ""]
    for label, items in e.fields:
        if items:
            lines += _md_statement(label, items)
    lines += ["<details><summary>evidence</summary>", "", _md_text(e.evidence), "", "</details>", ""]
    return lines


def markdown(doc: Document) -> str:
    lines = [f"# {_md_text(doc.title)}", ""]
    for block in doc.blocks:
        if isinstance(block, Heading):
            if block.anchor:
                lines += [f'<a id="{block.anchor}"></a>', ""]
            lines += ["#" * block.level + " " + _md_text(block.text), ""]
        elif isinstance(block, Paragraph):
            lines += [_md_inlines(block.text), ""]
        elif isinstance(block, Table):
            lines += ["| " + " | ".join(block.header) + " |", "| " + " | ".join("---" for _ in block.header) + " |"]
            lines += ["| " + " | ".join(_md_inlines(c) for c in row) + " |" for row in block.rows]
            lines.append("")
        elif isinstance(block, Entries):
            for e in block.entries:
                lines += _md_entry(e)
        else:
            lines += [f"![{_md_text(block.caption)}]({block.path})", "", f"{_md_text(block.caption)} ([SVG]({block.alternative}))", ""]
    return "\n".join(lines).rstrip("\n") + "\n"


# ---------------------------------------------------------------------------- HTML (MathML)

TONES = {"confirmed": "#1a7f37", "erratum": "#cf222e", "domain-restricted": "#9a6700", "not-reproduced": "#bc4c00", "pending": "#0969da",
         "definition": "#8250df", "undecided": "#6e7781"}
OTHER_TONE = "#57606a"  # a verdict without a tone of its own

STYLE = """
*, *::before, *::after { box-sizing: border-box; }
body { font: 15px/1.5 system-ui, sans-serif; color: #1f2328; margin: 0 auto; padding: 1rem 1.5rem 3rem; max-width: 80rem; }
h1 { font-size: 1.7rem; margin-bottom: 0.3rem; } h2 { margin-top: 2.2rem; border-bottom: 1px solid #d0d7de; }
h3 { margin-top: 1.6rem; } a { color: #0969da; text-decoration: none; } a:hover { text-decoration: underline; }
nav a { margin-right: 1rem; }
table { border-collapse: collapse; margin: 0.5rem 0 1rem; }
th, td { border: 1px solid #d0d7de; padding: 0.25rem 0.6rem; text-align: left; vertical-align: top; }
th { background: #f6f8fa; }
table.coverage { font-size: 0.9rem; } table.coverage td { padding: 0.1rem 0.6rem; }
.badge { display: inline-block; padding: 0 0.45rem; border-radius: 1rem; color: #fff; font-size: 0.8rem; font-weight: 600;
         white-space: nowrap; background: var(--tone); }
.claims { border-top: 1px solid #d0d7de; margin-bottom: 1rem; }
.claim { display: grid; grid-template-columns: 8.5rem minmax(0, 1.25fr) minmax(0, 1fr) minmax(0, 1fr) 10rem; column-gap: 0.9rem;
         padding: 0.45rem 0.4rem; border-bottom: 1px solid #d0d7de; border-left: 4px solid var(--tone); }
.claim.head { font-weight: 600; background: #f6f8fa; border-left-color: #d0d7de; }
.claim > * { min-width: 0; }
.claim .id { font-family: ui-monospace, monospace; font-size: 0.85rem; overflow-wrap: anywhere; }
.claim details { grid-column: 2 / -1; }
.formula, .statement { overflow-x: auto; overflow-y: hidden; padding-bottom: 2px; }
.note { margin-top: 0.3rem; font-size: 0.92rem; overflow-x: auto; }
.label { color: #57606a; font-size: 0.8rem; text-transform: uppercase; letter-spacing: 0.03em; margin-right: 0.4rem; }
.method { color: #57606a; font-size: 0.85rem; }
details summary { cursor: pointer; color: #57606a; font-size: 0.85rem; }
details p { font-size: 0.9rem; overflow-wrap: anywhere; background: #f6f8fa; padding: 0.5rem 0.7rem; margin: 0.3rem 0; }
.erratum-entry { border-left: 4px solid var(--tone); padding: 0.2rem 0.9rem; margin: 1rem 0; }
.erratum-entry h4 { margin: 0.3rem 0; } .erratum-entry dl { display: grid; grid-template-columns: 7rem minmax(0, 1fr); gap: 0.3rem 0.8rem; }
.erratum-entry dt { color: #57606a; } .erratum-entry dd { margin: 0; min-width: 0; }
figure { display: inline-block; vertical-align: top; width: calc(50% - 1.2rem); margin: 0.6rem; }
figure img { width: 100%; height: auto; } figcaption { font-size: 0.9rem; color: #57606a; }
math { font-family: "STIX Two Math", "Latin Modern Math", "Cambria Math", "DejaVu Math TeX Gyre", math; font-size: 1.05em; }
.formula math { math-style: normal; }
"""


def _h(text: str) -> str:
    return _html.escape(text, quote=True)


def _tone(verdict: str) -> str:
    return f"--tone: {TONES.get(verdict, OTHER_TONE)}"


def _html_inline(item: Inline) -> str:
    if isinstance(item, Text):
        return _h(item.text)
    if isinstance(item, Math):
        return item.mathml
    if isinstance(item, Link):
        return f'<a href="#{_h(item.target)}">{_h(item.text)}</a>'
    badge = f'<span class="badge" style="{_tone(item.verdict)}">{_h(item.verdict)}</span>'
    return f'<a href="#{_h(item.target)}">{badge}</a>' if item.target else badge


def _html_inlines(items: Inlines) -> str:
    return "".join(_html_inline(i) for i in items)


def _html_statement(items: Inlines) -> str:
    css = "formula" if len(items) == 1 and isinstance(items[0], Math) else "statement"
    return f'<div class="{css}">{_html_inlines(items)}</div>' if items else ""


def _evidence(text: str) -> str:
    return f"<details><summary>evidence</summary><p>{_h(text)}</p></details>"


def _html_row(e: Entry, columns: tuple[str, ...]) -> str:
    shown = dict(e.fields)
    notes = "".join(f'<div class="note"><span class="label">{_h(label)}</span>{_html_inlines(items)}</div>'
                    for label, items in e.fields if label not in columns and items)
    cells = "".join(f"<div>{_html_statement(shown.get(c, ()))}</div>" for c in columns)
    links = "".join(f"<br>{_html_inline(link)}" for link in e.links)
    return (f'<div class="claim" id="{_h(e.anchor)}" style="{_tone(e.verdict)}">'
            f'<div class="id"><a href="#{_h(e.anchor)}">{_h(e.label)}</a></div>'
            f"<div>{_h(e.title)}{notes}</div>{cells}"
            f'<div>{_html_inline(Badge(e.verdict))}<br><span class="method">{_h(e.method)}</span>{links}</div>'
            f"{_evidence(e.evidence)}</div>")


def _html_stacked(e: Entry) -> str:
    rows = "".join(f"<dt>{_h(label)}</dt><dd>{_html_statement(items)}</dd>" for label, items in e.fields if items)
    links = " · ".join(_html_inline(link) for link in e.links)
    return (f'<section class="erratum-entry" id="{_h(e.anchor)}" style="{_tone(e.verdict)}">'
            f"<h4>{_h(e.label)}: {_h(e.title)}</h4>"
            f'<div>{_html_inline(Badge(e.verdict))} <span class="method">{_h(e.method)}</span>'
            f"{' · ' + links if links else ''}</div><dl>{rows}</dl>{_evidence(e.evidence)}</section>")


def _html_block(block: Heading | Paragraph | Table | Entries | Figure) -> str:
    if isinstance(block, Heading):
        anchor = f' id="{_h(block.anchor)}"' if block.anchor else ""
        return f"<h{block.level}{anchor}>{_h(block.text)}</h{block.level}>"
    if isinstance(block, Paragraph):
        return f"<p>{_html_inlines(block.text)}</p>"
    if isinstance(block, Table):
        head = "".join(f"<th>{_h(h)}</th>" for h in block.header)
        body = "".join("<tr>" + "".join(f"<td>{_html_inlines(c)}</td>" for c in row) + "</tr>" for row in block.rows)
        css = f' class="{_h(block.css)}"' if block.css else ""
        return f"<table{css}><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
    if isinstance(block, Entries):
        if not block.columns:
            return "\n".join(_html_stacked(e) for e in block.entries)
        head = '<div class="claim head"><div>id</div><div>claim</div>' + "".join(f"<div>{_h(c)}</div>" for c in block.columns) + "<div>verdict</div></div>"
        return '<div class="claims">' + head + "\n".join(_html_row(e, block.columns) for e in block.entries) + "</div>"
    return (f'<figure><img alt="{_h(block.caption)}" src="{block.embedded}">'
            f'<figcaption>{_h(block.caption)} (<a href="{_h(block.alternative)}">SVG</a>)</figcaption></figure>')


def html(doc: Document) -> str:
    """One standalone page: inline style, MathML, figures as data URIs; no script, nothing fetched."""
    body = "\n".join(_html_block(b) for b in doc.blocks)
    return ("<!DOCTYPE html>\n"
            f'<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">'
            f"<title>{_h(doc.title)}</title><style>{STYLE}</style></head>\n<body>\n<h1>{_h(doc.title)}</h1>\n{body}\n</body></html>\n")


def table_html(caption: str, header: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    """A plain HTML table of values (for Jupyter's `_repr_html_`): numbers with 6 significant digits."""
    def cell(v: Any) -> str:
        if isinstance(v, float):
            return f"{v:.6g}"
        if isinstance(v, (list, tuple)):
            return "[" + ", ".join(cell(x) for x in v) + "]"
        return _h("" if v is None else str(v))

    head = "".join(f"<th>{_h(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{cell(v)}</td>" for v in row) + "</tr>" for row in rows)
    return f"<table><caption>{_h(caption)}</caption><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
