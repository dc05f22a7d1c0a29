"""Reference volumes of W0 and of dextrous regions, computed without orthoglide_sym.workspace.

    python -m tests.volume_reference     # rewrites tests/volume_references.json (about ten minutes)

The checked-in references test the error bars of `workspace.volume` (tests/test_workspace.py); a test
recomputes them at a smaller size and checks that both agree.

Directions: stratified random on the unit sphere (L = 1): `BANDS` equal bands in z = cos(polar angle)
times 2 `BANDS` equal sectors in azimuth, two independent uniform directions in each cell (so the
estimate is unbiased, and the two give its variance). Along each ray a march of `MARCH` nodes
(four times as fine as the quadrature's scan), each change of membership refined by `BISECTIONS`
bisections. Membership: |p| < 1, the assembly mode m = -1 of p0 on the branch s = (+1, +1, +1)
(px/rx + py/ry + pz/rz < 1, eq. 3 for rho), and the bounds on the transmission factors, the
reciprocals of the singular values of J^-1 (eq. 5) by numpy.linalg.svd. rays: the volume swept up to
the first failure along each ray; set: every point of the region. A region's fraction of V0 is the
ratio of the two means, with the ratio estimator's standard error (one sigma).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

STORE = Path(__file__).with_name("volume_references.json")
BANDS = 512
"""z bands (2 BANDS^2 cells, 4 BANDS^2 directions: about a million)."""
SEED = 1729
MARCH = 256
BISECTIONS = 36
BLOCK = 1024
"""Rays marched at once."""

REGIONS = {
    "w0": (None, None),
    "table2-1": (1 / 3, None),
    "table2-2": (1 / 3, 3.0),
    "table2-3": (None, 3.0),
    "table2-4": (0.5, None),
    "table2-5": (0.5, 2.0),
    "table2-6": (None, 2.0),
    "mu-max-1.3": (None, 1.3),
}
"""name -> (mu_min, mu_max): W0 and Table 2's six regions, and one small region about the isotropic point."""
COMMAND = "python -m tests.volume_reference"


def directions(bands: int, seed: int) -> np.ndarray:
    """(cells, 2, 3): two uniform random directions in each cell of the bands x 2 bands grid."""
    rng = np.random.default_rng(seed)
    band, sector = np.divmod(np.arange(2 * bands * bands), 2 * bands)
    z = -1 + (band[:, None] + rng.random((len(band), 2))) * 2 / bands
    azimuth = (sector[:, None] + rng.random((len(band), 2))) * np.pi / bands
    sine = np.sqrt(1 - z**2)
    return np.stack([sine * np.cos(azimuth), sine * np.sin(azimuth), z], axis=-1)


def membership(points: np.ndarray) -> np.ndarray:
    """(len(REGIONS), n): whether each point of the open unit sphere lies in each region."""
    rho = np.stack(gk.inverse_kinematics(*points.T, 1.0, 1, 1, 1), axis=-1)
    w0 = np.sum(points / rho, axis=1) < 1
    sigma = np.linalg.svd(np.asarray(gj.inverse_jacobian(*points.T, *rho.T)), compute_uv=False)
    low, high = 1 / sigma[:, 0], 1 / sigma[:, -1]
    rows = []
    for mu_min, mu_max in REGIONS.values():
        inside = w0.copy()
        if mu_min is not None:
            inside &= low >= mu_min
        if mu_max is not None:
            inside &= high <= mu_max
        rows.append(inside)
    return np.array(rows)


def ray_volumes(u: np.ndarray) -> np.ndarray:
    """(2 readings (rays, set), len(REGIONS), rays): volume fractions of the unit sphere swept along each ray."""
    radii = np.append(np.arange(MARCH) / MARCH, 1 - 2.0**-40)
    scanned = membership((u[:, None, :] * radii[None, 1:, None]).reshape(-1, 3)).reshape(len(REGIONS), len(u), MARCH)
    inside = np.concatenate([np.ones((len(REGIONS), len(u), 1), bool), scanned], axis=2)
    region, ray, cell = np.nonzero(inside[:, :, :-1] != inside[:, :, 1:])
    lo, hi = radii[cell], radii[cell + 1]
    leaving = inside[region, ray, cell]
    for _ in range(BISECTIONS):
        mid = (lo + hi) / 2
        same = membership(u[ray] * mid[:, None])[region, np.arange(len(ray))] == leaving
        lo, hi = np.where(same, mid, lo), np.where(same, hi, mid)
    cube = ((lo + hi) / 2) ** 3
    out = np.empty((2, len(REGIONS), len(u)))
    out[0] = 1.0  # rays: up to the first failure (the first change, which leaves)
    key = region * len(u) + ray
    first, index = np.unique(key, return_index=True)
    out[0].flat[first] = cube[index]
    out[1] = inside[:, :, -1] + np.bincount(key, weights=np.where(leaving, cube, -cube), minlength=len(REGIONS) * len(u)).reshape(len(REGIONS), -1)
    return out


def references(bands: int = BANDS, seed: int = SEED) -> dict[str, dict[str, float]]:
    """{"w0": {fraction, sigma} of the sphere, "<region>-<reading>": {fraction, sigma} of V0}."""
    u = directions(bands, seed).reshape(-1, 3)
    volumes = np.concatenate([ray_volumes(u[s : s + BLOCK]) for s in range(0, len(u), BLOCK)], axis=2)
    pairs = volumes.reshape(2, len(REGIONS), -1, 2)  # the two directions of each cell

    def stratified(values: np.ndarray) -> tuple[float, float]:
        """Mean over the cells of each cell's mean, and its standard error from the within-cell differences."""
        cells = len(values)
        return float(values.mean()), float(math.sqrt(np.sum((values[:, 0] - values[:, 1]) ** 2) / 4) / cells)

    v0, v0_sigma = stratified(pairs[0, 0])
    out = {"w0": {"fraction": v0, "sigma": v0_sigma}}
    for k, name in enumerate(REGIONS):
        if name == "w0":
            continue
        for reading, label in enumerate(("rays", "set")):
            ratio = pairs[reading, k].mean() / pairs[reading, 0].mean()
            _, sigma = stratified(pairs[reading, k] - ratio * pairs[reading, 0])
            out[f"{name}-{label}"] = {"fraction": float(ratio), "sigma": sigma / pairs[reading, 0].mean()}
    return out


def load() -> dict[str, dict[str, float]]:
    data: dict[str, dict[str, float]] = json.loads(STORE.read_text(encoding="utf-8"))["references"]
    return data


def main() -> int:
    data = {
        "command": COMMAND,
        "settings": {"bands": BANDS, "directions": 4 * BANDS**2, "seed": SEED, "march": MARCH, "bisections": BISECTIONS},
        "regions": {name: {"mu_min": lo, "mu_max": hi} for name, (lo, hi) in REGIONS.items()},
        "references": references(),
    }
    STORE.write_text(json.dumps(data, indent=2) + "\n", encoding="utf-8", newline="\n")
    print(f"wrote {len(data['references'])} references to {STORE}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
