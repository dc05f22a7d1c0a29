"""Fuzzing the command line: any argument vector ends in exit 0 or a one-line error with exit 2, never a traceback."""

import contextlib
import io

from hypothesis import example, given, settings
from hypothesis import strategies as st

from orthoglide_sym.cli import main

COMMANDS = ["verify", "ik", "dk", "qaxis", "indices", "constants", "design"]
OPTIONS = ["--L", "--json", "--mu", "--mu-min", "--mu-max", "--manipulability", "--condition", "--transmission",
           "--rho-min", "--rho-max", "--cube", "--strategy", "--digits", "--branch", "--mode"]
VALUES = ["0", "1", "-1", "0.5", "2", "1e308", "-0.0", "nan", "inf", "-inf", "abc", "", "1/2", "__import__('os')", "+", "3"]


@settings(max_examples=150, deadline=None)
@given(st.sampled_from(COMMANDS), st.lists(st.sampled_from(OPTIONS + VALUES), max_size=7))
@example("design", ["--cube", "1e308", "--mu", "0.5"])  # overflow of the scaled lengths must not escape as a traceback
@example("ik", ["1e308", "0", "0"])
@example("constants", ["--digits", "-1"])
def test_any_argument_vector_exits_cleanly(command, argv):
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main([command, *argv])
    out, err = out.getvalue(), err.getvalue()
    assert code in (0, 2)
    if code == 2:
        assert out == "" and len(err.strip().splitlines()) == 1 and err.startswith("orthoglide: error:")
