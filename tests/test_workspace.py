"""Volumes of W0 and of the dextrous regions: error bars honest, rays vs set, an independent Monte Carlo."""

import io
import json

import numpy as np
import pytest
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from orthoglide_sym import workspace
from orthoglide_sym.cli import main
from orthoglide_sym.errors import InputError
from orthoglide_sym.progress import Bar

COARSE, FINE = 512, workspace.DEFAULT_SAMPLES


def _agree(a, b):
    """Two estimates of one quantity agree within the sum of their stated error bars."""
    return abs(a.fraction - b.fraction) <= a.error + b.error


@pytest.mark.parametrize("method", workspace.METHODS)
def test_v0_error_bars_are_honest(method):
    coarse, fine = workspace.volume(method=method, samples=COARSE), workspace.volume(method=method, samples=FINE)
    assert _agree(coarse, fine) and fine.error < coarse.error and fine.of == "sphere"
    assert fine.error <= 5e-4  # the +-0.05 percentage points asked for, at the default resolution already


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


@pytest.mark.parametrize("bounds", [(0.5, 2.0), (None, 2.0), (1 / 3, None)])
def test_dextrous_error_bars_are_honest(bounds):
    lo, hi = bounds
    for method in workspace.METHODS:
        coarse = workspace.volume(lo, hi, method, samples=COARSE)
        fine = workspace.volume(lo, hi, method, samples=2048)
        assert _agree(coarse, fine) and fine.of == "V0" and 0 < fine.fraction < 1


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
