"""The verification report, as Markdown and as a standalone HTML page, from the claim record.

Formulas are the LaTeX that SymPy printed when the record was generated (`paper_latex`,
`derived_latex`), so no SymPy is needed here. The HTML page keeps that LaTeX as text between
\\( \\) and loads MathJax only as an enhancement: without network it stays readable as LaTeX
source. Figures are linked from the Markdown and embedded (PNG data URIs) in the HTML page.
"""

from __future__ import annotations

import base64
import html
from pathlib import Path
from typing import Any

from . import claims as record
from .atomic import write_atomic
from .coverage import coverage, missing
from .plotting.data import CAPTIONS

PAPER = "Pashkevich, Wenger, Chablat: Design Strategies for the Geometric Synthesis of Orthoglide-type Mechanisms"
SECTIONS = {
    "2": "Orthoglide kinematics",
    "3": "Jacobian analysis",
    "4": "Dexterity-based design",
    "5": "Workspace-based design",
    "6": "Numerical examples",
}
MATHJAX = "https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-chtml.js"


def _section(claim: dict[str, Any]) -> str:
    top = claim["section"].split(".")[0]
    return f"Section {claim['section']}" + (f" ({SECTIONS[top]})" if top in SECTIONS else "")


def _grouped(entries: list[dict[str, Any]]) -> dict[str, list[dict[str, Any]]]:
    groups: dict[str, list[dict[str, Any]]] = {}
    for c in entries:
        groups.setdefault(_section(c), []).append(c)
    return groups


# ---------------------------------------------------------------------------- Markdown


def _md_cell(text: str | None) -> str:
    """Text for a Markdown table cell: pipes escaped, on one line."""
    return (text or "").replace("|", "\\|").replace("\n", " ")


def _md_line(text: str | None) -> str:
    """Text for a Markdown paragraph or list item: on one line."""
    return (text or "").replace("\n", " ")


def _md_formula(latex: str | None, plain: str) -> str:
    if latex:
        return "$" + latex.replace("|", "\\vert ").replace("\n", " ") + "$"
    return _md_cell(plain)


def markdown(figures: list[str]) -> str:
    """The report as Markdown; `figures` names the figures present in figures/ (NAME.png)."""
    entries = record.claims()
    counts = record.summary(entries)
    lines = [f"# Verification report: {PAPER}", ""]
    lines += [f"Generated from the claim record ({record.record()['generator']}; regenerate it with "
              f"`{record.record()['regenerate']}`). {len(entries)} claims.", ""]
    lines += ["## Summary", "", "| verdict | claims |", "| --- | --- |"]
    lines += [f"| {v} | {n} |" for v, n in counts.items()]
    lines += ["", *_md_coverage(entries), "", "## Errata", ""]
    for c in (c for c in entries if c["verdict"] == "erratum"):
        lines += [f"### {c['id']}: {_md_line(c['title'])}", "",
                  f"- printed: {_md_formula(c['paper_latex'], c['paper'])}",
                  f"- corrected: {_md_line(c['corrected'])}",
                  f"- derived: {_md_formula(c['derived_latex'], c['derived'])}",
                  f"- evidence ({c['method']}): {_md_line(c['evidence'])}", ""]
    lines += ["## Claims", ""]
    for section, group in _grouped(entries).items():
        lines += [f"### {section}", "", "| id | title | paper | ours | method | verdict | evidence | corrected |",
                  "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for c in group:
            cells = [c["id"], _md_cell(c["title"]), _md_formula(c["paper_latex"], c["paper"]),
                     _md_formula(c["derived_latex"], c["derived"]), c["method"], f"**{c['verdict']}**",
                     _md_cell(c["evidence"]), _md_cell(c["corrected"] or c["domain"])]
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## Figures", ""]
    if figures:
        lines += [f"![{CAPTIONS[n]}](figures/{n}.png)\n\n{CAPTIONS[n]} ([SVG](figures/{n}.svg))\n" for n in figures]
    else:
        lines += ["Not drawn in this run (--no-figures); drawing them needs the optional extra `pip install 'orthoglide-sym[figures]'`.", ""]
    return "\n".join(lines)


def _md_coverage(entries: list[dict[str, Any]]) -> list[str]:
    rows = coverage(entries)
    absent = missing(entries)
    lines = ["## Coverage of the paper", "",
             f"{len(rows)} items (equations (1)-(39), Tables 1-4, the propositions, the Corollary, the numbers of "
             f"Sections 5-6): {sum(1 for _, found in rows if found)} have claims, "
             f"{len(absent)} have none" + (": " + ", ".join(i.label for i in absent) if absent else "") + ".", "",
             "| item | claims |", "| --- | --- |"]
    for item, found in rows:
        lines.append(f"| {_md_cell(item.label)} | {', '.join(found) if found else 'none'} |")
    return lines


# ---------------------------------------------------------------------------- HTML

STYLE = """
body { font-family: sans-serif; margin: 2em; max-width: 110em; }
table { border-collapse: collapse; margin-bottom: 1.5em; }
th, td { border: 1px solid #ccc; padding: 0.3em 0.5em; vertical-align: top; font-size: 0.9em; }
td.formula { max-width: 30em; overflow-x: auto; }
.confirmed { background: #e5f5e0; } .erratum { background: #fee0d2; } .domain-restricted { background: #fff7bc; } .undecided { background: #deebf7; }
.not-reproduced { background: #fcbba1; } .pending { background: #deebf7; }
figure { display: inline-block; margin: 1em; } figure img { max-width: 45em; }
"""


def _h(text: str | None) -> str:
    return html.escape(text or "")


def _html_formula(latex: str | None, plain: str) -> str:
    return f"\\({_h(latex)}\\)" if latex else f"<code>{_h(plain)}</code>"


def page(figures: dict[str, bytes]) -> str:
    """The report as one HTML page; `figures` maps a figure name to its PNG bytes (embedded)."""
    entries = record.claims()
    counts = record.summary(entries)
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           f"<title>Verification report: {_h(PAPER)}</title>", f"<style>{STYLE}</style>",
           f'<script async id="MathJax-script" src="{MATHJAX}"></script>', "</head><body>",
           f"<h1>Verification report</h1><p>{_h(PAPER)}. Generated from the claim record "
           f"({_h(record.record()['generator'])}). Formulas are LaTeX printed by SymPy; they are typeset when MathJax "
           "can be loaded and readable as LaTeX otherwise.</p>",
           "<h2>Summary</h2><table><tr><th>verdict</th><th>claims</th></tr>"]
    out += [f'<tr class="{v}"><td>{v}</td><td>{n}</td></tr>' for v, n in counts.items()]
    out.append(f"<tr><td>total</td><td>{len(entries)}</td></tr></table>")
    rows = coverage(entries)
    out.append(f"<h2>Coverage of the paper</h2><p>{len(rows)} items; {sum(1 for _, f in rows if f)} have claims.</p>"
               "<table><tr><th>item</th><th>claims</th></tr>")
    for item, found in rows:
        out.append(f"<tr><td>{_h(item.label)}</td><td>{_h(', '.join(found)) if found else 'none'}</td></tr>")
    out.append("</table><h2>Errata</h2>")
    for c in (c for c in entries if c["verdict"] == "erratum"):
        out.append(f'<h3 id="erratum-{_h(c["id"])}">{_h(c["id"])}: {_h(c["title"])}</h3><ul>'
                   f"<li>printed: {_html_formula(c['paper_latex'], c['paper'])}</li>"
                   f"<li>corrected: {_h(c['corrected'])}</li>"
                   f"<li>derived: {_html_formula(c['derived_latex'], c['derived'])}</li>"
                   f"<li>evidence ({_h(c['method'])}): {_h(c['evidence'])}</li></ul>")
    out.append("<h2>Claims</h2>")
    for section, group in _grouped(entries).items():
        out.append(f"<h3>{_h(section)}</h3><table><tr><th>id</th><th>title</th><th>paper</th><th>ours</th>"
                   "<th>method</th><th>verdict</th><th>evidence</th><th>corrected / domain</th></tr>")
        for c in group:
            out.append(f'<tr class="{_h(c["verdict"])}"><td id="{_h(c["id"])}">{_h(c["id"])}</td><td>{_h(c["title"])}</td>'
                       f'<td class="formula">{_html_formula(c["paper_latex"], c["paper"])}</td>'
                       f'<td class="formula">{_html_formula(c["derived_latex"], c["derived"])}</td>'
                       f"<td>{_h(c['method'])}</td><td>{_h(c['verdict'])}</td><td>{_h(c['evidence'])}</td>"
                       f"<td>{_h(c['corrected'] or c['domain'])}</td></tr>")
        out.append("</table>")
    out.append("<h2>Figures</h2>")
    if not figures:
        out.append("<p>Not drawn in this run (--no-figures); drawing them needs the optional extra: pip install 'orthoglide-sym[figures]'.</p>")
    for name, png in figures.items():
        data = base64.b64encode(png).decode("ascii")
        out.append(f'<figure><img alt="{_h(CAPTIONS[name])}" src="data:image/png;base64,{data}">'
                   f"<figcaption>{_h(CAPTIONS[name])}</figcaption></figure>")
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def write_report(out: Path, figure_names: list[str]) -> list[Path]:
    """report.md and report.html in `out`, embedding the figures `figure_names` found in out/figures/."""
    pngs = {n: (out / "figures" / f"{n}.png").read_bytes() for n in figure_names}
    paths = [out / "report.md", out / "report.html"]
    write_atomic(paths[0], markdown(figure_names))
    write_atomic(paths[1], page(pngs))
    return paths
