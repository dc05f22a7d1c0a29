"""The coverage of the paper by the claim record, and the report written from it."""

import html.parser
import re
import subprocess
import sys

import pytest

from orthoglide_sym import claims, coverage
from orthoglide_sym.cli import main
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
    assert table3["paper_latex"].startswith("\\left[\\begin{matrix}\\rho_{Q-}")


class _Checker(html.parser.HTMLParser):
    """Collects the rows' classes and the images; fails on unbalanced table markup."""

    def __init__(self):
        super().__init__()
        self.rows, self.images, self.open = [], [], []

    def handle_starttag(self, tag, attrs):
        if tag in ("table", "tr", "td"):
            self.open.append(tag)
        if tag == "tr":
            self.rows.append(dict(attrs).get("class"))
        if tag == "img":
            self.images.append(dict(attrs)["src"])

    def handle_endtag(self, tag):
        if tag in ("table", "tr", "td"):
            assert self.open.pop() == tag


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_report_without_figures_has_summary_errata_and_one_row_per_claim(tmp_path, capsys):
    code, out, _ = run(capsys, "report", "--out", str(tmp_path), "--no-figures")
    assert code == 0 and out.split() == [str(tmp_path / "report.md"), str(tmp_path / "report.html")]
    entries = claims.claims()
    counts = claims.summary(entries)
    md = (tmp_path / "report.md").read_text(encoding="utf-8")
    for verdict, n in counts.items():
        assert f"| {verdict} | {n} |" in md
    errata = md.split("## Errata")[1].split("## Claims")[0]
    assert errata.count("### ") == counts["erratum"]
    for c in entries:
        assert f"\n| {c['id']} | " in md
        if c["verdict"] == "erratum":
            assert f"### {c['id']}: " in errata
    assert "| none |" not in md.split("## Errata")[0]  # every paper item has a claim
    assert "table2" in md.split("## Errata")[0]  # Table 2 appears in the coverage index
    page = (tmp_path / "report.html").read_text(encoding="utf-8")
    checker = _Checker()
    checker.feed(page)
    assert checker.open == [] and checker.images == []
    assert all(checker.rows.count(v) == n + 1 for v, n in counts.items())  # the claim rows and the summary row
    assert "\\(\\left[\\begin{matrix}1 &amp; \\frac{py}{px - rx}" in page  # eq. (5) as LaTeX, HTML-escaped


def test_report_embeds_every_figure(tmp_path, capsys):
    code, _, _ = run(capsys, "report", "--out", str(tmp_path), "--draft")
    assert code == 0
    files = sorted((tmp_path / "figures").iterdir())
    assert [p.name for p in files] == sorted(f"{n}.{e}" for n in CAPTIONS for e in ("png", "svg"))  # each figure, no temporaries
    assert all(p.read_bytes()[:4] == b"\x89PNG" if p.suffix == ".png" else p.read_bytes().startswith(b"<?xml") for p in files)
    checker = _Checker()
    checker.feed((tmp_path / "report.html").read_text(encoding="utf-8"))
    assert len(checker.images) == len(CAPTIONS) and all(s.startswith("data:image/png;base64,iVBOR") for s in checker.images)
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
