"""Volumes of W0 and of the dextrous regions: error bars that cover independent references, rays vs set, an
independent Monte Carlo."""

import io
import json

import mpmath
import numpy as np
import pytest
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from orthoglide_sym import workspace
from orthoglide_sym.cli import main
from orthoglide_sym.errors import InputError
from orthoglide_sym.progress import Bar
from tests import volume_reference

COARSE, FINE = 512, workspace.DEFAULT_SAMPLES
REFERENCES = volume_reference.load()
# (region, method): every region in the rays reading, the set reading where an upper bound makes the two differ
COVERED = [(name, "rays") for name in volume_reference.REGIONS] + [(name, "set") for name in ("table2-3", "table2-6", "mu-max-1.3")]
SEEDS = range(12)
COVERAGE_SAMPLES = 1024


def _reference(name, method):
    """(fraction, sigma) of the stored reference: of the sphere for W0, of V0 for a dextrous region."""
    entry = REFERENCES["w0" if name == "w0" else f"{name}-{method}"]
    return entry["fraction"], entry["sigma"]


def _volume(name, method, **kwargs):
    return workspace.volume(*volume_reference.REGIONS[name], method, **kwargs)


def test_the_error_bars_cover_independent_references():
    """The stated 95% half-widths, over 12 seeds at 1024 directions on every region: they cover the reference
    (computed without the code under test, tests/volume_reference.py; its own error is a hundred times smaller)
    at least 88% of the time in all (expected: 95%; 16 misses of 132 are 4 standard deviations above the expected 6.6),
    at least 8 times of 12 on each region, and they are not inflated (the median miss is over a tenth of the bar).
    Found: the default run of lambda <= 1.3 was 2.5 bars away from the reference (bars from a half-resolution grid)."""
    covered, ratios, by_case = 0, [], {}
    for name, method in COVERED:
        reference, sigma = _reference(name, method)
        results = [_volume(name, method, samples=COVERAGE_SAMPLES, seed=seed) for seed in SEEDS]
        hits = sum(abs(r.fraction - reference) <= r.error + 3 * sigma for r in results)
        by_case[f"{name}-{method}"] = hits
        covered += hits
        ratios += [abs(r.fraction - reference) / r.error for r in results]
    total = len(COVERED) * len(SEEDS)
    assert covered >= 0.88 * total and min(by_case.values()) >= 8, (covered, total, by_case)
    assert np.median(ratios) > 0.1, np.median(ratios)


@pytest.mark.parametrize("name, method", [("mu-max-1.3", "rays"), ("mu-max-1.3", "set"), ("w0", "rays")])
def test_the_default_run_holds_the_reference(name, method):
    """`orthoglide workspace volume --mu-max 1.3` (the default settings) within its bar of the reference."""
    result = _volume(name, method)
    reference, sigma = _reference(name, method)
    assert abs(result.fraction - reference) <= result.error + 3 * sigma, (result, reference)
    assert result.error < 2e-3 and result.samples == FINE


def test_the_stored_references_are_reproduced_at_a_smaller_size():
    """tests/volume_references.json is what the current reference code computes (another seed, 16 times fewer directions)."""
    stored = json.loads(volume_reference.STORE.read_text(encoding="utf-8"))
    assert stored["command"] == volume_reference.COMMAND
    assert stored["settings"]["bands"] == volume_reference.BANDS and stored["settings"]["march"] == volume_reference.MARCH
    assert stored["regions"] == {k: {"mu_min": lo, "mu_max": hi} for k, (lo, hi) in volume_reference.REGIONS.items()}
    small = volume_reference.references(bands=volume_reference.BANDS // 16, seed=99)
    assert set(small) == set(REFERENCES)
    for key, value in small.items():
        assert abs(value["fraction"] - REFERENCES[key]["fraction"]) <= 4 * (value["sigma"] + REFERENCES[key]["sigma"]), key


def test_the_student_t_quantile():
    """STUDENT_T is the two-sided 95% quantile of Student's t with REPLICATES - 1 degrees of freedom:
    P(|T| <= t) = 1 - I_{nu / (nu + t^2)}(nu/2, 1/2)."""
    nu, t = workspace.REPLICATES - 1, workspace.STUDENT_T
    inside = 1 - mpmath.betainc(nu / 2, 0.5, 0, nu / (nu + t * t), regularized=True)
    assert abs(inside - 0.95) < 1e-5


def test_a_seed_gives_the_same_result_and_another_seed_another():
    a, b, c = (workspace.volume(0.5, 2.0, samples=COARSE, seed=s) for s in (1, 1, 2))
    assert a == b and a.fraction != c.fraction and a.seed == 1


@pytest.mark.parametrize("method", workspace.METHODS)
def test_v0_error_bars_shrink_to_the_target(method):
    """The bars' honesty is the coverage test above; here their size: 28 times the directions, a bar at least
    four times smaller (N^-3/4, for an integrand with jumps, gives 12), within the +-0.05 percentage points asked for."""
    coarse, fine = workspace.volume(method=method, samples=COARSE), workspace.volume(method=method, samples=FINE)
    assert fine.error < coarse.error / 4 and fine.error <= 5e-4 and fine.of == "sphere"


def test_v0_is_star_shaped_from_the_isotropic_point():
    rays, whole = workspace.volume(method="rays", samples=FINE), workspace.volume(method="set", samples=FINE)
    assert abs(rays.fraction - whole.fraction) < 1e-9


def test_v0_matches_an_independent_monte_carlo():
    """Uniform points in the ball, W0 membership from the generated eq. (3) and the sign of eq. (6)'s numerator."""
    rng = np.random.default_rng(20040101)
    p = rng.uniform(-1, 1, (400_000, 3))
    p = p[np.sum(p**2, axis=1) < 1]
    rho = gk.inverse_kinematics(*p.T, 1.0, 1, 1, 1)
    inside = gj.parallel_singularity_numerator(*p.T, *rho) < 0
    mc, sigma = inside.mean(), inside.std() / np.sqrt(len(p))
    quadrature = workspace.volume(samples=FINE)
    assert abs(mc - quadrature.fraction) <= 4 * sigma + quadrature.error


def test_a_ray_locates_the_border_of_w0_to_its_bisection_resolution():
    """Along the Q-axis direction (1, 1, 1)/sqrt(3), W0 ends at the flat singularity: at P2 = (1, 1, 1)/sqrt(6), radius
    1/sqrt(2), where every joint is 1/sqrt(6) + sqrt(2/3) = sqrt(3/2) (eq. 3) and the numerator of eq. (6) vanishes. The
    change of membership is bisected to 2^-32 of a scan cell (1/SCAN), so the ray's r^3 is 2^(-3/2) within
    3 r^2 2^-32 / SCAN (2.7e-12), in both readings. The error bars cannot see a coarser bisection: its error averages out."""
    u = np.full((1, 3), 1 / np.sqrt(3))
    radii = workspace._scan_radii(workspace.SCAN)
    inside = np.concatenate([[True], workspace._in_w0(u * radii[1:, None])])[None, :]
    first, whole = workspace._ray_volumes(u, inside, radii, workspace.Region())
    tolerance = 3 * 0.5 * 2.0**-32 / workspace.SCAN
    assert abs(first[0] - 2**-1.5) <= tolerance and abs(whole[0] - 2**-1.5) <= tolerance


def test_rays_region_is_inside_the_set():
    """Along each ray the region is cut at its first failure, so on the same directions it never exceeds
    the set; lambda <= 2 re-enters along some rays, so there it is strictly smaller."""
    rays, whole = (workspace.volume(mu_max=2.0, method=m, samples=COARSE) for m in workspace.METHODS)
    assert rays.fraction < whole.fraction - 1e-4


def test_tighter_bounds_give_smaller_regions():
    wide, narrow = (workspace.volume(mu, 1 / mu, samples=COARSE).fraction for mu in (1 / 3, 1 / 2))
    assert narrow < wide


@pytest.mark.parametrize(
    "kwargs, words",
    [
        ({"mu_min": 1.5}, "mu_min must lie in"),
        ({"mu_max": 0.5}, "mu_max must lie in"),
        ({"mu_min": float("nan")}, "mu_min must be finite"),
        ({"method": "grid"}, "method must be one of"),
        ({"samples": 10}, "samples must be an integer"),
        ({"seed": -1}, "seed must be an integer"),
        ({"seed": 2**64}, "seed must be an integer"),
    ],
)
def test_volume_rejects_bad_arguments(kwargs, words):
    with pytest.raises(InputError, match=words):
        workspace.volume(**kwargs)


def test_progress_bar_draws_in_place_and_ends_the_line():
    stream = io.StringIO()
    bar = Bar("volume", stream)
    for done in range(1, 5):
        bar(done, 4)
    text = stream.getvalue()
    assert text.count("\r") == 4 and text.endswith("100%\n") and "[" + "#" * 30 + "]" in text


def test_cli_volume_json_keys_and_no_bar_off_a_terminal(capsys):
    assert main(["workspace", "volume", "--mu-min", "0.5", "--samples", "512", "--json"]) == 0
    out, err = capsys.readouterr()
    data = json.loads(out)
    assert {"fraction", "error", "of", "method"} <= set(data) and data["of"] == "V0" and data["method"] == "rays"
    assert err == ""  # stderr is not a terminal under pytest: no progress bar
    assert main(["workspace", "volume", "--samples", "512", "--method", "set", "--quiet"]) == 0
    assert "of the sphere's volume" in capsys.readouterr().out


@pytest.mark.parametrize(
    "argv, words",
    [
        (["workspace", "volume", "--mu-min", "1"], "--mu-min must lie in (0, 1)"),
        (["workspace", "volume", "--mu-max", "-3"], "--mu-max must lie in"),
        (["workspace", "volume", "--mu-min", "nan"], "finite number"),
        (["workspace", "volume", "--samples", "1e4"], "expected an integer"),
        (["workspace", "volume", "--method", "grid"], "invalid choice"),
        (["workspace"], "required"),
    ],
)
def test_cli_volume_bad_input_is_one_line_and_exit_2(capsys, argv, words):
    assert main(argv) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.strip().splitlines()) == 1 and words in err


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_cli_volume_shows_a_bar_on_a_terminal_unless_quiet(capsys, monkeypatch):
    terminal = _Terminal()
    monkeypatch.setattr("orthoglide_sym.progress.sys.stderr", terminal)
    assert main(["workspace", "volume", "--samples", "512"]) == 0
    assert terminal.getvalue().startswith("\rvolume [") and terminal.getvalue().endswith("100%\n")
    terminal.seek(0)
    terminal.truncate()
    assert main(["workspace", "volume", "--samples", "512", "--quiet"]) == 0
    assert terminal.getvalue() == ""
    capsys.readouterr()
