"""The only writer of generated/: `python -m derivations` regenerates it, `--check` compares.

Files are named by their path relative to generated/ ("kinematics.py", "c/orthoglide.h"). The
check builds the whole tree afresh and compares with the checked-in one: first the file lists
(a missing or a stale file fails), then the bytes (line endings included), printing a unified
diff and the command that updates the files. Written files get the mode a new file gets from
the umask (0644 under the usual 022), each whole or not at all.
"""

from __future__ import annotations

import difflib
import json
import os
import sys
import tempfile
from pathlib import Path

import sympy as sp

from . import (
    certified,
    checks,
    controller,
    critical_points,
    dexterity,
    enclosures,
    global_indices,
    jacobian,
    kinematics,
    propositions,
    strategies,
    transmission,
)
from .claims import ids_unique
from .codegen import c, header, render_module

# in paper order: each has claims(), and module() if it generates code
SECTIONS = (kinematics, jacobian, dexterity, critical_points, global_indices, strategies, propositions, transmission, enclosures, certified)
ROOT = Path(__file__).resolve().parent.parent
TARGET = ROOT / "generated"
IGNORED = ("__pycache__",)  # folders of generated/ that are not generated (Python's bytecode cache)


def render() -> dict[str, str]:
    """Path (relative to generated/, with "/") -> contents of every file in generated/."""
    files = {}
    modules = [checks.module()] + [section.module() for section in SECTIONS if hasattr(section, "module")]
    names = ", ".join(m.name for m in modules)
    files["__init__.py"] = (
        header("generate", sp.__version__)
        + f'"""Numeric functions and the claim record generated from derivations/ (modules: {names}; the C target in c/).\n"""\n'
    )
    for module in modules:
        files[f"{module.name}.py"] = render_module(module)
    for name, content in c.render(controller.module()).items():
        files[f"c/{name}"] = content
    record = [claim.as_dict() for claim in ids_unique(claim for section in SECTIONS for claim in section.claims())]
    files["claims.json"] = json.dumps(
        {"generator": f"derivations (SymPy {sp.__version__})", "regenerate": "python -m derivations", "claims": record},
        indent=2,
        ensure_ascii=False,
    ) + "\n"
    return files


def present(target: Path) -> set[str]:
    """The files under `target`, as relative paths, outside the IGNORED folders."""
    if not target.is_dir():
        return set()
    return {
        p.relative_to(target).as_posix()
        for p in target.rglob("*")
        if p.is_file() and not set(p.relative_to(target).parts[:-1]) & set(IGNORED)
    }


def write(files: dict[str, str], target: Path) -> None:
    """Write `files` under `target`, each whole or not at all (temporary file, then rename); remove stale ones."""
    target.mkdir(parents=True, exist_ok=True)
    for stale in sorted(present(target) - set(files)):
        (target / stale).unlink()
    for folder in sorted((p for p in target.rglob("*") if p.is_dir()), key=lambda p: len(p.parts), reverse=True):
        if folder.name not in IGNORED and not any(folder.iterdir()):
            folder.rmdir()  # left empty by the stale files
    mode = 0o666 & ~_umask()
    for name, content in files.items():
        path = target / name
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "wb") as fh:
                fh.write(content.encode("utf-8"))
            os.chmod(tmp, mode)  # mkstemp's 0600 would otherwise stick
            os.replace(tmp, path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def check(files: dict[str, str], target: Path) -> list[str]:
    """Differences between `files` and the tree `target`, as lines: the file lists, then unified diffs of the bytes."""
    found = present(target)
    problems = [f"missing in {target.name}/: {n}\n" for n in sorted(set(files) - found)]
    problems += [f"stale in {target.name}/: {n}\n" for n in sorted(found - set(files))]
    for name in sorted(set(files) & found):
        old, new = (target / name).read_bytes(), files[name].encode("utf-8")
        if old == new:
            continue
        old_text = old.decode("utf-8", errors="replace")
        if old_text.replace("\r\n", "\n") == files[name]:
            problems.append(f"line endings differ in {target.name}/{name}: CRLF checked in, LF generated\n")
            continue
        problems += difflib.unified_diff(
            old_text.splitlines(keepends=True),
            files[name].splitlines(keepends=True),
            f"{target.name}/{name} (checked in)",
            f"{target.name}/{name} (regenerated)",
        )
    return problems


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if args not in ([], ["--check"]):
        print("usage: python -m derivations [--check]", file=sys.stderr)
        return 2
    files = render()
    if args == ["--check"]:
        problems = check(files, TARGET)
        if problems:
            sys.stdout.writelines(problems)
            print("\ngenerated/ is out of date; update it with: python -m derivations", file=sys.stderr)
            return 1
        print(f"generated/ matches a fresh regeneration ({len(files)} files)")
        return 0
    write(files, TARGET)
    print(f"wrote {len(files)} files to generated/")
    return 0
