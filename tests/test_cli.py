"""The command line: outputs, JSON, and one-line errors with exit status 2."""

import json
import subprocess
import sys

import pytest

from orthoglide_sym.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_verify_json_lists_backbone_claims_with_verdicts(capsys):
    code, out, _ = run(capsys, "verify", "--json")
    assert code == 0
    record = {c["id"]: c for c in json.loads(out)["claims"]}
    for key in ("eq1", "eq2", "eq3", "eq4", "eq5", "eq6", "eq7", "table1"):
        assert record[key]["verdict"] in {"confirmed", "erratum", "domain-restricted", "not-reproduced", "pending", "undecided"}
        assert {"id", "section", "paper", "derived", "method", "verdict", "evidence"} <= set(record[key])
    assert record["table1"]["verdict"] == "erratum" and "P3" in record["table1"]["corrected"]


def test_verify_prints_one_row_per_claim_and_a_summary(capsys):
    code, out, _ = run(capsys, "verify")
    _, json_out, _ = run(capsys, "verify", "--json")
    n = len(json.loads(json_out)["claims"])
    lines = out.strip().splitlines()
    assert code == 0 and len(lines) == n + 3 and lines[-1].startswith(f"{n} claims:")


def test_ik_and_dk_invert_each_other(capsys):
    code, out, _ = run(capsys, "ik", "0.1", "-0.2", "0.3", "--L", "2", "--json")
    assert code == 0
    rho = json.loads(out)["rho"]
    code, out, _ = run(capsys, "dk", *map(repr, rho), "--L", "2", "--json")
    assert code == 0
    assert json.loads(out)["p"] == pytest.approx([0.1, -0.2, 0.3], abs=1e-12)


@pytest.mark.parametrize(
    "argv, words",
    [
        (["ik", "nan", "0", "0"], "finite number"),
        (["ik", "0", "0", "0", "--L", "-1"], "--L must be positive"),
        (["ik", "0.9", "0.9", "0"], "outside the cylinders"),
        (["ik", "0", "0.6", "0.8"], "serial singularity"),
        (["dk", "2", "2", "2"], "outside the region"),
        (["dk", "1.224744871391589", "1.224744871391589", "1.224744871391589"], "parallel singularity"),
        (["dk", "1", "1", "__import__('os')"], "finite number"),
        (["nonsense"], "invalid choice"),
        ([], "required"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and words in err


def test_python_dash_m_runs_the_command():
    run = subprocess.run([sys.executable, "-m", "orthoglide_sym", "dk", "1", "1", "1"], capture_output=True, text=True)
    assert run.returncode == 0 and "p = (0, 0, 0)" in run.stdout
