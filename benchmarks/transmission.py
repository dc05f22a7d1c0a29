"""Benchmark: the closed-form transmission-factor kernel against batched numpy.linalg.svd.

    python benchmarks/transmission.py [--points N] [--json]

Times, in one run and from the same N poses (p, rho) of W0 (default 10^6, drawn with a fixed
seed; eq. (3) is not timed), the generated closed-form kernels (`workspace.factors_at`, CHUNK
points at a time) and numpy.linalg.svd of the generated inverse Jacobian (eq. 5, built for all
points, then one batched svd call), both ending with the three factors; prints points per
second for each, their ratio and the largest relative difference between the two. A script,
not a test: timings depend on the machine. The kernel's memory beyond its input and result is
bounded by the chunk, whatever N; the svd path holds N 3x3 matrices at once.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from orthoglide_sym import workspace


def points_of_w0(n: int, seed: int = 20040101) -> np.ndarray:
    """n points of W0 (|p| < 1, assembly mode m = -1), uniform, reproducible."""
    rng = np.random.default_rng(seed)
    found = []
    while sum(len(f) for f in found) < n:
        p = rng.uniform(-1, 1, (max(n, 1024), 3))
        p = p[np.sum(p**2, axis=1) < 0.999]
        rho = gk.inverse_kinematics(*p.T, 1.0, 1, 1, 1)
        found.append(p[gj.parallel_singularity_numerator(*p.T, *rho) < -1e-6])
    return np.concatenate(found)[:n]


def factors_by_svd(p: np.ndarray, rho: np.ndarray) -> np.ndarray:
    """Ascending transmission factors: reciprocals of the singular values of the generated J^-1."""
    return 1 / np.linalg.svd(gj.inverse_jacobian(*p.T, *rho.T), compute_uv=False)


def timed(fn, *args: np.ndarray) -> tuple[float, np.ndarray]:
    start = time.perf_counter()
    out = fn(*args)
    return time.perf_counter() - start, out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=10**6, help="number of points (default 10^6)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.points < 1:
        parser.error(f"--points must be positive, got {args.points}")
    p = points_of_w0(args.points)
    rho = np.stack(gk.inverse_kinematics(*p.T, 1.0, 1, 1, 1), axis=-1)
    kernel_time, ours = timed(workspace.factors_at, p, rho)
    svd_time, reference = timed(factors_by_svd, p, rho)
    result = {
        "points": args.points,
        "kernel_points_per_s": args.points / kernel_time,
        "svd_points_per_s": args.points / svd_time,
        "ratio": svd_time / kernel_time,
        "max_relative_difference": float(np.max(np.abs(ours - reference) / reference)),
    }
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(
            f"{args.points} points of W0\n"
            f"kernel (closed form):       {result['kernel_points_per_s']:.3e} points/s\n"
            f"numpy.linalg.svd (batched): {result['svd_points_per_s']:.3e} points/s\n"
            f"ratio: {result['ratio']:.1f}x; largest relative difference {result['max_relative_difference']:.1e}"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
