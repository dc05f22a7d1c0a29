"""The proof-checking notebooks (jupytext percent scripts in notebooks/) run as notebooks, in a real Jupyter kernel.

Each is executed by nbclient in a python3 kernel started in notebooks/ (where Jupyter starts it) and must show
typeset formulas (SymPy's LaTeX), at least one plot and its section's claims as a table; the setup and import
cells of all of them also run from the repository root.
"""

from pathlib import Path

import jupytext
import nbformat
import pytest
from nbclient import NotebookClient

from orthoglide_sym import claims, notebooks
from orthoglide_sym.cli import main

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = notebooks.sources()


def test_there_is_one_notebook_per_paper_section():
    assert [p.name.split("_")[0] for p in NOTEBOOKS] == [f"section{n}" for n in range(2, 7)]
    assert all(p.read_text(encoding="utf-8").startswith("# ---\n# jupyter:\n#   jupytext:") for p in NOTEBOOKS)


def _outputs(notebook):
    return [o for cell in notebook.cells if cell.cell_type == "code" for o in cell.outputs]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs_in_a_kernel_and_shows_formulas_a_plot_and_its_claims(path):
    section = path.name.split("_")[0].removeprefix("section")
    outputs = _outputs(notebooks.execute(path))
    assert not [o for o in outputs if o.output_type == "error"]
    kinds = [kind for o in outputs for kind in o.get("data", {})]
    assert kinds.count("text/latex") >= 2 and "image/png" in kinds  # SymPy's LaTeX display; a figure of the section
    assert all("\\rho_{x}" in o.data["text/latex"] or "rx" not in o.data["text/latex"] for o in outputs if "text/latex" in o.get("data", {}))
    table = outputs[-1].data["text/html"]  # the section's claims, as Jupyter shows orthoglide_sym.claims.Claims
    ids = [c["id"] for c in claims.claims() if c["section"].startswith(section)]
    assert table.startswith("<table><caption>") and all(f"<td>{i}</td>" in table for i in ids) and len(ids) >= 9


def test_every_notebook_starts_from_the_repository_root_too():
    """The setup and import cells of every notebook in one kernel started at the root (not where Jupyter would start it)."""
    cells = []
    for path in NOTEBOOKS:
        code = [c for c in jupytext.read(path).cells if c.cell_type == "code"]
        cells += code[:2]
    cells.append(nbformat.v4.new_code_cell("import derivations, os; print(os.path.dirname(os.path.dirname(derivations.__file__)))"))
    notebook = nbformat.v4.new_notebook(cells=cells, metadata={"kernelspec": {"name": "python3", "language": "python", "display_name": "Python 3"}})
    NotebookClient(notebook, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(ROOT)}}).execute()
    assert notebook.cells[-1].outputs[0].text.strip() == str(ROOT)


def test_notebooks_command_writes_executed_notebooks(tmp_path, capsys):
    assert main(["notebooks", "--out", str(tmp_path), "--only", "section2"]) == 0
    written = tmp_path / "section2_kinematics.ipynb"
    assert capsys.readouterr().out.split() == [str(written)] and sorted(p.name for p in tmp_path.iterdir()) == [written.name]
    executed = nbformat.read(written, as_version=4)
    assert any(o.output_type == "display_data" and "image/png" in o.data for o in _outputs(executed))


@pytest.mark.parametrize("argv, words", [(["--only", "section9"], "--only: no notebook named 'section9'"),
                                         (["--source", "{tmp}"], "no notebooks in")])
def test_notebooks_command_refuses_what_it_cannot_run_in_one_line(tmp_path, capsys, argv, words):
    code = main(["notebooks", "--out", str(tmp_path / "out"), *(a.format(tmp=tmp_path) for a in argv)])
    _, err = capsys.readouterr()
    assert code == 2 and len(err.strip().splitlines()) == 1 and words in err


def test_design_and_claims_display_as_tables_in_jupyter():
    from orthoglide_sym import design

    d = design.design(200.0, mu=0.5)
    html = d._repr_html_()
    assert html.startswith("<table><caption>Designs for a cube of edge 200") and html.count("<tr>") == 1 + len(d.strategies)
    assert f"<td>{d.strategies[0].L:.6g}</td>" in html and "<th>rho_min</th>" in html
    record = claims.claims()._repr_html_()
    assert record.count("<tr>") == 1 + len(claims.claims()) and f"{len(claims.claims())} claims: " in record
