"""The command line: outputs, JSON, and one-line errors with exit status 2."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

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
        assert record[key]["verdict"] in {"confirmed", "erratum", "domain-restricted", "not-reproduced", "pending"}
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


def test_dk_answers_a_regular_pose_next_to_the_parallel_singularity(capsys):
    """The refusal zone is |det J^-1| <= 1e-12 at the solution: this pose (det 2e-6) was refused by a test on the
    discriminant of (4), quadratic in the distance."""
    code, out, err = run(capsys, "dk", "1.9946431976703711", "0.13934432260150106", "0.08519173995343472", "--json")
    assert code == 0 and err == ""
    assert 1e-6 < abs(json.loads(out)["det_inverse_jacobian"]) < 1e-5


@pytest.mark.parametrize(
    "argv, words",
    [
        (["ik", "nan", "0", "0"], "finite number"),
        (["ik", "0", "0", "0", "--L", "-1"], "--L must be positive"),
        (["ik", "0.9", "0.9", "0"], "outside the cylinders"),
        (["ik", "0", "0.6", "0.8"], "serial singularity"),
        (["dk", "2", "2", "2"], "outside the region"),
        (["dk", "6", "24", "24", "--L", "17"], "parallel singularity"),  # exactly on the border of R_L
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


def test_codegen_writes_the_c_target_that_compiles(capsys, tmp_path):
    """`orthoglide codegen --target c --out DIR`: the header, the source and the example, byte for byte generated/c/;
    with a C compiler, they build warning-free and the example runs."""
    code, out, err = run(capsys, "codegen", "--target", "c", "--out", str(tmp_path / "c"))
    assert code == 0 and err == ""
    names = sorted(Path(line).name for line in out.splitlines())
    assert names == ["example.c", "orthoglide.c", "orthoglide.h"]
    generated = Path(__file__).resolve().parent.parent / "generated" / "c"
    assert all((tmp_path / "c" / n).read_bytes() == (generated / n).read_bytes() for n in names)
    compiler = shutil.which("cc")
    if compiler is None:
        pytest.skip("no C compiler (cc) on PATH: the written files are not built")
    flags = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-O2"]
    build = subprocess.run([compiler, *flags, "example.c", "orthoglide.c", "-lm", "-o", "example"], cwd=tmp_path / "c", capture_output=True, text=True)
    assert build.returncode == 0 and build.stderr == ""
    assert subprocess.run([str(tmp_path / "c" / "example")], capture_output=True, text=True, check=True).stdout.count("\n") == 1001


def test_codegen_refuses_a_folder_in_place_of_a_file_before_writing_any(capsys, tmp_path):
    (tmp_path / "orthoglide.h").mkdir()
    code, out, err = run(capsys, "codegen", "--target", "c", "--out", str(tmp_path))
    assert code == 2 and out == "" and err.count("\n") == 1 and "--out" in err and "not a regular file" in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["orthoglide.h"]
