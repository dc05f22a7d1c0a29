"""The verification report, from the claim record: one walk (`document`), rendered as Markdown and as HTML.

Formulas are the LaTeX and MathML that the derivations printed into the record (`*_math`), so no SymPy
is needed here. The HTML page is standalone: MathML (typeset by the browser), inline style, the figures
embedded as SVG data URIs; it runs no script and fetches nothing. The Markdown file reads on GitHub
(math in $`...`$ and ```math blocks, evidence in <details>) and links the figures in figures/.
"""

from __future__ import annotations

import base64
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from . import claims as record
from .atomic import write_atomic
from .coverage import coverage, missing
from .plotting.data import CAPTIONS
from .render import Badge, Document, Entries, Entry, Figure, Heading, Inlines, Link, Paragraph, Table, Text, html, inlines, markdown

PAPER = "Pashkevich, Wenger, Chablat: Design Strategies for the Geometric Synthesis of Orthoglide-type Mechanisms"
TITLE = "Verification report"
SECTIONS = {
    "2": "Orthoglide kinematics",
    "3": "Jacobian analysis",
    "4": "Dexterity-based design",
    "5": "Workspace-based design",
    "6": "Numerical examples",
}
COLUMNS = ("printed", "derived")  # the statements shown as columns of the claims table


def _section(claim: dict[str, Any]) -> str:
    top = claim["section"].split(".")[0]
    return f"Section {claim['section']}" + (f" ({SECTIONS[top]})" if top in SECTIONS else "")


def _grouped(entries: list[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    groups: dict[str, list[dict[str, Any]]] = {}
    for c in entries:
        groups.setdefault(_section(c), []).append(c)
    return groups


def _statements(c: dict[str, Any]) -> tuple[tuple[str, Inlines], ...]:
    fields = [("printed", inlines(c.get("paper_math"), c["paper"])), ("derived", inlines(c.get("derived_math"), c["derived"]))]
    if c.get("corrected"):
        fields.append(("corrected", inlines(c.get("corrected_math"), c["corrected"])))
    if c.get("domain"):
        fields.append(("holds on", (Text(c["domain"]),)))
    return tuple(fields)


def _entry(c: dict[str, Any], anchor: str, links: tuple[Link, ...] = ()) -> Entry:
    return Entry(anchor, c["id"], c["title"], c["verdict"], c["method"], _statements(c), c["evidence"], links)


def document(figures: Sequence[Figure] = ()) -> Document:
    """The report as blocks: summary, coverage index, errata, claims by section, figures."""
    entries = record.claims()
    counts = record.summary(entries)
    meta = record.record()
    errata = [c for c in entries if c["verdict"] == "erratum"]
    blocks: list[Any] = [
        Paragraph((Text(f"{PAPER}: {len(entries)} claims of the paper, each re-derived from the constraint equations (1) and compared with "
                        f"the printed form; generated from the claim record ({meta['generator']}; regenerate it with "
                        f"{meta['regenerate']}). Formulas are typeset from the record; nothing is fetched."),)),
        Paragraph(_joined([Link(label, anchor) for label, anchor in
                           (("Summary", "summary"), ("Coverage", "coverage"), ("Errata", "errata"), ("Claims", "claims"), ("Figures", "figures"))], " · ")),
        Heading(2, "Summary", "summary"),
        Table(("verdict", "claims"), tuple(((Badge(v),), (Text(str(n)),)) for v, n in counts.items()) + (((Text("total"),), (Text(str(len(entries))),)),)),
    ]
    rows = coverage(entries)
    absent = missing(entries)
    blocks += [
        Heading(2, "Coverage of the paper", "coverage"),
        Paragraph((Text(f"{len(rows)} items (equations (1)-(39), Tables 1-4, the propositions, the Corollary, the numbers of "
                        f"Sections 5-6): {len(rows) - len(absent)} have claims, {len(absent)} have none"
                        + (": " + ", ".join(i.label for i in absent) if absent else "") + "."),)),
        Table(("item", "claims"), tuple(((Text(item.label),), _joined([Link(i, i) for i in found]) if found else (Text("none"),))
                                        for item, found in rows), "coverage"),
        Heading(2, "Errata", "errata"),
        Paragraph((Text(f"{len(errata)} printed statements differ from the derivation; each with its corrected form and the evidence."),)),
        Entries((), tuple(_entry(c, f"erratum-{c['id']}", (Link("the claim", c["id"]),)) for c in errata)),
        Heading(2, "Claims", "claims"),
    ]
    for section, group in _grouped(entries).items():
        blocks += [Heading(3, section),
                   Entries(COLUMNS, tuple(_entry(c, c["id"], (Link("erratum", f"erratum-{c['id']}"),) if c["verdict"] == "erratum" else ())
                                          for c in group))]
    blocks.append(Heading(2, "Figures", "figures"))
    if figures:
        blocks += list(figures)
    else:
        blocks.append(Paragraph((Text("Not drawn in this run (--no-figures); drawing them needs the optional extra: "
                                      "pip install 'orthoglide-sym[figures]'."),)))
    return Document(TITLE, tuple(blocks))


def _joined(items: list[Link], separator: str = ", ") -> Inlines:
    out: list[Any] = []
    for k, item in enumerate(items):
        out += [Text(separator)] if k else []
        out.append(item)
    return tuple(out)


def figure_blocks(folder: Path, names: Sequence[str]) -> list[Figure]:
    """The figures `names` found in `folder` (NAME.png, NAME.svg), the SVG embedded for the HTML page."""
    blocks = []
    for n in names:
        svg = base64.b64encode((folder / f"{n}.svg").read_bytes()).decode("ascii")
        blocks.append(Figure(CAPTIONS[n], f"{folder.name}/{n}.png", f"{folder.name}/{n}.svg", f"data:image/svg+xml;base64,{svg}"))
    return blocks


def write_report(out: Path, figure_names: Sequence[str]) -> list[Path]:
    """report.md and report.html in `out`, with the figures `figure_names` found in out/figures/."""
    doc = document(figure_blocks(out / "figures", figure_names))
    paths = [out / "report.md", out / "report.html"]
    write_atomic(paths[0], markdown(doc))
    write_atomic(paths[1], html(doc))
    return paths
