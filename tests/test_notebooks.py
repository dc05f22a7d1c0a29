"""Every proof-checking notebook (jupytext percent scripts in notebooks/) runs, so none can rot."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("section*.py"))


def test_there_is_one_notebook_per_paper_section():
    assert [p.name.split("_")[0] for p in NOTEBOOKS] == [f"section{n}" for n in range(2, 7)]


@pytest.mark.parametrize("notebook", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs_and_prints_its_sections_verdicts(notebook):
    section = notebook.name.split("_")[0].removeprefix("section")
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    run = subprocess.run([sys.executable, str(notebook)], capture_output=True, text=True, cwd=ROOT, env=env, timeout=60)
    assert run.returncode == 0, run.stderr
    assert notebook.read_text(encoding="utf-8").startswith("# ---\n# jupyter:\n#   jupytext:")
    table = run.stdout[run.stdout.index("\nid ") + 1:].split("\n\n")[0].splitlines()  # orthoglide_sym.claims.table
    assert table[0].split()[:4] == ["id", "section", "verdict", "method"]
    rows = [line.split() for line in table[1:]]
    verdicts = {"confirmed", "erratum", "domain-restricted", "not-reproduced", "pending", "undecided"}
    assert len(rows) >= 9 and all(r[1].startswith(section) and r[2] in verdicts for r in rows)
