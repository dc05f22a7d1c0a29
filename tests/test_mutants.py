"""The mutants of benchmarks/mutants.py stay runnable: each applies to the current code (its text found exactly once),
names tests that exist, and the list covers every area. The mutation run itself (`python benchmarks/mutation.py`,
minutes) is not part of the suite."""

import re
from pathlib import Path

import pytest

from benchmarks import mutation
from benchmarks.mutants import AREAS, MUTANTS

ROOT = Path(__file__).resolve().parent.parent


def test_mutant_ids_are_unique():
    ids = [m.id for m in MUTANTS]
    assert len(ids) == len(set(ids))


def test_at_least_forty_mutants_over_every_area():
    counted = [m for m in MUTANTS if not m.equivalent]
    assert len(counted) >= 40
    assert {m.area for m in counted} == set(AREAS)


@pytest.mark.parametrize("mutant", MUTANTS, ids=lambda m: m.id)
def test_each_mutant_applies_to_the_current_code(mutant):
    """Its text occurs exactly once in its file, and the mutated file still compiles."""
    assert mutation.applied(mutant) != (ROOT / mutant.path).read_text(encoding="utf-8")


@pytest.mark.parametrize("mutant", [m for m in MUTANTS if not m.equivalent], ids=lambda m: m.id)
def test_each_mutant_names_tests_that_exist(mutant):
    for node in mutant.tests:
        path, _, name = node.partition("::")
        assert (ROOT / path).is_file(), node
        if name:
            function = re.sub(r"\[.*\]$", "", name)
            assert re.search(rf"^def {re.escape(function)}\(", (ROOT / path).read_text(encoding="utf-8"), re.M), node


def test_a_mutant_of_a_generated_file_is_not_caught_by_the_regeneration_check_alone():
    """Editing generated/ directly stands for a defect of the generated code; its tests must be behavioural ones."""
    for m in MUTANTS:
        if m.path.startswith("generated/"):
            assert not m.regenerate and not any("test_regeneration" in t for t in m.tests), m.id
