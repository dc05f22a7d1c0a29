"""What the command writes, and what it does when it cannot: special files refused, modes kept, no partial
output, no stale temporaries, one line (and status 1 or 130) when standard output fails or Ctrl-C comes."""

import contextlib
import io
import json
import os
import pty
import select
import signal
import stat
import subprocess
import sys
import time
from pathlib import Path
from unittest import mock

import pytest

from orthoglide_sym import atomic
from orthoglide_sym.cli import certify as cli_certify
from orthoglide_sym.cli import main

COMMAND = [sys.executable, "-m", "orthoglide_sym"]


_REAL_RECORD = cli_certify.record


def _fast_record(what, quiet=True, mu_range=None):
    """certify's record of the constants only: the handling of --record is under test, not the proofs."""
    return _REAL_RECORD("constants", quiet)


def cli(*argv):
    """(status, stdout, stderr) of main(argv), in-process, with certify's slow searches left out."""
    out, err = io.StringIO(), io.StringIO()
    with mock.patch.object(cli_certify, "record", _fast_record), contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(list(argv))
    return code, out.getvalue(), err.getvalue()


def one_error_line(err, *words):
    return err.startswith("orthoglide: error: ") and err.count("\n") == 1 and all(w in err for w in words)


# --- special files ------------------------------------------------------------------------------


def _device(path):
    """A character device node like /dev/null at `path` (needs CAP_MKNOD), else pytest.skip."""
    try:
        os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, 3))
    except PermissionError:
        pytest.skip("no permission to create a device node")


def _link_to_a_file(path):
    (path.parent / "elsewhere.json").write_text("kept")
    path.symlink_to(path.parent / "elsewhere.json")


SPECIAL = {
    "device": _device,
    "fifo": os.mkfifo,
    "folder": Path.mkdir,
    "link to /dev/null": lambda p: p.symlink_to("/dev/null"),
    "link to /dev/stdout": lambda p: p.symlink_to("/dev/stdout"),
    "link to a file": _link_to_a_file,
}
"""How to make each kind of existing target that is not a regular file."""


@pytest.mark.parametrize("kind", SPECIAL)
def test_record_refuses_a_target_that_is_not_a_regular_file(tmp_path, kind):
    target = tmp_path / "null"
    SPECIAL[kind](target)
    before = os.lstat(target)
    code, out, err = cli("certify", "--quiet", "--what", "all", "--record", str(target))
    assert code == 2 and out == "" and one_error_line(err, "--record", "not a regular file")
    after = os.lstat(target)
    assert (after.st_mode, after.st_ino) == (before.st_mode, before.st_ino)  # untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted({"null"} | ({"elsewhere.json"} if kind == "link to a file" else set()))


@pytest.mark.parametrize("kind", ["fifo", "link to /dev/null", "folder"])
def test_write_atomic_refuses_a_special_file_itself(tmp_path, kind):
    target = tmp_path / "target"
    SPECIAL[kind](target)
    with pytest.raises(FileExistsError, match="not a regular file"):
        atomic.write_atomic(target, "x")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["target"]


@pytest.mark.parametrize("kind", ["fifo", "link to /dev/null"])
def test_report_refuses_a_special_file_among_its_targets_before_writing_any(tmp_path, kind):
    SPECIAL[kind](tmp_path / "report.html")
    code, out, err = cli("report", "--no-figures", "--out", str(tmp_path))
    assert code == 2 and out == "" and one_error_line(err, "--out", "report.html", "not a regular file")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.html"]


def test_record_dash_prints_the_certificate_instead_of_the_summary(tmp_path):
    code, printed, err = cli("certify", "--quiet", "--what", "all", "--record", "-")
    assert code == 0 and err == ""
    assert cli("certify", "--quiet", "--what", "all", "--record", str(tmp_path / "c.json"))[0] == 0
    assert printed == (tmp_path / "c.json").read_text(encoding="utf-8") and "constants" in json.loads(printed)
    code, out, err = cli("certify", "--quiet", "--what", "all", "--record", "-", "--json")
    assert code == 2 and out == "" and one_error_line(err, "--record", "--json")


def test_out_dash_is_refused(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, err = cli("report", "--no-figures", "--out", "-")
    assert code == 2 and one_error_line(err, "--out") and list(tmp_path.iterdir()) == []


# --- modes --------------------------------------------------------------------------------------


def test_a_replaced_file_keeps_its_mode_and_a_new_one_follows_the_umask(tmp_path):
    old, new = tmp_path / "old.json", tmp_path / "new.json"
    old.write_text("old")
    old.chmod(0o600)
    mask = os.umask(0o027)
    try:
        atomic.write_atomic(old, "replaced")
        atomic.write_atomic(new, "created")
    finally:
        os.umask(mask)
    assert old.read_text() == "replaced" and stat.S_IMODE(old.stat().st_mode) == 0o600
    assert stat.S_IMODE(new.stat().st_mode) == 0o640


def test_record_keeps_the_mode_of_the_file_it_replaces(tmp_path):
    target = tmp_path / "certificate.json"
    target.write_text("{}")
    target.chmod(0o600)
    assert cli("certify", "--quiet", "--what", "all", "--record", str(target))[0] == 0
    assert stat.S_IMODE(target.stat().st_mode) == 0o600 and "constants" in json.loads(target.read_text())


# --- no partial output, no stale temporaries ----------------------------------------------------


def test_report_checks_every_target_before_writing_any(tmp_path):
    (tmp_path / "report.html").mkdir()
    code, out, err = cli("report", "--no-figures", "--out", str(tmp_path))
    assert code == 2 and out == "" and one_error_line(err, "--out", "report.html", "a folder")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.html"]  # no report.md


def test_figures_check_every_target_before_drawing(tmp_path):
    (tmp_path / "fig11b.svg").mkdir()
    with mock.patch("orthoglide_sym.plotting.figures.write_figures", side_effect=AssertionError("drew")):
        code, out, err = cli("figures", "--draft", "--out", str(tmp_path))
    assert code == 2 and one_error_line(err, "--out", "fig11b.svg")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["fig11b.svg"]


def test_report_checks_the_figure_targets_before_drawing(tmp_path):
    (tmp_path / "figures").write_text("a file where the figures' folder goes")
    with mock.patch("orthoglide_sym.plotting.figures.write_figures", side_effect=AssertionError("drew")):
        code, out, err = cli("report", "--draft", "--out", str(tmp_path / "."))
    assert code == 2 and one_error_line(err, "--out", "not a folder")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figures"]


@pytest.mark.parametrize("argv", [["figures", "--only", "fig5"], ["report"]])
def test_without_matplotlib_nothing_is_created(tmp_path, argv):
    script = ("import sys; sys.modules['matplotlib'] = None\nfrom orthoglide_sym.cli import main\n"
              f"sys.exit(main({[*argv, '--out', str(tmp_path / 'new' / 'deeper')]!r}))")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert done.returncode == 2 and one_error_line(done.stderr, "needs matplotlib")
    assert list(tmp_path.iterdir()) == []


def test_notebooks_check_their_targets_before_running_any(tmp_path):
    (tmp_path / "section2_kinematics.ipynb").mkdir()
    with mock.patch("orthoglide_sym.notebooks.execute", side_effect=AssertionError("ran")):
        code, out, err = cli("notebooks", "--out", str(tmp_path), "--only", "section2")
        assert code == 2 and one_error_line(err, "--out", "section2_kinematics.ipynb", "a folder")
        code, out, err = cli("notebooks", "--out", str(tmp_path / "new"), "--only", "section9")
        assert code == 2 and one_error_line(err, "--only") and not (tmp_path / "new").exists()


KILLED_AT_THE_RENAME = """
import os, signal, sys
from pathlib import Path
from orthoglide_sym import atomic
os.replace = lambda *_: os.kill(os.getpid(), signal.SIGKILL)
atomic.write_atomic(Path(sys.argv[1]), "never renamed")
"""


def _temporaries(folder):
    return sorted(p.name for p in folder.iterdir() if atomic.TEMPORARY.fullmatch(p.name))


def test_a_temporary_left_by_a_killed_writer_is_removed_by_the_next_run(tmp_path):
    done = subprocess.run([sys.executable, "-c", KILLED_AT_THE_RENAME, str(tmp_path / "report.md")], timeout=60)
    assert done.returncode == -signal.SIGKILL
    left = _temporaries(tmp_path)
    assert len(left) == 1 and left[0].startswith(".report.md.orthoglide-")
    live = tmp_path / f".report.html.orthoglide-{os.getpid()}-abcdefgh.tmp"  # a writer still at work: kept
    live.write_text("in progress")
    (tmp_path / ".someone-else.tmp").write_text("not ours: kept")
    assert cli("report", "--no-figures", "--out", str(tmp_path))[0] == 0
    assert _temporaries(tmp_path) == [live.name] and (tmp_path / ".someone-else.tmp").exists()


def test_a_temporary_name_stays_within_the_name_limit(tmp_path):
    target = tmp_path / ("n" * 250)
    atomic.write_atomic(target, "x")
    assert target.read_text() == "x" and _temporaries(tmp_path) == []


# --- standard output that cannot be written, and interrupts ------------------------------------


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="no /dev/full")
@pytest.mark.parametrize("argv", [["verify"], ["constants", "--json"], ["ik", "0", "0", "0"]])
def test_a_full_disk_on_stdout_is_one_line_and_status_1(argv):
    with open("/dev/full", "w") as full:
        done = subprocess.run([*COMMAND, *argv], stdout=full, stderr=subprocess.PIPE, text=True, timeout=120)
    assert done.returncode == 1 and one_error_line(done.stderr, "cannot write the output", "No space left on device")


def test_an_encoding_that_lacks_a_character_is_one_line_and_status_1(capsys):
    """Nothing the command prints today is outside ASCII but paths (below); any other text would end so."""
    ascii_stdout = io.TextIOWrapper(io.BytesIO(), encoding="ascii")
    with mock.patch("orthoglide_sym.claims.table", return_value="\u03bc = 0.5"), mock.patch.object(sys, "stdout", ascii_stdout):
        code = main(["verify"])
    assert code == 1 and one_error_line(capsys.readouterr().err, "cannot write the output", "'ascii' codec can't encode")


@pytest.mark.parametrize("encoding, name", [("utf-8", b"\xfe"), ("ascii", "\u00e9".encode())])
def test_paths_are_printed_as_the_file_system_spells_them(tmp_path, encoding, name):
    """A folder named by the byte 0xfe (not UTF-8), or by a letter the output's encoding lacks: its paths go out
    byte for byte, after the report is written."""
    env = os.environ | {"PYTHONIOENCODING": encoding}
    argv = [*COMMAND, "report", "--no-figures", "--out", os.fsdecode(name)]
    done = subprocess.run(argv, capture_output=True, cwd=tmp_path, env=env, timeout=120)
    assert done.returncode == 0 and done.stderr == b""
    assert done.stdout == name + b"/report.md\n" + name + b"/report.html\n" and (tmp_path / os.fsdecode(name) / "report.html").is_file()


def test_ctrl_c_is_one_line_and_status_130():
    """A real SIGINT, as a terminal sends it, while the progress bar runs."""
    leader, follower = pty.openpty()
    with subprocess.Popen([*COMMAND, "workspace", "volume", "--samples", str(2 * 1024**2)], stdin=subprocess.DEVNULL,
                          stdout=subprocess.DEVNULL, stderr=follower) as child:
        os.close(follower)
        shown = b""
        deadline = time.monotonic() + 120
        while b"volume [" not in shown and time.monotonic() < deadline:
            if select.select([leader], [], [], 1)[0]:
                shown += os.read(leader, 4096)
        child.send_signal(signal.SIGINT)
        status = child.wait(timeout=60)
        with contextlib.suppress(OSError):
            while select.select([leader], [], [], 1)[0]:
                shown += os.read(leader, 4096)
    os.close(leader)
    text = shown.decode()
    assert b"volume [" in shown and status == 130 and "Traceback" not in text
    assert text.replace("\r\n", "\n").endswith("\northoglide: interrupted\n")
