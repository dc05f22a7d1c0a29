"""Numeric evidence for Fig. 3, Table 2 and Section 6, computed by a separate step.

    python -m derivations.evidence      # a few minutes: rewrites derivations/evidence.json

`python -m derivations` must stay fast, so the workspace volumes and the encoder-offset extremes
are not computed there. This step runs the shipped command (`python -m orthoglide_sym ...
--json`, as a subprocess: derivations never import the runtime) with the settings below and
stores every command line with its output in evidence.json, together with a Monte-Carlo estimate
for one more reading of V0 computed here from the derived expressions. `claims()` (called by
derivations/transmission.py) compares the stored numbers with the printed ones (printed.py) at
the printed precision. tests/test_evidence.py recomputes every stored number at a coarse
resolution and checks that both agree within their error bars, and that evidence.json holds
exactly the commands listed here.
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from collections.abc import Iterator
from decimal import Decimal
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp

from . import jacobian, kinematics, printed
from .claims import PENDING, Claim, verdict_from
from .model import L, px, py, pz, rx, ry, rz

ROOT = Path(__file__).resolve().parent.parent
STORE = Path(__file__).with_suffix(".json")
V0_SAMPLES = 262144
TABLE2_SAMPLES = 65536
MC_POINTS = 4_000_000
MC_SEED = 20040101
MC_COMMAND = f"python -m derivations.evidence (Monte Carlo, {MC_POINTS} points, seed {MC_SEED})"
OFFSETS = ((5, "xyz"), (10, "xyz"), (-5, "xyz"), (-10, "xyz"), (5, "x"), (10, "x"), (5, "xy"), (10, "xy"))


def _bound(value: sp.Expr | None) -> str | None:
    return None if value is None else repr(float(value))


def commands() -> dict[str, list[str]]:
    """Result id -> arguments of the `orthoglide` command producing it (JSON output)."""
    out = {}
    for method in ("rays", "set"):
        out[f"v0-{method}"] = ["workspace", "volume", "--method", method, "--samples", str(V0_SAMPLES)]
        for k, (lo, hi) in enumerate(printed.TABLE2, start=1):
            bounds = [a for flag, v in (("--mu-min", lo), ("--mu-max", hi)) if v is not None for a in (flag, _bound(v))]
            out[f"table2-{k}-{method}"] = ["workspace", "volume", *bounds, "--method", method, "--samples", str(TABLE2_SAMPLES)]
    for mm, joints in OFFSETS:
        out[f"offset-{mm}-{joints}"] = ["sensitivity", "--offset", str(mm), "--joints", joints]
    return {key: [*argv, "--json"] + (["--quiet"] if argv[0] == "workspace" else []) for key, argv in out.items()}


def command_line(argv: list[str]) -> str:
    return "orthoglide " + " ".join(argv)


# --- Monte Carlo from the derived expressions --------------------------------------------------


@cache
def _branch_functions() -> tuple[Any, Any]:
    """numpy functions of the derived eq. (3) on branch s = (+1, +1, +1) and of eq. (6)'s numerator (L = 1)."""
    ik = kinematics.inverse_kinematics().subs(dict.fromkeys(kinematics.S, 1)).subs(L, 1)
    numerator = sp.fraction(sp.factor(jacobian.inverse_jacobian_det()))[0]
    return (
        sp.lambdify((px, py, pz), list(ik), modules="numpy"),
        sp.lambdify((px, py, pz, rx, ry, rz), numerator, modules="numpy"),
    )


def v0_without_lower_joint_limit(points: int = MC_POINTS, seed: int = MC_SEED) -> dict[str, float]:
    """Fraction of the sphere's volume of {p in C_L : branch +++ in mode m = -1}, joint values of any sign.

    Drops the lower joint limit rho > 0 of (2), the only limit that cuts the branch at the
    sphere: uniform points in the cube [-1, 1]^3, 3-sigma error bar.
    """
    ik, numerator = _branch_functions()
    rng = np.random.default_rng(seed)
    p = rng.uniform(-1, 1, (points, 3))
    inside = np.all(1 - (np.sum(p**2, axis=1, keepdims=True) - p**2) > 0, axis=1)
    q = p[inside]
    hit = np.zeros(points, bool)
    hit[np.flatnonzero(inside)] = numerator(*q.T, *ik(*q.T)) < 0
    scale = 8 / (4 * math.pi / 3)
    return {"fraction": float(hit.mean() * scale), "error": float(3 * hit.std() / math.sqrt(points) * scale)}


# --- The step ----------------------------------------------------------------------------------


def run(argv: list[str]) -> dict[str, Any]:
    """The JSON output of `python -m orthoglide_sym ARGV` (the shipped command)."""
    done = subprocess.run([sys.executable, "-m", "orthoglide_sym", *argv], cwd=ROOT, capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def compute() -> dict[str, Any]:
    results = {key: {"command": command_line(argv), "result": run(argv)} for key, argv in commands().items()}
    results["v0-no-lower-limit"] = {"command": MC_COMMAND, "result": v0_without_lower_joint_limit()}
    return {"regenerate": "python -m derivations.evidence", "results": results}


def main() -> int:
    data = compute()
    STORE.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8", newline="\n")
    print(f"wrote {len(data['results'])} results to {STORE}")
    return 0


def load() -> dict[str, dict[str, Any]] | None:
    """The stored results, or None when evidence.json is missing or does not hold exactly commands()."""
    if not STORE.exists():
        return None
    results = json.loads(STORE.read_text(encoding="utf-8"))["results"]
    expected = {key: command_line(argv) for key, argv in commands().items()} | {"v0-no-lower-limit": MC_COMMAND}
    if {key: results.get(key, {}).get("command") for key in expected} != expected:
        return None
    return results


# --- Claims ------------------------------------------------------------------------------------


def _matches(derived: float, error: float, shown: str) -> bool:
    """Does `derived` +- `error` round to the printed `shown` (within half a unit of its last digit)?"""
    half_unit = float(Decimal(1).scaleb(Decimal(shown).as_tuple().exponent)) / 2
    return abs(derived - float(shown)) <= half_unit + error


def _pm(result: dict[str, Any], digits: int = 5) -> str:
    """fraction +- error, the error to two significant digits (a bar smaller than the fraction's last digit still shows)."""
    return f"{result['fraction']:.{digits}f} +- {result['error']:.2g}"


def _bounds_text(lo: sp.Expr | None, hi: sp.Expr | None) -> str:
    if lo is not None and hi is not None:
        return f"mu in [{lo}, {hi}]"
    return f"mu >= {lo}" if lo is not None else f"mu <= {hi}"


def _pending(id: str, section: str, title: str, paper: str) -> Claim:
    return Claim(
        id=id,
        section=section,
        title=title,
        paper=paper,
        derived="not computed",
        method="numeric",
        verdict=PENDING,
        evidence="derivations/evidence.json is missing or stale: run python -m derivations.evidence",
    )


def claims() -> Iterator[Claim]:
    results = load()
    fig3 = ("fig3-volume", "3.1", "The singularity-free workspace W0 is 97.2% of the sphere's volume (Fig. 3)")
    table2 = ("table2", "4.3", "Table 2: dextrous workspaces for six bounds on the transmission factors, as fractions of V0")
    sec6 = ("sec6-encoder-offset", "6", "Encoder offsets of 5 and 10 mm change the prototype's cube factors to [0.50, 2.42] and [0.50, 3.42]")
    paper_fig3 = f"V0 = {printed.FIG3_V0_FRACTION} of the sphere's volume"
    paper_table2 = "; ".join(f"{_bounds_text(lo, hi)}: {v} V0" for (lo, hi), v in printed.TABLE2.items())
    paper_sec6 = "; ".join(f"{mm} mm: [{lo}, {hi}]" for mm, (lo, hi) in printed.SEC6_OFFSET_MU_CUBE.items())
    if results is None:
        yield _pending(*fig3, paper_fig3)
        yield _pending(*table2, paper_table2)
        yield _pending(*sec6, paper_sec6)
        return
    yield _fig3_claim(results, fig3, paper_fig3)
    yield _table2_claim(results, table2, paper_table2)
    yield _sec6_claim(results, sec6, paper_sec6)


def _normalisation_check(results: dict[str, Any]) -> tuple[list[float], int, int]:
    """Table 2's dextrous volumes (rays, fractions of the sphere), and how many printed fractions they
    reproduce when divided by the paper's V0 (0.972 V_sphere) and by ours."""
    v0 = results["v0-rays"]["result"]["fraction"]
    dextrous = [results[f"table2-{k}-rays"]["result"]["fraction"] * v0 for k in range(1, 7)]
    shown = list(printed.TABLE2.values())
    by_paper = sum(_matches(v / float(printed.FIG3_V0_FRACTION), 0.0, s) for v, s in zip(dextrous, shown))
    by_ours = sum(_matches(v / v0, 0.0, s) for v, s in zip(dextrous, shown))
    return dextrous, by_paper, by_ours


def _fig3_claim(results: dict[str, Any], head: tuple[str, str, str], paper: str) -> Claim:
    rays, whole = results["v0-rays"], results["v0-set"]
    no_lower = results["v0-no-lower-limit"]["result"]
    v0 = rays["result"]
    star = abs(v0["fraction"] - whole["result"]["fraction"]) <= v0["error"] + whole["result"]["error"]
    readings = [whole["result"], v0, no_lower, {"fraction": 1.0, "error": 0.0}]
    reproduced = [r["fraction"] for r in readings if _matches(r["fraction"], r["error"], printed.FIG3_V0_FRACTION)]
    dextrous, by_paper, by_ours = _normalisation_check(results)
    return verdict_from(
        *head,
        paper,
        f"V0 = {_pm(v0)} of the sphere's volume: |p| < L on the branch s = (+1, +1, +1) in the assembly mode m = -1 "
        "of p0, i.e. the sphere minus the part beyond the flat singularity in the first octant",
        holds=_matches(v0["fraction"], v0["error"], printed.FIG3_V0_FRACTION),
        method="numeric",
        evidence=(
            "Definitions tried, with what each gives (fractions of the sphere's volume): "
            f"(1) the set |p| < L, s = +++, m = -1: {_pm(whole['result'])} ({whole['command']}); "
            "(2) the part reached from p0 along rays up to the first singularity (the paper's method for Table 2): "
            f"{_pm(v0)} ({rays['command']}), {'the same: W0 is star-shaped about p0' if star else 'not the same'}; "
            "(3) the joint limits (2) cut nothing more: inside the sphere the branch +++ has 0 < rho <= 2L (claim eq3-branch); "
            "(4) the serial singularity bounds nothing: inside the closed sphere it meets only the three great circles of the "
            "coordinate planes on its surface; (5) dropping the lower joint limit rho > 0, the m = -1 region of the branch "
            f"+++ inside the cylinders C_L is {_pm(no_lower, 4)} (Monte Carlo), and leaves the sphere; "
            "(6) counting the region beyond the flat singularity too (it is singularity-free in the other assembly mode "
            "m = +1): the whole sphere, 1. "
            + (f"Reproducing {printed.FIG3_V0_FRACTION}: {reproduced}. " if reproduced else f"None gives {printed.FIG3_V0_FRACTION}. ")
            + f"Table 2 cross-check: the six dextrous volumes (rays) divided by {printed.FIG3_V0_FRACTION} V_sphere instead "
            f"of V0 are {', '.join(f'{v / float(printed.FIG3_V0_FRACTION):.3f}' for v in dextrous)}: {by_paper} of the six "
            f"round to the printed values, against {by_ours} with our V0"
        ),
    )


def _table2_claim(results: dict[str, Any], head: tuple[str, str, str], paper: str) -> Claim:
    rows = []
    matches = []
    for k, ((lo, hi), shown) in enumerate(printed.TABLE2.items(), start=1):
        rays, whole = (results[f"table2-{k}-{m}"]["result"] for m in ("rays", "set"))
        matches.append(_matches(rays["fraction"], rays["error"], shown))
        rows.append(f"{_bounds_text(lo, hi)}: rays {_pm(rays, 4)}, set {_pm(whole, 4)}")
    commands = "; ".join(results[f"table2-{k}-{m}"]["command"] for k in (1, 6) for m in ("rays", "set"))
    _, by_paper, _ = _normalisation_check(results)
    return verdict_from(
        *head,
        paper,
        "fractions of V0 (rays = reached from p0 along rays, the paper's method; set = the whole region): " + "; ".join(rows),
        holds=all(matches),
        method="numeric",
        evidence=(
            "dextrous region = the part of W0 where the three transmission factors (singular values of J, closed-form "
            "kernels) meet the bounds; volumes by quadrature over ray directions with bisection along rays, error bars "
            f"95% half-widths from 8 randomly rotated copies of the direction grid ({TABLE2_SAMPLES} directions in all). "
            "Printed values matched by the rays reading: "
            f"{sum(matches)} of 6 ({', '.join(v for v, ok in zip(printed.TABLE2.values(), matches) if ok) or 'none'}). "
            "The two readings differ only where an upper bound is crossed twice along a ray. With the paper's "
            f"V0 = {printed.FIG3_V0_FRACTION} V_sphere as denominator (see fig3-volume), {by_paper} of the six printed "
            "values are reproduced. "
            f"Commands, e.g.: {commands}"
        ),
    )


def _models(results: dict[str, Any]) -> dict[str, dict[int, dict[str, Any]]]:
    """Offset model ('+xyz', '-xyz', '+x', ...) -> {offset in mm: stored result}, for the printed offsets."""
    models: dict[str, dict[int, dict[str, Any]]] = {}
    for mm, joints in OFFSETS:
        models.setdefault(f"{'+' if mm > 0 else '-'}{joints}", {})[abs(mm)] = results[f"offset-{mm}-{joints}"]["result"]
    return {name: runs for name, runs in models.items() if set(runs) == set(printed.SEC6_OFFSET_MU_CUBE)}


def _sec6_claim(results: dict[str, Any], head: tuple[str, str, str], paper: str) -> Claim:
    def matched(runs: dict[int, dict[str, Any]]) -> list[bool]:
        return [
            _matches(value, 0.0, shown)
            for mm, pair in printed.SEC6_OFFSET_MU_CUBE.items()
            for value, shown in zip(runs[mm]["mu_cube"], pair)
        ]

    def ranges(runs: dict[int, dict[str, Any]]) -> str:
        return ", ".join(f"{mm} mm [{runs[mm]['mu_cube'][0]:.4f}, {runs[mm]['mu_cube'][1]:.4f}]" for mm in printed.SEC6_OFFSET_MU_CUBE)

    def deviation(runs: dict[int, dict[str, Any]]) -> float:
        """The largest relative deviation from the four printed ends."""
        return max(
            abs(value - float(shown)) / float(shown)
            for mm, pair in printed.SEC6_OFFSET_MU_CUBE.items()
            for value, shown in zip(runs[mm]["mu_cube"], pair)
        )

    models = _models(results)
    best = min(models, key=lambda name: deviation(models[name]))
    runs = models[best]
    ok = matched(runs)
    labels = [f"{mm} mm {end}" for mm in printed.SEC6_OFFSET_MU_CUBE for end in ("min", "max")]
    design = runs[5]["design"]
    corners = {round(v / design["L"], 9) for r in runs.values() for v in (*r["at_min"], *r["at_max"])}
    on_q_axis = corners <= {round(design["p_min"] / design["L"], 9), round(design["p_max"] / design["L"], 9)} and all(
        len({round(v, 9) for v in r[key]}) == 1 for r in runs.values() for key in ("at_min", "at_max")
    )
    model = runs[5]["model"]
    return verdict_from(
        *head,
        paper,
        f"{ranges(runs)}; model {best}: actual joint values = commanded {best[0]} |offset| on joints {model['joints']}; "
        f"controller: {model['controller']}; {model['pose']}; {model['factors']}; over {model['set']}",
        holds=all(ok),
        method="numeric",
        evidence=(
            "Models tried (the prototype: strategy #1, 200 mm cube, mu in [0.5, 2], L = 310.6 mm), with how many of the four "
            "printed ends each reproduces and its largest relative deviation from them: "
            + "; ".join(f"{name}: {ranges(r)} ({sum(matched(r))} of 4, {deviation(r):.1%})" for name, r in models.items())
            + f". Closest, {best}: printed ends reproduced: {', '.join(lab for lab, hit in zip(labels, ok) if hit) or 'none'}; "
            f"not: {', '.join(lab for lab, hit in zip(labels, ok) if not hit) or 'none'}. "
            + ("Its extremes sit at the cube's corners Q- and Q+ on the Q-axis. " if on_q_axis else "")
            + (
                f"Its smallest factor rises above the design's {float(printed.SEC6_MU):g} (which stays a valid lower bound, "
                "not the range): the offset moves Q- away from its critical value while it moves Q+ towards the flat "
                "singularity. "
                if all(r["mu_cube"][0] > float(printed.SEC6_MU) for r in runs.values())
                else ""
            )
            + "Commands: "
            + "; ".join(
                results[f"offset-{mm if best[0] == '+' else -mm}-{best[1:]}"]["command"] for mm in printed.SEC6_OFFSET_MU_CUBE
            )
        ),
    )


if __name__ == "__main__":
    sys.exit(main())
