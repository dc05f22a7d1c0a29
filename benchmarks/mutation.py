"""Mutation score: plant each bug of benchmarks/mutants.py in a scratch copy of the tree, one at a time, and run
the tests that should catch it (not a test; not run in CI: about a quarter of an hour on two busy cores).

    python benchmarks/mutation.py                 # every mutant: the score, then the survivors
    python benchmarks/mutation.py --only ID ...   # some mutants (ids or areas: generated, runtime, derivations, certification)
    python benchmarks/mutation.py --list          # the mutants and the tests mapped to each, without running them
    python benchmarks/mutation.py --suite-on-survivors   # a survivor of its tests is rerun against the whole suite

The tree (this checkout, uncommitted edits included) is copied once into a temporary folder; the copy, never the
tree, is mutated. A mutant replaces one exact piece of text (found exactly once) in one file; a mutant marked
`regenerate` then runs `python -m derivations` in the copy, so that a wrong derivation or a changed printed form
reaches generated/ the way a real one would (the checked-in generated/ stays consistent with the derivations, and
`--check` passes). The copy's tests import the copy: `orthoglide_sym` from the copy's root, and
`orthoglide_sym.generated` (which the editable install maps to this tree's generated/) from the copy's generated/,
by a `sitecustomize` outside the copy on PYTHONPATH, inherited by the subprocesses the tests start. Bytecode is not
written, so a restored file is never run from a mutant's cache.

Before the mutants, the union of their tests runs on the unmutated copy and must pass. A mutant is killed when its
tests fail (pytest exit status 1) or time out, or when `python -m derivations` refuses to regenerate it (a check of
the derivations catches the bug before it reaches generated/); it survives when its tests pass. A mutant with an `equivalent` reason is
listed and not run: no test can tell it from the original. Exit status 0 when every non-equivalent mutant is
killed, 1 when one survives, 2 on a harness error (a mutant's text not found once, a baseline failure, the copy
importing the tree).
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:  # run as a script: benchmarks/ is on the path, the tree's root is not
    sys.path.insert(0, str(ROOT))

from benchmarks.mutants import AREAS, MUTANTS, Mutant  # noqa: E402  (the list sits beside this script)

IGNORED = shutil.ignore_patterns(".git", ".venv", "__pycache__", "*.egg-info", "build", ".hypothesis", ".pytest_cache", "mutants")
TEST_TIMEOUT = 900  # seconds for one mutant's tests (a mutant that loops is killed by timeout)
REGENERATE_TIMEOUT = 600

SITECUSTOMIZE = '''"""The mutation run's import hook: orthoglide_sym.generated from the scratch copy."""
import importlib.util
import sys

GENERATED = {generated!r}


class _ScratchGenerated:
    @staticmethod
    def find_spec(fullname, path=None, target=None):
        if fullname != "orthoglide_sym.generated":
            return None
        return importlib.util.spec_from_file_location(fullname, GENERATED + "/__init__.py", submodule_search_locations=[GENERATED])


sys.meta_path.insert(0, _ScratchGenerated)
'''


class HarnessError(Exception):
    """The run cannot tell anything: a mutant that does not apply, a failing baseline, a copy importing the tree."""


@dataclass
class Outcome:
    mutant: Mutant
    status: str  # killed, survived, timeout (killed), equivalent
    seconds: float
    detail: str  # the failing test, or the end of pytest's output


class Scratch:
    """A copy of the tree in a temporary folder, with its own import hook."""

    def __init__(self, keep: bool) -> None:
        self.base = Path(tempfile.mkdtemp(prefix="orthoglide-mutation-"))
        self.keep = keep
        self.root = self.base / "tree"
        shutil.copytree(ROOT, self.root, ignore=IGNORED, symlinks=True)
        site = self.base / "site"
        site.mkdir()
        (site / "sitecustomize.py").write_text(SITECUSTOMIZE.format(generated=str(self.root / "generated")), encoding="utf-8")
        self.env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(site), str(self.root), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep),
                        PYTHONDONTWRITEBYTECODE="1", HYPOTHESIS_PROFILE="ci")

    def close(self) -> None:
        if self.keep:
            print(f"scratch copy kept in {self.root}")
        else:
            shutil.rmtree(self.base, ignore_errors=True)

    def run(self, argv: list[str], timeout: float) -> subprocess.CompletedProcess[str]:
        return subprocess.run([sys.executable, *argv], cwd=self.root, env=self.env, capture_output=True, text=True, timeout=timeout)

    def check_imports(self) -> None:
        """The copy's tests must import the copy, not this tree."""
        probe = "import derivations, orthoglide_sym, orthoglide_sym.generated.kinematics as k, tests; " \
                "print(derivations.__file__, orthoglide_sym.__file__, k.__file__, tests.__file__, sep='\\n')"
        run = self.run(["-c", probe], 120)
        paths = run.stdout.split()
        if run.returncode != 0 or len(paths) != 4 or not all(Path(p).resolve().is_relative_to(self.root.resolve()) for p in paths):
            raise HarnessError(f"the scratch copy does not import itself: {run.stdout.strip()} {run.stderr.strip()[-500:]}")

    def restore(self, mutant: Mutant) -> None:
        shutil.copy2(ROOT / mutant.path, self.root / mutant.path)
        if mutant.regenerate:
            shutil.rmtree(self.root / "generated")
            shutil.copytree(ROOT / "generated", self.root / "generated", ignore=IGNORED)


def applied(mutant: Mutant) -> str:
    """The mutated text of the mutant's file (HarnessError unless its `old` text occurs exactly once)."""
    if not (ROOT / mutant.path).is_file():
        raise HarnessError(f"{mutant.id}: {mutant.path} is gone: retarget the mutant in benchmarks/mutants.py")
    source = (ROOT / mutant.path).read_text(encoding="utf-8")
    count = source.count(mutant.old)
    if count != 1:
        raise HarnessError(f"{mutant.id}: the text to replace occurs {count} times in {mutant.path} (must be once): "
                           "the code changed, refresh the mutant in benchmarks/mutants.py")
    mutated = source.replace(mutant.old, mutant.new)
    if mutant.path.endswith(".py"):
        try:
            compile(mutated, mutant.path, "exec")
        except SyntaxError as error:
            raise HarnessError(f"{mutant.id}: the mutated {mutant.path} does not compile: {error}") from None
    return mutated


def pytest_argv(tests: list[str] | tuple[str, ...]) -> list[str]:
    return ["-m", "pytest", "-q", "-x", "-p", "no:cacheprovider", "--no-header", "-rf", *tests]


def first_failure(output: str) -> str:
    found = re.search(r"^FAILED (\S+)", output, re.M)
    return found.group(1) if found else output.strip().splitlines()[-1] if output.strip() else ""


def baseline(scratch: Scratch, mutants: list[Mutant]) -> float:
    tests = sorted({t for m in mutants if not m.equivalent for t in m.tests})
    start = time.perf_counter()
    run = scratch.run(pytest_argv(tests), TEST_TIMEOUT * 2)
    if run.returncode != 0:
        raise HarnessError(f"the mutants' tests fail on the unmutated copy:\n{run.stdout[-3000:]}{run.stderr[-2000:]}")
    return time.perf_counter() - start


def try_mutant(scratch: Scratch, mutant: Mutant, tests: list[str] | tuple[str, ...] | None = None) -> Outcome:
    if mutant.equivalent:
        return Outcome(mutant, "equivalent", 0.0, mutant.equivalent)
    start = time.perf_counter()
    (scratch.root / mutant.path).write_text(applied(mutant), encoding="utf-8")
    try:
        if mutant.regenerate:
            run = scratch.run(["-m", "derivations"], REGENERATE_TIMEOUT)
            if run.returncode != 0:  # the derivations' own checks refuse the bug: it never reaches generated/
                last = run.stderr.strip().splitlines()[-1] if run.stderr.strip() else f"exit status {run.returncode}"
                return Outcome(mutant, "killed", time.perf_counter() - start, f"python -m derivations refuses it: {last}")
        try:
            run = scratch.run(pytest_argv(tests or mutant.tests), TEST_TIMEOUT)
        except subprocess.TimeoutExpired:
            return Outcome(mutant, "timeout", time.perf_counter() - start, f"tests still running after {TEST_TIMEOUT} s")
        seconds = time.perf_counter() - start
        if run.returncode == 0:
            return Outcome(mutant, "survived", seconds, "")
        if run.returncode == 1:
            return Outcome(mutant, "killed", seconds, first_failure(run.stdout))
        raise HarnessError(f"{mutant.id}: pytest exit status {run.returncode} (not a test failure):\n{run.stdout[-2000:]}{run.stderr[-1000:]}")
    finally:
        scratch.restore(mutant)


def selected(only: list[str]) -> list[Mutant]:
    if not only:
        return list(MUTANTS)
    unknown = set(only) - {m.id for m in MUTANTS} - set(AREAS)
    if unknown:
        raise HarnessError(f"unknown mutant ids or areas: {', '.join(sorted(unknown))}")
    return [m for m in MUTANTS if m.id in only or m.area in only]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Mutation score of the test suite over the mutants of benchmarks/mutants.py.")
    parser.add_argument("--only", nargs="+", default=[], metavar="ID", help="mutant ids or areas (" + ", ".join(AREAS) + ")")
    parser.add_argument("--list", action="store_true", help="list the mutants and their tests, run nothing")
    parser.add_argument("--suite-on-survivors", action="store_true", help="rerun each survivor against the whole suite")
    parser.add_argument("--keep", action="store_true", help="keep the scratch copy")
    args = parser.parse_args(argv)
    try:
        mutants = selected(args.only)
        for m in mutants:
            applied(m)
    except HarnessError as error:
        print(f"mutation: {error}", file=sys.stderr)
        return 2
    if args.list:
        for m in mutants:
            print(f"{m.id} [{m.area}{', regenerate' if m.regenerate else ''}] {m.path}: {m.why}")
            print("    " + ("equivalent: " + m.equivalent if m.equivalent else "\n    ".join(m.tests)))
        return 0
    scratch = Scratch(args.keep)
    outcomes: list[Outcome] = []
    start = time.perf_counter()
    try:
        scratch.check_imports()
        print(f"baseline: the mutants' tests pass on the unmutated copy ({baseline(scratch, mutants):.0f} s)", flush=True)
        for n, m in enumerate(mutants, 1):
            outcome = try_mutant(scratch, m)
            if outcome.status == "survived" and args.suite_on_survivors:
                suite = try_mutant(scratch, m, ["tests"])
                widen = f"the whole suite kills it: widen its tests ({suite.detail})"
                outcome.detail = widen if suite.status != "survived" else "survives the whole suite"
            outcomes.append(outcome)
            print(f"[{n}/{len(mutants)}] {outcome.status:<10} {outcome.seconds:6.1f} s  {m.id}  {outcome.detail}", flush=True)
    except HarnessError as error:
        print(f"mutation: {error}", file=sys.stderr)
        return 2
    finally:
        scratch.close()
    counted = [o for o in outcomes if o.status != "equivalent"]
    killed = [o for o in counted if o.status in ("killed", "timeout")]
    survivors = [o for o in counted if o.status == "survived"]
    print()
    for area in AREAS:
        mine = [o for o in counted if o.mutant.area == area]
        if mine:
            print(f"{area:<14} {sum(o.status != 'survived' for o in mine)}/{len(mine)} killed")
    print(f"score: {len(killed)}/{len(counted)} non-equivalent mutants killed ({100 * len(killed) / max(1, len(counted)):.0f}%), "
          f"{time.perf_counter() - start:.0f} s")
    for o in outcomes:
        if o.status == "equivalent":
            print(f"equivalent (not counted): {o.mutant.id}: {o.detail}")
    for o in survivors:
        print(f"SURVIVED: {o.mutant.id} ({o.mutant.path}): {o.mutant.why}" + (f" [{o.detail}]" if o.detail else ""))
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
