"""The command line: outputs, JSON, and one-line errors with exit status 2."""

import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from orthoglide_sym import claims
from orthoglide_sym.cli import SUBCOMMANDS, main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_verify_json_lists_backbone_claims_with_verdicts(capsys):
    code, out, _ = run(capsys, "verify", "--json")
    assert code == 0
    record = {c["id"]: c for c in json.loads(out)["claims"]}
    for key in ("eq1", "eq2", "eq3", "eq4", "eq5", "eq6", "eq7", "table1"):
        assert record[key]["verdict"] in claims.VERDICTS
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


# the examples of the help that write files or take long (report, figures, certify --record, the default volume, all
# the notebooks: tests/test_notebooks.py runs every one of them, and the example with --only runs here)
LONG = ("report", "figures", "--record", "--check", "workspace volume --mu-min 0.5 --mu-max 2\n", "workspace volume\n",
        "notebooks --out executed\n")


def _help(capsys, *argv):
    with pytest.raises(SystemExit) as done:
        main([*argv, "--help"])
    assert done.value.code == 0
    return capsys.readouterr().out


@pytest.mark.parametrize("command", [*SUBCOMMANDS, "workspace volume"])
def test_every_help_shows_examples_and_the_unit_of_every_length(capsys, command):
    text = _help(capsys, *command.split())
    units = text.split("\nunits: ")[1].splitlines()[0]
    assert "unit" in units or "no length" in units or "mm" in units, units
    examples = text.split("\nexamples:\n")[1].splitlines()
    assert examples and all(e.startswith(f"  orthoglide {command.split()[0]}") for e in examples), examples


@pytest.mark.parametrize("command", [c for c in SUBCOMMANDS if c not in ("report", "figures")] + ["workspace volume"])
def test_the_examples_of_the_help_run(capsys, command, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    examples = _help(capsys, *command.split()).split("\nexamples:\n")[1].splitlines()
    for example in examples:
        argv = example.split("(")[0].split()[1:]
        if any(word in example + "\n" for word in LONG) or argv[:2] == ["certify", "--what"] and argv[2] != "constants":
            continue
        assert main(argv) == 0, example
        assert capsys.readouterr().out.strip(), example


@pytest.mark.parametrize("argv, expected", [
    (["ik", "-1e-5", "0", "0", "--json"], "rho"),
    (["ik", "-1E-5", "-.5", "-0.25"], "rho ="),
    (["sensitivity", "--offset", "-1e-3", "--json"], "mu_cube"),
    (["qaxis", "--mu-min", "0.4", "--mu-max", "2e0", "--L", "3.1e2"], "rho in"),
])
def test_negative_numbers_in_exponent_form_are_values(capsys, argv, expected):
    """argparse took -1e-5 for an option: 'expected one argument', 'the following arguments are required: P'."""
    code, out, err = run(capsys, *argv)
    assert code == 0 and err == "" and expected in out
    if argv[0] == "ik":
        assert json.loads(run(capsys, "ik", "-1e-5", "0", "0", "--json")[1])["p"] == [-1e-5, 0.0, 0.0]


@pytest.mark.parametrize("argv, words", [
    (["ik", "-inf", "0", "0"], "argument P: expected a finite number, got '-inf'"),
    (["dk", "-1e-5", "1", "1"], "rho must be positive"),
    (["sensitivity", "--offset", "-1e3"], "the --offset is too large for the design of --cube and --mu"),
    (["indices", "--rho-min", "0.5", "--rho-max", "1.2", "--L", "0.5"], "--rho-max must be at most 2 x --L = 1"),
    (["qaxis", "--mu", "0.5", "--transmission", "0.5"], "give exactly one criterion: --mu (or --transmission)"),
    (["qaxis", "--mu", "1.5"], "--mu must lie in (0, 1)"),
    (["qaxis", "--transmission", "1.5"], "--transmission must lie in (0, 1)"),
])
def test_errors_name_the_flag_the_user_typed(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and err == f"orthoglide: error: {words}" + err.split(words, 1)[1] and err.count("\n") == 1, err


def test_qaxis_mu_and_its_other_name_transmission_agree(capsys):
    assert run(capsys, "qaxis", "--mu", "0.5", "--json")[1] == run(capsys, "qaxis", "--transmission", "0.5", "--json")[1]


def test_a_command_imports_only_what_it_needs():
    """`orthoglide design` starts without the certificates, the report, the figures' data and mpmath."""
    code = ("import sys; from orthoglide_sym.cli import main; main(['design', '--cube', '200', '--mu', '0.5', '--strategy', '2']); "
            "print(sorted(m for m in sys.modules if m.split('.')[0] in ('mpmath', 'flint', 'matplotlib', 'sympy') "
            "or m.startswith(('orthoglide_sym.certify', 'orthoglide_sym.report', 'orthoglide_sym.plotting', 'orthoglide_sym.claims'))))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert done.stdout.splitlines()[-1] == "[]"
