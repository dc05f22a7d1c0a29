"""The mutants of benchmarks/mutants.py stay runnable: each applies to the current code (its text found exactly once),
names tests that exist, and the list covers every area. The mutation run itself (`python benchmarks/mutation.py`,
minutes) is not part of the suite."""

import dataclasses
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
    """Its text occurs exactly once in its file, and the mutated file still compiles. When the code it mutates has
    changed, the failure names the mutant and its file: refresh its `old` and `new` in benchmarks/mutants.py (or
    retarget it at the code that replaced it)."""
    try:
        mutated = mutation.applied(mutant)
    except mutation.HarnessError as error:
        pytest.fail(f"mutant {error}", pytrace=False)
    assert mutated != (ROOT / mutant.path).read_text(encoding="utf-8"), f"mutant {mutant.id!r} changes nothing"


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


@pytest.mark.parametrize("change, words", [(dict(old="text the code no longer has"), "occurs 0 times in derivations/kinematics.py"),
                                           (dict(path="derivations/renamed.py"), "derivations/renamed.py is gone")])
def test_a_mutant_that_no_longer_applies_is_named_with_its_file(change, words):
    """After a rewrite of the code a mutant targets, the failure says which mutant to refresh, and where."""
    stale = dataclasses.replace(MUTANTS[0], **change)
    expected = rf"^mutant {re.escape(stale.id)}: .*{re.escape(words)}.*(refresh|retarget) the mutant in benchmarks/mutants.py"
    with pytest.raises(pytest.fail.Exception, match=expected):
        test_each_mutant_applies_to_the_current_code(stale)
