"""The coverage of the paper by the claim record, and the report written from it."""

import html.parser
import io
import re
import subprocess
import sys

import pytest

from orthoglide_sym import claims, coverage, render, report
from orthoglide_sym.cli import main
from orthoglide_sym.plotting import figures
from orthoglide_sym.plotting.data import CAPTIONS


def test_every_numbered_equation_has_an_entry():
    ids = [c["id"] for c in claims.claims()]
    for item in coverage.PAPER_ITEMS:
        if item.label.startswith("eq. ("):
            assert any(coverage.covers(i, item.ids[0]) for i in ids), f"{item.label} has no claim"
    numbers = {int(re.match(r"eq. \((\d+)", i.label).group(1)) for i in coverage.PAPER_ITEMS if i.label.startswith("eq. (")}
    assert numbers == set(range(1, 40))


def test_every_paper_item_has_a_claim():
    assert coverage.missing(claims.claims()) == []


def test_covers_matches_suffixes_but_not_longer_numbers():
    assert coverage.covers("eq4-region", "eq4") and coverage.covers("eq4", "eq4")
    assert not coverage.covers("eq20", "eq2") and not coverage.covers("eq28a", "eq28")


def test_pending_claims_give_a_reason_and_errata_their_correction():
    for c in claims.claims():
        if c["verdict"] == "pending":
            assert c["evidence"].strip(), c["id"]
        if c["verdict"] == "erratum":
            assert c["corrected"] and c["evidence"], c["id"]


def test_table3_rows_follow_from_the_geometry():
    table3 = next(c for c in claims.claims() if c["id"] == "table3")
    assert table3["verdict"] == "confirmed" and "0.4472, 1.1785, -0.3884, 0.1785" in table3["evidence"]
    assert claims.latex(table3, "paper").startswith("\\left[\\begin{matrix}\\rho_{Q-}")


def test_symbols_are_typeset_as_the_paper_writes_them():
    eq5 = next(c for c in claims.claims() if c["id"] == "eq5")
    latex = claims.latex(eq5, "derived")
    assert "p_{y}" in latex and "\\rho_{x}" in latex and not re.search(r"\b(px|py|rx)\b", latex)
    mathml = eq5["derived_math"][0]["mathml"]
    assert mathml.startswith("<math>") and "<msub><mi>ρ</mi><mi>x</mi></msub>" in mathml and "<mi>rx</mi>" not in mathml
    assert "mfenced" not in mathml and "&" not in mathml  # MathML Core, characters rather than named entities


def test_corrected_forms_are_typeset():
    record = {c["id"]: c for c in claims.claims()}
    assert [p.keys() for p in record["eq10-roots"]["corrected_math"]] == [{"latex", "mathml"}]  # a formula
    mixed = record["eq21"]["corrected_math"]  # prose, then the matrix
    assert "text" in mixed[0] and "\\begin{matrix}" in mixed[1]["latex"] and "<mtable>" in mixed[1]["mathml"]
    assert claims.latex(record["eq21"], "corrected").startswith("\\text{(J J^T)^-1")
    for c in record.values():
        for statement in ("paper", "derived", "corrected"):
            if "Matrix(" in (c[statement] or ""):
                assert c[f"{statement}_math"], (c["id"], statement)  # no SymPy str shown for a formula


class _Checker(html.parser.HTMLParser):
    """Collects the images; fails on unbalanced markup (every element but the void ones is closed, in order)."""

    VOID = {"meta", "img", "br", "hr", "link", "input"}

    def __init__(self):
        super().__init__()
        self.images, self.open = [], []

    def handle_starttag(self, tag, attrs):
        if tag not in self.VOID:
            self.open.append(tag)
        if tag == "img":
            self.images.append(dict(attrs)["src"])

    def handle_endtag(self, tag):
        assert self.open.pop() == tag


def _anchors_and_links(page):
    ids = re.findall(r'\bid="([^"]+)"', page)
    links = re.findall(r'href="#([^"]+)"', page)
    return ids, links


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_report_without_figures_has_summary_errata_and_one_entry_per_claim(tmp_path, capsys):
    code, out, _ = run(capsys, "report", "--out", str(tmp_path), "--no-figures")
    assert code == 0 and out.split() == [str(tmp_path / "report.md"), str(tmp_path / "report.html")]
    entries = claims.claims()
    counts = claims.summary(entries)
    md = (tmp_path / "report.md").read_text(encoding="utf-8")
    for verdict, n in counts.items():
        assert f"| **{verdict}** | {n} |" in md
    errata = md.split('<a id="errata">')[1].split('<a id="claims">')[0]
    assert errata.count("#### ") == counts["erratum"]
    for c in entries:
        assert f'<a id="{c["id"]}"></a>' in md and f"#### {c['id']}: " in md
        if c["verdict"] == "erratum":
            assert f'<a id="erratum-{c["id"]}"></a>' in errata
    coverage_part = md.split('<a id="coverage">')[1].split('<a id="errata">')[0]
    assert "| none |" not in coverage_part and "[table2](#table2)" in coverage_part  # every item has a claim, linked
    assert "```math" in md and "$`" in md and "<details><summary>evidence</summary>" in md
    page = (tmp_path / "report.html").read_text(encoding="utf-8")
    checker = _Checker()
    checker.feed(page)
    assert checker.open == [] and checker.images == []
    ids, links = _anchors_and_links(page)
    assert len(ids) == len(set(ids)) and set(links) <= set(ids)  # every link of the page resolves
    assert {c["id"] for c in entries} <= set(ids) and {f"erratum-{c['id']}" for c in entries if c["verdict"] == "erratum"} <= set(ids)
    assert page.count("<details>") == len(entries) + counts["erratum"]  # evidence collapsed, in the claims and the errata
    assert "<script" not in page and not re.search(r'(src|href)="(?!data:|#|figures/)', page)  # nothing to fetch
    assert "\\begin" not in page and "\\left" not in page  # MathML, not LaTeX
    math = sum(len([p for p in c[f"{s}_math"] or [] if "mathml" in p]) for c in entries for s in ("paper", "derived"))
    assert page.count("<math>") >= math > 50


def test_the_propositions_show_as_certified_on_their_domain():
    """What a reader sees of Propositions 1-2 and the Corollary: confirmed (certified), with the exact mu domain."""
    md = render.markdown(report.document())
    for kind in ("prop1", "corollary", "prop2"):
        entry = md.split(f'<a id="{kind}"></a>')[1].split("<a id=")[0]
        assert "**confirmed** (certified)" in entry, entry[:300]
        assert "*holds on*: mu in \\[1/1000, 999999/1000000\\]" in entry and "0 undecided" in entry


def test_every_verdict_and_method_of_the_record_is_rendered(monkeypatch):
    """A verdict or method the report has not seen before is shown like the others, counted in the summary."""
    new = dict(claims.claims()[0], id="eq1-survey", verdict="surveyed", method="survey", title="A new kind of claim")
    monkeypatch.setattr(claims, "claims", lambda: claims.Claims([*claims.record()["claims"], new]))
    doc = report.document()
    md, page = render.markdown(doc), render.html(doc)
    assert "| **surveyed** | 1 |" in md and '<a id="eq1-survey"></a>' in md and "**surveyed** (survey)" in md
    badge = f'<span class="badge" style="--tone: {render.OTHER_TONE}">surveyed</span>'
    assert page.count(badge) == 2 and '<span class="method">survey</span>' in page  # in the summary and in the claim
    for verdict in claims.VERDICTS:  # the record's own verdicts, each in the summary
        assert f">{verdict}</span></td><td>" in page


def test_report_embeds_every_figure(tmp_path, capsys):
    code, _, _ = run(capsys, "report", "--out", str(tmp_path), "--draft")
    assert code == 0
    files = sorted((tmp_path / "figures").iterdir())
    assert [p.name for p in files] == sorted(f"{n}.{e}" for n in CAPTIONS for e in ("png", "svg"))  # each figure, no temporaries
    assert all(p.read_bytes()[:4] == b"\x89PNG" if p.suffix == ".png" else p.read_bytes().startswith(b"<?xml") for p in files)
    checker = _Checker()
    checker.feed((tmp_path / "report.html").read_text(encoding="utf-8"))
    assert len(checker.images) == len(CAPTIONS) and all(s.startswith("data:image/svg+xml;base64,PD94bWwg") for s in checker.images)
    md = (tmp_path / "report.md").read_text(encoding="utf-8")
    assert all(f"](figures/{n}.png)" in md for n in CAPTIONS)


def test_figures_only_writes_one_figure(tmp_path, capsys):
    code, out, _ = run(capsys, "figures", "--out", str(tmp_path / "new"), "--only", "fig11b", "--draft")
    assert code == 0 and sorted(p.name for p in (tmp_path / "new").iterdir()) == ["fig11b.png", "fig11b.svg"]


@pytest.mark.parametrize(
    "argv, words",
    [
        (["figures", "--out", "{file}/sub"], "--out: cannot write to the folder"),
        (["report", "--out", "{file}", "--no-figures"], "--out: cannot write to the folder"),
        (["figures", "--out", "{dir}", "--only", "fig99"], "argument --only: invalid choice"),
        (["report"], "--out"),
    ],
)
def test_bad_output_arguments_are_one_line_and_exit_2(tmp_path, capsys, argv, words):
    (tmp_path / "a-file").write_text("x")
    argv = [a.format(file=tmp_path / "a-file", dir=tmp_path) for a in argv]
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1 and words in err


def test_report_runs_without_sympy_or_matplotlib_and_figures_say_what_is_missing(tmp_path):
    block = "import sys; sys.modules['sympy'] = None; sys.modules['matplotlib'] = None\nfrom orthoglide_sym.cli import main\n"
    ok = subprocess.run([sys.executable, "-c", block + f"sys.exit(main(['report', '--out', {str(tmp_path)!r}, '--no-figures']))"],
                        capture_output=True, text=True, cwd="/")
    assert ok.returncode == 0 and (tmp_path / "report.html").is_file()
    bad = subprocess.run([sys.executable, "-c", block + f"sys.exit(main(['figures', '--out', {str(tmp_path)!r}]))"],
                         capture_output=True, text=True, cwd="/")
    assert bad.returncode == 2 and len(bad.stderr.strip().splitlines()) == 1 and "needs matplotlib" in bad.stderr


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_figures_and_report_show_progress_on_a_terminal(tmp_path, capsys, monkeypatch):
    terminal = _Terminal()
    monkeypatch.setattr("orthoglide_sym.progress.sys.stderr", terminal)
    assert main(["figures", "--out", str(tmp_path), "--only", "fig6", "--draft"]) == 0
    assert terminal.getvalue().startswith("\rfigures [") and "fig6" in terminal.getvalue() and terminal.getvalue().endswith("100%  done\n")
    terminal.seek(0)
    terminal.truncate()
    monkeypatch.setattr("orthoglide_sym.plotting.figures.FIGURES", {"fig5": figures.FIGURES["fig5"]})  # one figure is enough
    assert main(["report", "--out", str(tmp_path / "r"), "--draft"]) == 0
    assert terminal.getvalue().startswith("\rreport [") and terminal.getvalue().endswith("100%  done\n")
    capsys.readouterr()
