"""Benchmark: the closed-form transmission-factor kernels (numpy and C) against batched numpy.linalg.svd.

    python benchmarks/transmission.py [--points N] [--reference K] [--cflags FLAGS] [--json]

Times, in one run and from the same N poses (p, rho) of W0 (default 10^6, drawn with a fixed seed;
eq. (3) is not timed):

  kernel  the generated numpy kernel (`workspace.factors_at`, CHUNK points at a time);
  svd     numpy.linalg.svd of the generated inverse Jacobian (eq. 5, built for all points, then one
          batched svd call);
  c       the C target's batched kernel (generated/c/orthoglide.c, orthoglide_transmission_factors_batch),
          compiled here when a C compiler (cc) exists, with --cflags (default: -std=c99 -O3 -march=native
          -fno-math-errno, and -mprefer-vector-width=512 where the compiler takes it: the machine's vector
          units, all their width (on x86 GCC and Clang prefer 256 bits); no -ffast-math, so the arithmetic
          stays IEEE and -std=c99 keeps fused multiply-adds off) and also with the tests' -std=c99 -O2;

each ending with the three factors. It prints points per second, the ratios to svd, the largest
relative difference of each against svd, and the accuracy of each against the exact singular values of
the J^-1 of the given doubles (50 digits, mpmath) on K of the points and on K points next to the parallel
and the serial singularities, in units u = 2^-53. Then the peak memory that inverse_kinematics, jacobian
and transmission_factors allocate beyond their input and result on N points (tracemalloc): bounded by
the chunk. A script, not a test: timings depend on the machine (CPU time, the best of --repeat runs).

The largest relative difference against svd (about 4e-11 on the default points) is svd's error, not the
kernel's: `largest_difference_against_svd` computes the exact factors where the two differ most. There
the pose is next to the parallel singularity (condition number lambda_max/lambda_min near 10^6) and
svd, backward stable, loses about u times the condition number on lambda_max, 1/s_min; the kernel
takes s_min from det J^-1 of eq. (6), whose numerator is recomputed compensated where its terms cancel,
and stays within a few u. A closed form without that compensation loses as much as svd there (its
det J^-1 has the numerator's cancellation): that refinement is what brings it to a few units.
"""

from __future__ import annotations

import argparse
import ctypes
import json
import shlex
import shutil
import subprocess
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import mpmath
import numpy as np
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk

from orthoglide_sym import jacobian, kinematics, workspace

ROOT = Path(__file__).resolve().parent.parent
C_SOURCE = ROOT / "generated" / "c" / "orthoglide.c"
FAST_FLAGS = "-std=c99 -O3 -march=native -fno-math-errno"
WIDE_VECTORS = "-mprefer-vector-width=512"  # x86 only: added where the compiler takes it
TEST_FLAGS = "-std=c99 -O2"
U = 2.0**-53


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


def near_singularities(k: int, seed: int = 7) -> tuple[np.ndarray, np.ndarray]:
    """k points of W0 at relative distance 1e-6..1e-1 from the flat parallel singularity (bisected along rays into
    the first octant), and k within 1e-8..1e-2 (of the radicand of eq. 3) of the serial one."""
    rng = np.random.default_rng(seed)
    u = rng.uniform(0.05, 1, (4 * k, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]

    def numerator(r: np.ndarray) -> np.ndarray:
        x = r[:, None] * u
        return gj.parallel_singularity_numerator(*x.T, *gk.inverse_kinematics(*x.T, 1.0, 1, 1, 1))

    crosses = numerator(np.full(len(u), 1 - 1e-9)) > 0
    u = u[crosses][:k]
    lo, hi = np.zeros(len(u)), np.full(len(u), 1 - 1e-9)
    for _ in range(60):
        mid = (lo + hi) / 2
        below = numerator(mid) < 0
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    parallel = ((1 - 10 ** rng.uniform(-6, -1, len(u))) * lo)[:, None] * u
    axis, m, angle = rng.integers(0, 3, k), 10 ** rng.uniform(-8, -2, k), rng.uniform(0, 2 * np.pi, k)
    serial = np.empty((k, 3))
    rows = np.arange(k)
    serial[rows, axis] = rng.uniform(-0.9, 0.9, k) * np.sqrt(m)
    serial[rows, (axis + 1) % 3], serial[rows, (axis + 2) % 3] = np.sqrt(1 - m) * np.cos(angle), np.sqrt(1 - m) * np.sin(angle)
    rho = np.stack(gk.inverse_kinematics(*serial.T, 1.0, 1, 1, 1), axis=-1)
    serial = serial[gj.parallel_singularity_numerator(*serial.T, *rho.T) < 0]
    return parallel, serial


def factors_by_svd(p: np.ndarray, rho: np.ndarray) -> np.ndarray:
    """Ascending transmission factors: reciprocals of the singular values of the generated J^-1."""
    return 1 / np.linalg.svd(gj.inverse_jacobian(*p.T, *rho.T), compute_uv=False)


def exact_factors(p: np.ndarray, rho: np.ndarray) -> np.ndarray:
    """The singular values of J^-1 (eq. 5) of the given doubles, inverted and ascending, at 40 digits."""
    out = np.empty_like(p)
    with mpmath.workdps(40):
        for k, (a, b) in enumerate(zip(p, rho)):
            q, r = [mpmath.mpf(float(x)) for x in a], [mpmath.mpf(float(x)) for x in b]
            R = mpmath.matrix([[(q[j] - (r[i] if i == j else 0)) / (q[i] - r[i]) for j in range(3)] for i in range(3)])
            out[k] = sorted(float(1 / mpmath.sqrt(e)) for e in mpmath.eigsy(R * R.T, eigvals_only=True))
    return out


def fast_flags(compiler: str | None) -> str:
    """FAST_FLAGS, with WIDE_VECTORS where `compiler` builds a program with them."""
    if compiler is None:
        return FAST_FLAGS
    with tempfile.TemporaryDirectory() as tmp:
        source = Path(tmp) / "probe.c"
        source.write_text("int main(void) { return 0; }\n", encoding="utf-8")
        probe = subprocess.run([compiler, *shlex.split(FAST_FLAGS), WIDE_VECTORS, str(source), "-o", str(Path(tmp) / "probe")], capture_output=True)
    return f"{FAST_FLAGS} {WIDE_VECTORS}" if probe.returncode == 0 and not probe.stderr else FAST_FLAGS


class CKernel:
    """The C target's batched kernel, compiled into a shared library with `flags`."""

    def __init__(self, compiler: str, flags: str, folder: Path) -> None:
        self.flags = flags
        library = folder / f"liborthoglide{abs(hash(flags))}.so"
        subprocess.run([compiler, *shlex.split(flags), "-shared", "-fPIC", str(C_SOURCE), "-o", str(library), "-lm"], check=True)
        self.batch = ctypes.CDLL(str(library)).orthoglide_transmission_factors_batch
        self.batch.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
        self.batch.restype = ctypes.c_int

    def __call__(self, p: np.ndarray, rho: np.ndarray) -> np.ndarray:
        p, rho = np.ascontiguousarray(p), np.ascontiguousarray(rho)
        out = np.empty_like(p)
        self.batch(p.ctypes.data, rho.ctypes.data, len(p), out.ctypes.data)
        return out


def timed(fn, *args: np.ndarray, repeat: int = 3) -> tuple[float, np.ndarray]:
    """(best CPU time of `repeat` runs, the result): CPU time, so that other processes on the machine weigh less."""
    best, out = np.inf, None
    for _ in range(repeat):
        start = time.process_time()
        out = fn(*args)
        best = min(best, time.process_time() - start)
    return best, out


def peak_bytes(fn, *args) -> int:
    """Peak allocation of fn(*args) beyond its result, from tracemalloc."""
    tracemalloc.start()
    result = fn(*args)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return int(peak - np.asarray(result).nbytes)


def relative_difference(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b) / b))


def attribute(p: np.ndarray, rho: np.ndarray, methods: dict[str, np.ndarray], k: int, worst: int = 20) -> dict[str, object]:
    """Who is wrong where the kernel and svd differ most: at the `worst` points of largest relative difference
    (of min(k, 20)), the error of each method against the exact factors in u = 2^-53 (min, mid, max), and the
    condition number lambda_max/lambda_min there (svd loses about u times it on lambda_max)."""
    ours, reference = methods["kernel"], methods["svd"]
    points = np.argsort((np.abs(ours - reference) / reference).max(axis=1))[-min(k, worst):]
    exact = exact_factors(p[points], rho[points])
    errors = {m: [float(e) for e in (np.abs(v[points] - exact) / exact / U).max(axis=0)] for m, v in methods.items()}
    return {"points": int(len(points)), "error_in_u": errors, "largest_condition_number": float((exact[:, 2] / exact[:, 0]).max())}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=int, default=10**6, help="number of points (default 10^6)")
    parser.add_argument("--reference", type=int, default=1000, help="points compared with the 50-digit singular values, per set (default 1000)")
    compiler = shutil.which("cc")
    default_flags = fast_flags(compiler)
    parser.add_argument("--cflags", default=default_flags, help=f"flags of the C kernel's build (default: {default_flags})")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs of each method, the best kept (default 3)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.points < 1 or args.reference < 0 or args.repeat < 1:
        parser.error("--points and --repeat must be positive, --reference non-negative")
    p = points_of_w0(args.points)
    rho = np.stack(gk.inverse_kinematics(*p.T, 1.0, 1, 1, 1), axis=-1)
    kernel_time, ours = timed(workspace.factors_at, p, rho, repeat=args.repeat)
    svd_time, reference = timed(factors_by_svd, p, rho, repeat=args.repeat)
    result: dict[str, object] = {
        "points": args.points,
        "kernel_points_per_s": args.points / kernel_time,
        "svd_points_per_s": args.points / svd_time,
        "ratio": svd_time / kernel_time,
        "max_relative_difference": relative_difference(ours, reference),
    }
    if args.reference:
        result["largest_difference_against_svd"] = attribute(p, rho, {"kernel": ours, "svd": reference}, args.reference)
    kernels: dict[str, CKernel] = {}
    with tempfile.TemporaryDirectory() as tmp:
        if compiler is not None:
            kernels = {"c": CKernel(compiler, args.cflags, Path(tmp)), "c_o2": CKernel(compiler, TEST_FLAGS, Path(tmp))}
        for key, kernel in kernels.items():
            c_time, c_out = timed(kernel, p, rho, repeat=args.repeat)
            result[f"{key}_points_per_s"] = args.points / c_time
            result[f"{key}_ratio"] = svd_time / c_time
            result[f"{key}_max_relative_difference"] = relative_difference(c_out, reference)
        result["c_flags"] = args.cflags if compiler else None
        result["c_o2_flags"] = TEST_FLAGS if compiler else None
        if compiler is None:
            result.update(c_points_per_s=None, c_ratio=None, c_max_relative_difference=None, c_note="no C compiler (cc) on PATH")
        if args.reference:
            parallel, serial = near_singularities(args.reference)
            accuracy: dict[str, dict[str, list[float]]] = {}
            for name, points in (("uniform", p[: args.reference]), ("near parallel", parallel), ("near serial", serial)):
                joints = np.stack(gk.inverse_kinematics(*points.T, 1.0, 1, 1, 1), axis=-1)
                exact = exact_factors(points, joints)
                methods = {"kernel": workspace.factors_at(points, joints), "svd": factors_by_svd(points, joints)}
                methods.update({key: kernel(points, joints) for key, kernel in kernels.items()})
                accuracy[name] = {m: [float(e) for e in (np.abs(v - exact) / exact / U).max(axis=0)] for m, v in methods.items()}
            result["error_in_u_against_exact"] = accuracy  # per factor (lambda_min, lambda_mid, lambda_max), u = 2^-53
    result["peak_bytes_beyond_result"] = {
        "inverse_kinematics": peak_bytes(kinematics.inverse_kinematics, p),
        "jacobian": peak_bytes(jacobian.jacobian, p),
        "transmission_factors": peak_bytes(workspace.transmission_factors, p),
    }
    result["input_bytes"] = int(p.nbytes)
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        print(f"{args.points} points of W0 (CPU time, best of {args.repeat})")
        print(f"kernel (numpy, closed form): {result['kernel_points_per_s']:.3e} points/s, {result['ratio']:.1f}x svd, "
              f"largest relative difference {result['max_relative_difference']:.1e}")
        print(f"numpy.linalg.svd (batched):  {result['svd_points_per_s']:.3e} points/s")
        for key in kernels:
            print(f"C kernel ({result[key + '_flags']}): {result[key + '_points_per_s']:.3e} points/s, {result[key + '_ratio']:.1f}x svd, "
                  f"largest relative difference {result[key + '_max_relative_difference']:.1e}")
        if not kernels:
            print("C kernel: no C compiler (cc) on PATH")
        if "largest_difference_against_svd" in result:
            worst = result["largest_difference_against_svd"]
            print(f"where the kernel and svd differ most ({worst['points']} points, condition number up to "  # type: ignore[index]
                  f"{worst['largest_condition_number']:.3g}), error against the exact factors in u (min, mid, max): "  # type: ignore[index]
                  + "; ".join(f"{m} {', '.join(f'{e:.3g}' for e in errors)}" for m, errors in worst["error_in_u"].items()))  # type: ignore[index]
        for name, methods in result.get("error_in_u_against_exact", {}).items():  # type: ignore[union-attr]
            print(f"largest error against the exact factors, {name}, in u = 2^-53 (min, mid, max): "
                  + "; ".join(f"{m} {', '.join(f'{e:.3g}' for e in errors)}" for m, errors in methods.items()))
        print("peak memory beyond the result (input " + f"{p.nbytes / 1e6:.0f} MB): "
              + ", ".join(f"{k} {v / 1e6:.1f} MB" for k, v in result["peak_bytes_beyond_result"].items()))  # type: ignore[union-attr]
    return 0


if __name__ == "__main__":
    sys.exit(main())
