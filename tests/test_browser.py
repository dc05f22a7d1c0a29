"""The HTML report as a reader sees it: Debian's headless Chromium, driven by Playwright, with the network blocked.

The page must typeset its math (MathML elements of nonzero size, no LaTeX source visible), fit 1280 px with no
horizontal scroll, resolve every link, show its figures and send no request beyond its own file. Screenshots
of the first screen and of the claims from eq. (5) are saved as test artifacts: build/test-artifacts/report-1280.png
and report-1280-claims.png (or in the folder named by ORTHOGLIDE_ARTIFACTS). Where no browser can be had the
tests skip, saying why; under CI (CI=true) they fail.
"""

import os
import shutil
from pathlib import Path

import pytest

from orthoglide_sym import claims
from orthoglide_sym.cli import main

ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS = Path(os.environ.get("ORTHOGLIDE_ARTIFACTS", ROOT / "build" / "test-artifacts"))
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
# as this machine needs Chromium started (headless is Playwright's): no sandbox as root, no background traffic
FLAGS = ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"]
WIDTH = 1280


def _unavailable(reason):
    if os.environ.get("CI"):
        pytest.fail(f"{reason} (CI must run the browser test: .ci/run installs Chromium)")
    pytest.skip(reason)


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    """The report (draft figures) opened at 1280 px in headless Chromium (a fresh profile), every request but its own file refused."""
    try:
        from playwright.sync_api import Error, sync_playwright
    except ImportError:
        _unavailable("playwright is not installed (pip install -e '.[test]')")
    if not Path(CHROMIUM).is_file():
        _unavailable("no Chromium at /usr/bin/chromium (apt-get install chromium)")
    out = tmp_path_factory.mktemp("report")
    assert main(["report", "--out", str(out), "--draft"]) == 0
    url = (out / "report.html").as_uri()
    requests = []
    with sync_playwright() as p:
        try:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        except Error as exc:
            _unavailable(f"Chromium does not start: {str(exc).splitlines()[0]}")
        context = browser.new_context(viewport={"width": WIDTH, "height": 900}, offline=True)
        context.route("**/*", lambda route: route.continue_() if route.request.url == url else route.abort())
        tab = context.new_page()
        tab.on("request", lambda request: requests.append(request.url))
        tab.goto(url, wait_until="load")
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        tab.screenshot(path=str(ARTIFACTS / "report-1280.png"))
        tab.evaluate("document.getElementById('eq5').scrollIntoView()")
        tab.screenshot(path=str(ARTIFACTS / "report-1280-claims.png"))
        tab.evaluate("window.scrollTo(0, 0)")
        yield tab, requests, url
        browser.close()


def test_no_request_leaves_the_page(page):
    tab, requests, url = page
    assert [r for r in requests if r != url and not r.startswith("data:")] == []


def test_math_is_typeset_and_no_latex_is_visible(page):
    tab, _, _ = page
    sizes = tab.evaluate("[...document.querySelectorAll('math')].map(m => { const r = m.getBoundingClientRect(); return [r.width, r.height]; })")
    formulas = sum(1 for c in claims.claims() for s in ("paper", "derived", "corrected") for p in c[f"{s}_math"] or [] if "mathml" in p)
    formulas += sum(1 for c in claims.claims() if c["verdict"] == "erratum" for s in ("paper", "derived", "corrected")
                    for p in c[f"{s}_math"] or [] if "mathml" in p)  # the errata show theirs again
    assert len(sizes) == formulas > 50
    assert all(w > 0 and h > 0 for w, h in sizes)
    text = tab.evaluate("document.body.innerText")
    assert not any(word in text for word in ("\\left", "\\begin", "\\frac", "Matrix(["))


def test_nothing_overflows_1280_px(page):
    tab, _, _ = page
    assert tab.evaluate("document.documentElement.scrollWidth") <= WIDTH
    wide = tab.evaluate(f"""[...document.querySelectorAll('body *')].filter(e => {{
        const r = e.getBoundingClientRect();
        if (r.right <= {WIDTH} + 0.5) return false;
        for (let p = e.parentElement; p; p = p.parentElement)  // inside a box that scrolls on its own
            if (['auto', 'scroll', 'hidden'].includes(getComputedStyle(p).overflowX)) return false;
        return true;
    }}).map(e => e.tagName + '.' + e.className)""")
    assert wide == []
    spilled = tab.evaluate("""[...document.querySelectorAll('.claim .badge, .claim .method, .claim .id a')].filter(e => {
        const cell = e.closest('.claim > *').getBoundingClientRect(); return e.getBoundingClientRect().right > cell.right + 0.5;
    }).map(e => e.closest('.claim').id)""")
    assert spilled == []  # the verdicts and ids fit their column of the claims table


def test_every_link_resolves_and_coverage_links_reach_their_claims(page):
    tab, _, _ = page
    broken = tab.evaluate("[...document.querySelectorAll('a[href^=\"#\"]')].map(a => a.getAttribute('href').slice(1))"
                          ".filter(id => !document.getElementById(id))")
    assert broken == []
    targets = tab.evaluate("[...document.querySelectorAll('table.coverage a')].map(a => document.getElementById(a.getAttribute('href').slice(1)).className)")
    assert targets and set(targets) == {"claim"}
    errata = tab.evaluate("[...document.querySelectorAll('.erratum-entry a[href]')].map(a => a.getAttribute('href'))")
    assert {f"#{c['id']}" for c in claims.claims() if c["verdict"] == "erratum"} <= set(errata)


def test_evidence_is_collapsed_and_opens(page):
    tab, _, _ = page
    closed = tab.evaluate("[...document.querySelectorAll('details')].filter(d => !d.open).length")
    assert closed == len(claims.claims()) + claims.summary(claims.claims())["erratum"]
    height = tab.evaluate("(() => { const d = document.querySelector('.claim details'); const h = d.getBoundingClientRect().height;"
                          " d.open = true; const g = d.getBoundingClientRect().height; d.open = false; return [h, g]; })()")
    assert height[1] > height[0] > 0


def test_figures_are_shown(page):
    tab, _, _ = page
    images = tab.evaluate("[...document.images].map(i => [i.complete, i.naturalWidth, i.getBoundingClientRect().width])")
    assert len(images) == 9 and all(done and natural > 0 and 300 < shown <= WIDTH / 2 for done, natural, shown in images)
