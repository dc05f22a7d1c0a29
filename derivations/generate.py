"""The only writer of generated/: `python -m derivations` regenerates it, `--check` compares.

The check builds the whole directory afresh in a temporary folder and compares file
lists and bytes with the checked-in one, printing a unified diff and the command that
updates the files.
"""

from __future__ import annotations

import difflib
import json
import os
import sys
import tempfile
from pathlib import Path

import sympy as sp

from . import certified, critical_points, dexterity, enclosures, global_indices, jacobian, kinematics, propositions, strategies, transmission
from .claims import ids_unique
from .codegen import header, render_module

# in paper order: each has claims(), and module() if it generates code
SECTIONS = (kinematics, jacobian, dexterity, critical_points, global_indices, strategies, propositions, transmission, enclosures, certified)
ROOT = Path(__file__).resolve().parent.parent
TARGET = ROOT / "generated"


def render() -> dict[str, str]:
    """File name -> contents of every file in generated/."""
    files = {}
    modules = [section.module() for section in SECTIONS if hasattr(section, "module")]
    names = ", ".join(m.name for m in modules)
    files["__init__.py"] = (
        header("generate", sp.__version__)
        + f'"""Numeric functions and the claim record generated from derivations/ (modules: {names}).\n"""\n'
    )
    for module in modules:
        files[f"{module.name}.py"] = render_module(module)
    record = [c.as_dict() for c in ids_unique(c for section in SECTIONS for c in section.claims())]
    files["claims.json"] = json.dumps(
        {"generator": f"derivations (SymPy {sp.__version__})", "regenerate": "python -m derivations", "claims": record},
        indent=2,
        ensure_ascii=False,
    ) + "\n"
    return files


def write(files: dict[str, str], target: Path) -> None:
    """Write `files` into `target`, each whole or not at all (temporary file, then rename); remove stale ones."""
    target.mkdir(parents=True, exist_ok=True)
    for stale in sorted(set(p.name for p in target.iterdir() if p.is_file()) - set(files)):
        (target / stale).unlink()
    for name, content in files.items():
        fd, tmp = tempfile.mkstemp(dir=target, prefix=f".{name}.", suffix=".tmp")
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
            fh.write(content)
        os.replace(tmp, target / name)


def check(files: dict[str, str], target: Path) -> list[str]:
    """Differences between `files` and the directory `target`, as unified-diff lines."""
    present = {p.name for p in target.iterdir() if p.is_file()} if target.is_dir() else set()
    problems = [f"missing in {target.name}/: {n}\n" for n in sorted(set(files) - present)]
    problems += [f"stale in {target.name}/: {n}\n" for n in sorted(present - set(files))]
    for name in sorted(set(files) & present):
        old = (target / name).read_text(encoding="utf-8")
        if old != files[name]:
            problems += difflib.unified_diff(
                old.splitlines(keepends=True),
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
