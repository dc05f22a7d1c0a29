"""derivations/evidence.json, the stored evidence of Fig. 3, Table 2 and Section 6: current, precise
enough, reproduced at a coarse resolution, and turned into claims."""

import json

import pytest

from derivations import evidence
from orthoglide_sym import sensitivity, workspace
from tests import volume_reference

COARSE = 512


def _stored():
    results = evidence.load()
    assert results is not None, "derivations/evidence.json is stale: python -m derivations.evidence"
    return results


def _volume_arguments(argv):
    """(mu_min, mu_max, method, samples) of a `workspace volume` command line."""
    def value(flag):
        return argv[argv.index(flag) + 1] if flag in argv else None

    lo, hi = value("--mu-min"), value("--mu-max")
    return (None if lo is None else float(lo), None if hi is None else float(hi), value("--method"), int(value("--samples")))


def test_store_holds_exactly_the_commands_of_the_step():
    assert set(_stored()) == set(evidence.commands()) | {"v0-no-lower-limit"}


def test_stored_error_bars_meet_the_targets():
    """+-0.05 percentage points for V0, +-0.005 for the Table 2 fractions."""
    results = _stored()
    for key, entry in results.items():
        if key.startswith("v0-") and key != "v0-no-lower-limit":
            assert entry["result"]["error"] <= 5e-4, key
        if key.startswith("table2-"):
            assert entry["result"]["error"] <= 5e-3, key


@pytest.mark.parametrize("key", [k for k, argv in evidence.commands().items() if argv[0] == "workspace"])
def test_stored_volumes_agree_with_a_coarse_recomputation(key):
    """Within twice the sum of the two 95% bars: one coarse run misses its own bar one time in twenty (the
    bars' coverage is tested in test_workspace.py), twice the bar about one time in five hundred."""
    stored = _stored()[key]["result"]
    lo, hi, method, _ = _volume_arguments(evidence.commands()[key])
    coarse = workspace.volume(lo, hi, method, samples=COARSE)
    assert abs(coarse.fraction - stored["fraction"]) <= 2 * (coarse.error + stored["error"])
    assert (coarse.of, coarse.method) == (stored["of"], stored["method"])


def test_stored_volumes_hold_the_independent_references():
    """The stored volumes against tests/volume_references.json, computed without the runtime's quadrature: a bug
    regenerated into evidence.json would show here. Within twice the 95% bar (4.7 standard errors: a 0.2% chance
    each of a miss by chance) plus three sigmas of the reference."""
    references = volume_reference.load()
    for key, entry in _stored().items():
        if key.startswith(("v0-rays", "v0-set", "table2-")):
            reference = references["w0" if key.startswith("v0-") else key]
            assert abs(entry["result"]["fraction"] - reference["fraction"]) <= 2 * entry["result"]["error"] + 3 * reference["sigma"], key


@pytest.mark.parametrize("mm, joints", evidence.OFFSETS)
def test_stored_offsets_are_recomputed_exactly(mm, joints):
    stored = _stored()[f"offset-{mm}-{joints}"]["result"]
    assert list(sensitivity.encoder_offset(mm, joints).mu_cube) == pytest.approx(stored["mu_cube"], rel=1e-12)


def test_monte_carlo_reading_agrees_at_a_smaller_size():
    stored = _stored()["v0-no-lower-limit"]["result"]
    small = evidence.v0_without_lower_joint_limit(points=200_000, seed=7)
    assert abs(small["fraction"] - stored["fraction"]) <= small["error"] + stored["error"]


def test_claims_compare_with_the_printed_precision():
    assert evidence._matches(0.9497, 0.0, "0.95") and not evidence._matches(0.9497, 0.0, "0.972")
    assert evidence._matches(0.5074, 0.0, "0.51") and not evidence._matches(0.5074, 0.0, "0.50")
    assert evidence._matches(0.506, 0.002, "0.50")  # within half a unit plus the error bar


def test_claims_from_the_store():
    claims = {c.id: c for c in evidence.claims()}
    assert {c.verdict for c in claims.values()} == {"not-reproduced"}
    assert "0.9497" in claims["fig3-volume"].derived and "None gives 0.972" in claims["fig3-volume"].evidence
    assert "5 of the six printed values" in claims["table2"].evidence
    assert "2.4190" in claims["sec6-encoder-offset"].derived and "Closest, +xyz" in claims["sec6-encoder-offset"].evidence


def test_claims_are_pending_without_a_current_store(tmp_path, monkeypatch):
    monkeypatch.setattr(evidence, "STORE", tmp_path / "evidence.json")
    assert {c.verdict for c in evidence.claims()} == {"pending"}
    (tmp_path / "evidence.json").write_text(json.dumps({"results": {"v0-rays": {"command": "old"}}}), encoding="utf-8")
    assert {c.verdict for c in evidence.claims()} == {"pending"}


def test_step_writes_the_store(tmp_path, monkeypatch, capsys):
    """python -m derivations.evidence, on a reduced list: it runs the shipped command and stores command and output."""
    store = tmp_path / "evidence.json"
    monkeypatch.setattr(evidence, "STORE", store)
    monkeypatch.setattr(evidence, "commands", lambda: {"v0-rays": ["workspace", "volume", "--samples", "64", "--json", "--quiet"]})
    monkeypatch.setattr(evidence, "v0_without_lower_joint_limit", lambda: {"fraction": 1.0, "error": 0.1})  # the real one: above
    assert evidence.main() == 0
    data = json.loads(store.read_text(encoding="utf-8"))
    assert data["results"]["v0-rays"]["command"] == "orthoglide workspace volume --samples 64 --json --quiet"
    assert data["results"]["v0-rays"]["result"]["of"] == "sphere" and evidence.load() is not None
