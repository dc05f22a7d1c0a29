"""Fuzzing the command line: every subcommand meets bad input with exit status 2 and one
line on stderr naming the argument, never a traceback; exit 0 prints no NaN; pinned outputs are deterministic.

Every run happens in a fresh temporary folder (so that --out and --record write nowhere else), with the slow
interval searches of `certify` (prop1, corollary, prop2) left out: only its argument handling is fuzzed here.
"""

import contextlib
import io
import json
import os
import re
import subprocess
import sys
import tempfile
import warnings
from pathlib import Path
from unittest import mock

import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from orthoglide_sym.cli import certify as cli_certify
from orthoglide_sym.cli import main

ROOT = os.geteuid() == 0  # chmod does not stop root from writing: see read_only
NAN = re.compile(r"\bnan\b", re.IGNORECASE)

# Valid command lines: a head and (key, value) slots. A key is an option, or P1..P3 / RHO1..RHO3 for the
# positional arguments of ik / dk (metavars P and RHO).
VALID = {
    "verify": (["verify", "--json"], []),
    "ik": (["ik"], [("P1", "0.1"), ("P2", "-0.2"), ("P3", "0.3"), ("--L", "1.5"), ("--branch", "+")]),
    "dk": (["dk", "--json"], [("RHO1", "1"), ("RHO2", "0.9"), ("RHO3", "1.1"), ("--L", "1"), ("--mode", "-")]),
    "qaxis --mu": (["qaxis", "--json"], [("--mu", "0.5"), ("--L", "2")]),
    "qaxis --transmission": (["qaxis"], [("--transmission", "0.5"), ("--L", "2")]),
    "qaxis --manipulability": (["qaxis"], [("--manipulability", "0.3")]),
    "qaxis --condition": (["qaxis"], [("--condition", "3")]),
    "qaxis --mu-min": (["qaxis"], [("--mu-min", "0.4"), ("--mu-max", "2")]),
    "indices": (["indices", "--json"], [("--rho-min", "0.5"), ("--rho-max", "1.2"), ("--L", "1")]),
    "constants": (["constants"], [("--digits", "12")]),
    "workspace volume": (["workspace", "volume", "--quiet"],
                         [("--samples", "32"), ("--mu-min", "0.5"), ("--mu-max", "2"), ("--method", "rays"), ("--seed", "7")]),
    "certify": (["certify", "--quiet"], [("--what", "constants")]),
    "certify --record": (["certify", "--quiet", "--what", "all"], [("--record", "certificate.json")]),
    "design --mu": (["design"], [("--cube", "200"), ("--mu", "0.5"), ("--strategy", "1")]),
    "design --mu-min": (["design", "--json"], [("--cube", "200"), ("--mu-min", "0.4"), ("--mu-max", "2"), ("--strategy", "2")]),
    "design --manipulability": (["design"], [("--cube", "200"), ("--manipulability", "0.3"), ("--strategy", "1")]),
    "design --condition": (["design"], [("--cube", "200"), ("--condition", "3"), ("--strategy", "1")]),
    "sensitivity": (["sensitivity", "--json"], [("--offset", "1"), ("--joints", "xz"), ("--cube", "200"), ("--mu", "0.5")]),
    "report": (["report", "--no-figures"], [("--out", "out")]),
    "figures": (["figures", "--draft"], [("--out", "out"), ("--only", "fig5")]),
    "codegen": (["codegen"], [("--target", "c"), ("--out", "out")]),
}
FAST = ["ik", "dk", "qaxis --manipulability", "qaxis --condition", "qaxis --mu-min", "qaxis --mu", "qaxis --transmission", "indices",
        "constants", "workspace volume", "certify", "codegen"]
SLOW = ["design --mu", "design --mu-min", "design --manipulability", "design --condition", "sensitivity",
        "certify --record", "report", "figures"]

HOSTILE = ["nan", "NaN", "inf", "-inf", "Infinity", "-1", "0", "-0.0", "1e308", "-1e308", "1e309", "1e-320", "5e-324",
           "1e-20", "1e160", "abc", "", " ", "1/2", "__import__('os')", "0x10", "١", "1_000", " 1 ", "+", "-", "1e",
           "--json", "2", "0.5", "1e6", "0.999999999", "1.0000001", "9" * 5000, "x" * 5000,
           "٠.٥", "١٢", "１", "０.５", "²", "1\u00a0", "\u20031", "𝟏"]  # digits of other scripts, and Unicode spaces
MESSAGE_LIMIT = 300
"""Longest error line: a long value is cut (validate.cut), never repeated in full."""
TEXT = st.text(st.characters(blacklist_characters="\x00"), max_size=8).filter(lambda v: not v.startswith("-"))


def values(key):
    """Hostile values for one slot: for --samples none that would run long (the huge ones are tested apart),
    for paths only names inside the sandbox."""
    if key == "--samples":
        return st.sampled_from(HOSTILE) | st.integers(max_value=4096).map(str)
    if key in ("--out", "--record"):
        return st.sampled_from(HOSTILE) | TEXT.filter(lambda v: "/" not in v and v not in (".", "..") and "".join(v.splitlines()) == v)
    return st.sampled_from(HOSTILE) | st.floats().map(repr) | st.integers().map(str) | TEXT


def one_bad_value(bases):
    """(base, key, value): a valid command line with the value of one slot replaced."""
    slots = [(b, k) for b in bases for k, _ in VALID[b][1]]
    return st.sampled_from(slots).flatmap(lambda s: st.tuples(st.just(s[0]), st.just(s[1]), values(s[1])))


def one_change(bases):
    """(base, change): a valid command line less one slot (a key) or plus one option (a pair). Not dropped:
    --strategy, --only and --samples, whose defaults (all strategies, all figures, 8192 rays) take long."""
    def changes(base):
        droppable = [k for k, _ in VALID[base][1] if k not in ("--strategy", "--only", "--samples")]
        return st.tuples(st.just(base), st.sampled_from(droppable) | st.sampled_from(EXTRA))

    return st.sampled_from(bases).flatmap(changes)


def argv_of(base, replace=(), drop=None, add=()):
    head, slots = VALID[base]
    value = dict(slots) | dict(replace)
    keys = [k for k, _ in slots if k != drop]
    positional = [value[k] for k in keys if not k.startswith("-")]
    options = [t for k in keys if k.startswith("-") for t in (k, value[k], *(["+", "+"] if k == "--branch" else []))]
    return [*head, *positional, *options, *add]


def names(key):
    """The spellings that name a slot in a message: the option as the user typed it; a metavar."""
    positional = {"P": ("P", "p", "point"), "RHO": ("RHO", "rho")}.get(key.rstrip("123"))
    return positional or (key,)


def named(key, line):
    return any(re.search(rf"(?<![A-Za-z_-]){re.escape(n)}(?![A-Za-z_-])", line) for n in names(key))


_real_record = cli_certify.record


def _fast_record(what, quiet=True, mu_range=None):
    """certify's record without the slow interval searches of the propositions."""
    return _real_record(what if what in ("constants", "singularity") else "constants", quiet)


@contextlib.contextmanager
def sandbox():
    """A fresh working folder holding obstacles for output paths; certify's slow searches left out."""
    with tempfile.TemporaryDirectory() as tmp, contextlib.chdir(tmp), mock.patch.object(cli_certify, "record", _fast_record):
        Path("file").write_text("x")
        Path("blocked", "report.md").mkdir(parents=True)
        Path("blocked", "fig5.png").mkdir()
        Path("blocked", "certificate.json").mkdir()
        Path("blocked", "orthoglide.h").mkdir()
        yield Path(tmp)


def run(argv, *, layout=None):
    """(status, stdout, stderr, files written) of the command in a sandbox; no Python warning may reach the user.
    `layout(sandbox)`, a context manager, prepares the sandbox for the run and undoes its changes after."""
    out, err = io.StringIO(), io.StringIO()
    with sandbox() as tmp, warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with layout(tmp) if layout else contextlib.nullcontext(), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(argv)
            files = sorted(str(p.relative_to(tmp)) for p in tmp.rglob("*") if p.is_file())
    shown = [f"{w.category.__name__}: {w.message}" for w in caught if not issubclass(w.category, (DeprecationWarning, PendingDeprecationWarning))]
    assert not shown, f"{argv}: warnings reach stderr: {shown[:3]}"
    assert code in (0, 2), f"{argv}: exit status {code}"
    return code, out.getvalue(), err.getvalue(), files


def _no_constant(name):
    raise AssertionError(f"JSON holds {name}")


def check(argv, culprit=None, *, layout=None):
    """The contract. Exit 0: no NaN and strict JSON, or (report, figures, codegen) the paths written, and no empty
    path read as the current folder. Exit 2: stdout empty, one stderr line 'orthoglide: error: ...' naming
    the culprit, and no NaN unless one was given."""
    code, out, err, files = run(argv, layout=layout)
    if code == 0:
        assert err == "" and out.strip(), argv
        assert "" not in [v for k, v in zip(argv, argv[1:]) if k in ("--out", "--record")], f"{argv}: an empty path was accepted"
        if argv[0] in ("report", "figures", "codegen"):
            assert set(out.splitlines()) == set(files) - {"file"}, (argv, out, files)
        else:
            assert not NAN.search(out), (argv, out)
            if "--json" in argv:
                json.loads(out, parse_constant=_no_constant)
    else:
        assert out == "", argv
        assert err.startswith("orthoglide: error: ") and err.endswith("\n") and err.count("\n") == 1, (argv, err)
        assert len(err) <= MESSAGE_LIMIT, f"{argv}: a message of {len(err)} characters: {err[:200]}"
        assert culprit is None or named(culprit, err), f"{argv}: the message does not name {culprit}: {err}"
        assert any(NAN.search(a) for a in argv) or not NAN.search(err), (argv, err)
    return code, out, err, files


@pytest.mark.parametrize("base", VALID)
def test_the_base_command_lines_are_valid(base):
    code, out, _, files = check(argv_of(base))
    assert code == 0
    if base in ("report", "figures"):
        assert set(out.splitlines()) == ({"out/report.md", "out/report.html"} if base == "report" else {"out/fig5.png", "out/fig5.svg"})
    assert ("certificate.json" in files) == (base == "certify --record")


OTHER_DIGITS = {"Arabic-Indic": "٠١٢٣٤٥٦٧٨٩", "fullwidth": "０１２３４５６７８９", "Devanagari": "०१२३४५६७८९"}
NUMERIC_SLOTS = [(b, k) for b in VALID for k, v in VALID[b][1] if re.fullmatch(r"-?[0-9.]+", v)]


@pytest.mark.parametrize("script", OTHER_DIGITS)
@pytest.mark.parametrize("base, key", NUMERIC_SLOTS, ids=[f"{b}-{k}" for b, k in NUMERIC_SLOTS])
def test_digits_of_other_scripts_are_refused_in_every_number(base, key, script):
    """float() and int() read '١' as 1; the command line reads ASCII numbers only, everywhere (found: `ik ١ ٠ ٠`
    was accepted while `--strategy ١` was refused)."""
    value = dict(VALID[base][1])[key].translate(str.maketrans("0123456789", OTHER_DIGITS[script]))
    code, *_ = check(argv_of(base, replace={key: value}), key)
    assert code == 2


def test_a_long_value_is_cut_in_the_message():
    """Found: a 5000-character value was repeated in full in the error line (argparse's and ours)."""
    for argv in (["ik", "9" * 5000, "0", "0"], ["certify", "--what", "x" * 5000], ["ik", "0", "0", "0", "--bogus" + "y" * 5000],
                 ["sensitivity", "--offset", "1", "--joints", "x" * 5000]):
        _, _, err, _ = check(argv)
        assert len(err.split(" (choose from ")[0]) <= 200 and "..." in err, err  # argparse's list of the valid choices aside


def test_names_are_found_as_words_only():
    assert named("--mu", "argument --mu: expected one argument") and named("--mu", "give one criterion: --mu, --condition")
    assert not named("--mu", "--mu-max must be finite, got inf") and not named("--mu", "argument --mu-min: expected")
    assert not named("--mu", "give one criterion: mu, condition") and not named("--rho-max", "rho_max must be at most 2L = 2")
    assert named("--rho-max", "--rho-max must be at most 2 x --L = 2") and named("--L", "--rho-max must be at most 2 x --L = 2")
    assert named("P2", "the following arguments are required: P") and not named("RHO1", "rho_max must be positive")


@given(one_bad_value(FAST))
@example(("ik", "P1", "1e308"))
@example(("ik", "P2", "-inf"))
@example(("ik", "--branch", "0"))
@example(("dk", "RHO3", "1e-320"))
@example(("dk", "--L", "1e308"))
@example(("qaxis --condition", "--condition", "1e308"))
@example(("qaxis --manipulability", "--manipulability", "1e-320"))
@example(("qaxis --mu-min", "--mu-max", "1e308"))
@example(("indices", "--rho-min", "1.0000001"))  # found: named only 'the joint range [1, 1.2]'
@example(("indices", "--rho-max", "0.999999999"))
@example(("indices", "--L", "1e-320"))
@example(("constants", "--digits", "1_000"))
@example(("constants", "--digits", "9" * 5000))
@example(("workspace volume", "--samples", "31"))
@example(("workspace volume", "--samples", "9" * 5000))
@example(("workspace volume", "--mu-max", "1e308"))
@example(("certify", "--what", "nan"))
@example(("qaxis --transmission", "--transmission", "1e-320"))  # found: the message showed 'chi = [nan, inf]'
@example(("qaxis --transmission", "--transmission", "1e-309"))  # any subnormal
@example(("qaxis --transmission", "--transmission", "1e-20"))
def test_a_bad_value_exits_2_with_one_line_naming_it(case):
    base, key, value = case
    check(argv_of(base, replace={key: value}), key)


@settings(max_examples=40)
@given(one_bad_value(SLOW))
@example(("sensitivity", "--offset", "1e160"))  # found: exit 0 printing NaN, numpy warnings on stderr
@example(("sensitivity", "--offset", "1e308"))
@example(("sensitivity", "--cube", "1e-200"))  # found: the same, the offset in units of L overflowing
@example(("sensitivity", "--mu", "1e-320"))  # found: named mu_max, not --mu
@example(("sensitivity", "--mu", "1e-20"))  # found: named mu_min and mu_max
@example(("sensitivity", "--joints", "xx"))
@example(("design --mu", "--mu", "1e-320"))  # found: named mu_max
@example(("design --mu", "--mu", "1e-20"))  # found: named mu_min and mu_max
@example(("design --mu", "--cube", "1e308"))
@example(("design --mu", "--cube", "1e-320"))
@example(("design --mu-min", "--mu-max", "1e300"))
@example(("design --condition", "--strategy", "4"))
# found: an unwritable --record escaped as a traceback (an OSError), and only after the whole certification
@example(("certify --record", "--record", "1/2"))
@example(("certify --record", "--record", "blocked"))
@example(("certify --record", "--record", "9" * 5000))
# found: an empty path was the current folder: exit 0 and report.md (the figures) written where the command ran
@example(("report", "--out", ""))
@example(("figures", "--out", ""))
@example(("certify --record", "--record", ""))  # found: a traceback (IsADirectoryError)
@example(("figures", "--only", "fig99"))
@example(("report", "--out", "9" * 5000))
def test_a_slow_command_a_bad_value_exits_2_with_one_line_naming_it(case):
    base, key, value = case
    check(argv_of(base, replace={key: value}), key)


EXTRA = [("--transmission", "0.5"), ("--manipulability", "0.3"), ("--condition", "3"), ("--mu", "0.5"), ("--mu-min", "0.4"),
         ("--mu-max", "2"), ("--record", "certificate.json"), ("--L", "1"), ("--bogus", "1")]


@settings(max_examples=100)
@given(one_change([b for b in VALID if VALID[b][1]]))
@example(("design --mu", "--cube"))
@example(("design --mu", "--mu"))
@example(("design --mu-min", "--mu-max"))
@example(("design --mu", ("--condition", "3")))
@example(("qaxis --transmission", ("--mu-max", "2")))
@example(("qaxis --mu-min", ("--mu", "0.5")))
@example(("indices", "--rho-max"))
@example(("sensitivity", "--offset"))
@example(("certify", ("--record", "certificate.json")))
@example(("ik", "P3"))
@example(("report", "--out"))
def test_a_missing_or_conflicting_option_is_named(case):
    base, change = case
    if isinstance(change, str):
        check(argv_of(base, drop=change), change)
    else:
        check(argv_of(base, add=change), change[0])


FOLDERS = {"file/sub": False, "file": False, "a" * 300: False, "blocked": False, "new/deeper": True, "nan": True, "out": True}
WRITERS = [["report", "--no-figures"], ["figures", "--draft", "--only", "fig5"], ["codegen", "--target", "c"]]


@settings(max_examples=25)
@given(st.sampled_from(WRITERS), st.sampled_from(sorted(FOLDERS)))
@example(["report", "--draft"], "file/sub")  # fails before drawing the figures
def test_an_unwritable_output_folder_exits_2_naming_out(command, folder):
    code, out, _, _ = check([*command, "--out", folder], "--out")
    assert code == (0 if FOLDERS[folder] else 2)
    assert all(p.startswith(folder + "/") for p in out.splitlines())


@contextlib.contextmanager
def read_only(folder):
    """`folder` made read-only for this process, and back: chmod for a user; for root, whom chmod does not
    stop (as in CI), the immutable attribute (chattr +i) or else a read-only bind mount. A probe write must fail."""
    if not ROOT:
        folder.chmod(0o555)
        undo = [["chmod", "755", str(folder)]]
    elif subprocess.run(["chattr", "+i", str(folder)], capture_output=True).returncode == 0:
        undo = [["chattr", "-i", str(folder)]]
    elif subprocess.run(["mount", "--bind", str(folder), str(folder)], capture_output=True).returncode == 0:
        undo = [["umount", str(folder)]]
        if subprocess.run(["mount", "-o", "remount,bind,ro", str(folder)], capture_output=True).returncode != 0:
            subprocess.run(undo[0], check=True)
            pytest.skip("root, and neither chattr +i nor a read-only bind mount is allowed here")
    else:
        pytest.skip("root, and neither chattr +i nor a read-only bind mount is allowed here")
    try:
        with pytest.raises(OSError):
            (folder / "probe").write_text("x")  # the folder really is read-only for the command
        yield folder
    finally:
        for command in undo:
            subprocess.run(command, check=True)


def read_only_layout(tmp):
    (tmp / "ro").mkdir()
    return read_only(tmp / "ro")


@pytest.mark.parametrize("command", WRITERS + [["certify", "--quiet", "--what", "all"]])
@pytest.mark.parametrize("folder", ["ro", "ro/sub"])
def test_a_read_only_output_folder_exits_2_naming_out(command, folder):
    option = "--record" if command[0] == "certify" else "--out"
    target = folder + "/certificate.json" if option == "--record" else folder
    code, _, _, files = check([*command, option, target], option, layout=read_only_layout)
    assert code == 2 and not [f for f in files if f.startswith("ro/")]


def test_an_unwritable_record_is_refused_before_certifying():
    started = mock.Mock(side_effect=_fast_record)
    with sandbox(), mock.patch.object(cli_certify, "record", started), contextlib.redirect_stderr(io.StringIO()) as err:
        code = main(["certify", "--quiet", "--what", "all", "--record", "file/certificate.json"])
    assert code == 2 and not started.called and named("--record", err.getvalue())


@pytest.mark.parametrize("samples", ["1000000000", "1" + "0" * 30])
def test_a_huge_samples_value_is_refused_before_any_work(samples):
    argv = [sys.executable, "-m", "orthoglide_sym", "workspace", "volume", "--quiet", "--samples", samples]
    done = subprocess.run(argv, capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and done.stdout == ""
    assert done.stderr.startswith("orthoglide: error: argument --samples:") and done.stderr.count("\n") == 1


SOUP_COMMANDS = [["verify"], ["ik"], ["dk"], ["qaxis"], ["indices"], ["constants"], ["design", "--strategy", "1"],
                 ["workspace", "volume", "--samples", "32", "--quiet"], ["certify", "--quiet"]]
SOUP_OPTIONS = ["--L", "--json", "--mu", "--mu-min", "--mu-max", "--manipulability", "--condition", "--transmission",
                "--rho-min", "--rho-max", "--cube", "--digits", "--branch", "--mode", "--samples", "--method",
                "--what", "--record"]
SOUP_VALUES = ["0", "1", "-1", "0.5", "2", "1e308", "-0.0", "nan", "inf", "-inf", "abc", "", "1/2", "__import__('os')",
               "+", "3", "set", "constants", "all"]


@given(st.sampled_from(SOUP_COMMANDS), st.lists(st.sampled_from(SOUP_OPTIONS + SOUP_VALUES), max_size=7))
@example(["design", "--strategy", "1"], ["--cube", "1e308", "--mu", "0.5"])
@example(["ik"], ["1e308", "0", "0"])
@example(["constants"], ["--digits", "-1"])
@example(["workspace", "volume", "--samples", "32", "--quiet"], ["--mu-min", "nan"])
def test_any_argument_vector_exits_0_or_2_with_one_line(command, argv):
    check([*command, *argv])


@pytest.mark.parametrize(
    "argv",
    [
        ["design", "--cube", "200", "--mu", "0.5", "--json"],
        ["qaxis", "--transmission", "0.5", "--json"],
        ["indices", "--rho-min", "0.5", "--rho-max", "1.2", "--json"],
        ["constants"],
        ["certify", "--what", "constants", "--json"],
        ["workspace", "volume", "--samples", "128", "--mu-min", "0.5", "--quiet", "--json"],
    ],
)
def test_pinned_commands_print_the_same_in_another_process(argv):
    code, out, _, _ = check(argv)
    again = subprocess.run([sys.executable, "-m", "orthoglide_sym", *argv], capture_output=True, text=True, timeout=60)
    assert code == 0 and again.returncode == 0 and again.stdout == out


@pytest.mark.parametrize("argv", [["verify"], ["constants", "--json"]])
def test_a_closed_stdout_ends_without_a_traceback(argv):
    """As in `orthoglide verify | head -1`."""
    with subprocess.Popen([sys.executable, "-m", "orthoglide_sym", *argv], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) as child:
        child.stdout.close()
        err = child.stderr.read()
    assert "Traceback" not in err and err.count("\n") <= 1
