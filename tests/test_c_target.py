"""The C target (generated/c/) against the numpy target and the Python API, compiled with the system compiler.

One compilation per session (`cc -std=c99 -Wall -Wextra -Werror -O2`, as a shared library loaded by
ctypes). On 10^5 poses, drawn to include every status and the neighbourhood of each singular
surface, every C function must return the status of the generated numpy program and its values to
1e-12 relative times max(1, 16 eps cond / 1e-12), cond the condition number of the result at the pose
(1/sqrt of the smallest radicand of eq. (3) for rho and J^-1, cond(J^-1) for J and the factors): the
two targets print the same expressions in the same order, and in practice agree to the last bit.
A sample of each status must raise the API's exception of that status. Without a C compiler the
tests are skipped, saying so.
"""

from __future__ import annotations

import ctypes
import math
import shutil
import subprocess
from pathlib import Path

import mpmath
import numpy as np
import pytest
from orthoglide_sym.generated import checks as gc
from orthoglide_sym.generated import jacobian as gj
from orthoglide_sym.generated import kinematics as gk
from orthoglide_sym.generated import transmission as gt

from orthoglide_sym import chunks, jacobian, kinematics, workspace
from orthoglide_sym.errors import OrthoglideError

from .strategies import PELL

C_DIR = Path(__file__).resolve().parent.parent / "generated" / "c"
FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-O2"]
EPS = float(np.finfo(float).eps)
N = 100_000
COMPILER = shutil.which("cc")
pytestmark = pytest.mark.skipif(COMPILER is None, reason="no C compiler (cc) on PATH: the C target is not compiled nor compared")

V, D = ctypes.c_void_p, ctypes.c_double
SIGNATURES = {
    "orthoglide_inverse_kinematics": [V, D, V],
    "orthoglide_direct_kinematics": [V, D, V],
    "orthoglide_inverse_jacobian": [V, V, V],
    "orthoglide_jacobian": [V, V, V],
    "orthoglide_transmission_factors": [V, V, V],
    "orthoglide_transmission_factors_batch": [V, V, ctypes.c_size_t, V],
}


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    """generated/c/orthoglide.c compiled warning-free into a shared library, loaded by ctypes."""
    out = tmp_path_factory.mktemp("c") / "liborthoglide.so"
    run = subprocess.run([COMPILER, *FLAGS, "-shared", "-fPIC", str(C_DIR / "orthoglide.c"), "-o", str(out), "-lm"], capture_output=True, text=True)
    assert run.returncode == 0 and not run.stderr, run.stderr
    library = ctypes.CDLL(str(out))
    for name, argtypes in SIGNATURES.items():
        getattr(library, name).argtypes = argtypes
        getattr(library, name).restype = ctypes.c_int
    library.orthoglide_status_message.argtypes = [ctypes.c_int]
    library.orthoglide_status_message.restype = ctypes.c_char_p
    return library


def each(function, a, scalars, width):
    """(outputs (n, width), statuses (n,)) of a single-point C function over the rows of `a` (n, 3), one call a row."""
    a = np.ascontiguousarray(a, dtype=float)
    out, status = np.zeros((len(a), width)), np.zeros(len(a), dtype=np.int64)
    base, target = a.ctypes.data, out.ctypes.data
    for i in range(len(a)):
        status[i] = function(base + 24 * i, scalars[i], target + 8 * width * i)
    return out, status


def each_pose(function, p, rho, width):
    p, rho = np.ascontiguousarray(p, dtype=float), np.ascontiguousarray(rho, dtype=float)
    out, status = np.zeros((len(p), width)), np.zeros(len(p), dtype=np.int64)
    a, b, target = p.ctypes.data, rho.ctypes.data, out.ctypes.data
    for i in range(len(p)):
        status[i] = function(a + 24 * i, b + 24 * i, target + 8 * width * i)
    return out, status


def numpy_program(program, *columns):
    *values, status = program(*(np.ascontiguousarray(c, dtype=float) for c in columns))
    return np.stack([np.broadcast_to(v, status.shape) for v in values], axis=-1), status


# --- the poses ----------------------------------------------------------------------------------


def sample_points(rng, n):
    """(p, L): n tool points, a fifth each uniform in the cube [-1.05, 1.05]^3 L (every status of eq. 3), next to
    the cylinders C_L (a relative distance 1e-14 to 1e-2, either side), next to the flat parallel singularity,
    on the Q-axis next to P1 and P2, and extreme or not finite (rescaled, or invalid)."""
    k = n // 5
    L = 10.0 ** rng.uniform(-3, 3, n)
    u = rng.uniform(-1.05, 1.05, (k, 3))
    axis = rng.integers(0, 3, k)
    angle = rng.uniform(0, 2 * np.pi, k)
    cyl = np.empty((k, 3))
    rows = np.arange(k)
    cyl[rows, (axis + 1) % 3], cyl[rows, (axis + 2) % 3] = np.cos(angle), np.sin(angle)
    cyl[rows, axis] = rng.uniform(-1, 1, k) * np.minimum(np.abs(np.cos(angle)), np.abs(np.sin(angle)))
    cyl *= (1 + rng.choice((-1, 1), k) * 10.0 ** rng.uniform(-14, -2, k))[:, None]
    flat = near_flat_singularity(rng, k)
    chi = np.where(rng.random(k) < 0.5, -0.5, 1.0) + rng.choice((-1, 1), k) * 10.0 ** rng.uniform(-12, -2, k)
    q = np.stack([gj.qaxis_p_from_chi(chi, 1.0)] * 3, axis=-1)
    extreme = rng.uniform(-0.5, 0.5, (n - 4 * k, 3))
    kind = rng.integers(0, 4, len(extreme))
    extreme[kind == 0, rng.integers(0, 3)] = np.nan
    extreme[kind == 1, 0] = np.inf
    p = np.concatenate([u, cyl, flat, q, extreme])
    L[4 * k :][kind == 2] *= 1e200  # beyond SCALE_RANGE: rescaled by a power of two in the (p, rho) programs
    L[4 * k :][kind == 3] *= 1e-200
    return p * L[:, None], L


def near_flat_singularity(rng, k):
    """k points at relative distance 1e-14 to 1e-2 (either side) of det J^-1 = 0, on rays from p0 into the first octant."""
    u = rng.uniform(0.05, 1.0, (k, 3))
    u /= np.linalg.norm(u, axis=1)[:, None]

    def numerator(r):
        x = r[:, None] * u
        return gj.parallel_singularity_numerator(*x.T, *gk.inverse_kinematics(*x.T, 1.0, 1, 1, 1))

    lo, hi = np.zeros(k), np.full(k, 1 - 1e-9)
    with np.errstate(invalid="ignore"):
        for _ in range(60):
            mid = (lo + hi) / 2
            below = numerator(mid) < 0
            lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    return (lo * (1 + rng.choice((-1, 1), k) * 10.0 ** rng.uniform(-14, -2, k)))[:, None] * u


@pytest.fixture(scope="module")
def points():
    return sample_points(np.random.default_rng(20040101), N)


def tolerance(cond):
    """1e-12 relative where the result is well conditioned, 16 eps cond beyond."""
    return np.maximum(1e-12, 16 * EPS * np.nan_to_num(cond, nan=np.inf, posinf=np.inf))


def assert_agree(c, py, cond, what):
    rel = np.abs(c - py) / np.maximum(np.abs(py), np.finfo(float).tiny)
    worst = rel / tolerance(cond)[:, None]
    assert np.all(worst <= 1), f"{what}: worst at {np.unravel_index(np.argmax(worst), worst.shape)}, relative {rel.max():.2e}"


def radicand_condition(p, L):
    with np.errstate(all="ignore"):
        unit = p / L[:, None]
        m = 1 - (np.sum(unit**2, axis=1)[:, None] - unit**2)
        return 1 / np.sqrt(np.min(m, axis=1))


# --- the tests ----------------------------------------------------------------------------------


def test_inverse_kinematics_agrees_with_numpy_and_names_every_status(lib, points):
    p, L = points
    c, status = each(lib.orthoglide_inverse_kinematics, p, L, 3)
    with np.errstate(all="ignore"):
        py, py_status = numpy_program(lambda *a: gk.checked_inverse_kinematics(*a, 1, 1, 1), *p.T, L)
    np.testing.assert_array_equal(status, py_status)
    assert set(np.unique(status)) == {0, gc.INVALID_INPUT, gc.OUTSIDE_WORKSPACE, gc.SERIAL_SINGULARITY}
    ok = status == 0
    assert_agree(c[ok], py[ok], radicand_condition(p[ok], L[ok]), "rho")


def test_direct_kinematics_agrees_with_numpy_near_the_border_of_r_l(lib, points):
    """At joint values of the sample's points, the same scaled by 1 +- 1e-14..1e-2 (both sides of the border
    of R_L), the exact Pell poses (on both sides of the refusal zone), and joint values outside (0, 2L]."""
    p, L = points
    rho, status = each(lib.orthoglide_inverse_kinematics, p, L, 3)
    rng = np.random.default_rng(7)
    good = status == 0
    rho, L = rho[good], L[good]
    rho[::2] *= 1 + rng.choice((-1, 1), len(rho[::2]))[:, None] * 10.0 ** rng.uniform(-14, -2, (len(rho[::2]), 1))
    rho[1::50, 0] = -rho[1::50, 0]
    rho[3::50, 1] = 3 * L[3::50]
    pell_rho = np.array([[k, k, k] for n, k in PELL], dtype=float)
    pell_L = np.array([n for n, k in PELL], dtype=float)
    rho, L = np.concatenate([rho, pell_rho]), np.concatenate([L, pell_L])
    c, status = each(lib.orthoglide_direct_kinematics, rho, L, 3)
    with np.errstate(all="ignore"):
        py, py_status = numpy_program(lambda *a: gk.checked_direct_kinematics(*a, -1), *rho.T, L)
    np.testing.assert_array_equal(status, py_status)
    assert set(np.unique(status)) == {0, gc.INVALID_INPUT, gc.OUTSIDE_WORKSPACE, gc.PARALLEL_SINGULARITY}
    assert set(status[-len(PELL) :]) == {0, gc.OUTSIDE_WORKSPACE, gc.PARALLEL_SINGULARITY}
    ok = status == 0
    assert_agree(c[ok], py[ok], np.ones(ok.sum()), "p")


@pytest.fixture(scope="module")
def poses(lib, points):
    """(p, rho, cond): the sample's poses where C's eq. (3) answers, cond = cond(J^-1) and the radicand condition."""
    p, L = points
    rho, status = each(lib.orthoglide_inverse_kinematics, p, L, 3)
    ok = status == 0
    p, rho = p[ok], rho[ok]
    with np.errstate(all="ignore"):
        sigma = np.linalg.svd(gj.inverse_jacobian(*p.T, *rho.T), compute_uv=False)
        return p, rho, sigma[:, 0] / sigma[:, 2], radicand_condition(p, L[ok])


@pytest.mark.parametrize(
    "name, program, width, condition",
    [
        ("inverse_jacobian", gj.checked_inverse_jacobian, 9, "radicand"),
        ("jacobian", gj.checked_jacobian, 9, "matrix"),
        ("transmission_factors", gt.checked_transmission_factors, 3, "matrix"),
    ],
)
def test_pose_functions_agree_with_numpy(lib, poses, name, program, width, condition):
    p, rho, cond, radicand = poses
    c, status = each_pose(getattr(lib, f"orthoglide_{name}"), p, rho, width)
    with np.errstate(all="ignore"):
        py, py_status = numpy_program(program, *p.T, *rho.T)
    np.testing.assert_array_equal(status, py_status)
    ok = status == 0
    assert ok.mean() > 0.8 and (name == "inverse_jacobian" or gc.PARALLEL_SINGULARITY in status)
    assert_agree(c[ok], py[ok], (cond if condition == "matrix" else radicand)[ok], name)


def test_batched_factors_are_the_single_point_factors(lib, poses):
    """The batched kernel (a vectorisable pass, then the marked points again): the same doubles as the single-point
    function, NaN where it fails, the status of the first point that fails; and poses with NaN, beyond SCALE_RANGE."""
    p, rho, _, _ = poses
    p, rho = p.copy(), rho.copy()
    p[5, 1] = np.nan
    p[9] *= 1e250
    rho[9] *= 1e250
    single, status = each_pose(lib.orthoglide_transmission_factors, p, rho, 3)
    batch = np.zeros_like(single)
    first = lib.orthoglide_transmission_factors_batch(p.ctypes.data, rho.ctypes.data, len(p), batch.ctypes.data)
    ok = status == 0
    np.testing.assert_array_equal(batch[ok], single[ok])
    assert np.all(np.isnan(batch[~ok])) and first == status[np.flatnonzero(status)[0]] and status[5] == gc.INVALID_INPUT and status[9] == 0


def test_statuses_are_the_python_exceptions(lib, points):
    """A sample of each status of each function: the API raises that status's exception (chunks.ERRORS), or returns
    the C values where the status is 0."""
    p, L = points
    rng = np.random.default_rng(3)
    rho_c, ik_status = each(lib.orthoglide_inverse_kinematics, p, L, 3)
    apis = (
        (kinematics.inverse_kinematics, None, 3),
        (jacobian.inverse_jacobian, lib.orthoglide_inverse_jacobian, 9),
        (jacobian.jacobian, lib.orthoglide_jacobian, 9),
        (workspace.transmission_factors, lib.orthoglide_transmission_factors, 3),
    )
    seen = set()
    for code in np.unique(ik_status):
        for i in rng.choice(np.flatnonzero(ik_status == code), 20):
            for api, c_function, width in apis:
                c_status, values = int(code), rho_c[i : i + 1]
                if c_function is not None and code == 0:  # the pose function at C's joint values
                    values, status = each_pose(c_function, p[i : i + 1], rho_c[i : i + 1], width)
                    c_status = int(status[0])
                expected = chunks.ERRORS.get(c_status)
                if expected is None:
                    np.testing.assert_allclose(np.ravel(api(p[i], L[i])), values[0], rtol=1e-12)
                else:
                    with pytest.raises(expected):
                        api(p[i], L[i])
                seen.add(c_status)
    assert {0, gc.OUTSIDE_WORKSPACE, gc.SERIAL_SINGULARITY, gc.PARALLEL_SINGULARITY} <= seen


def test_invalid_input_is_an_input_error_in_python(lib):
    for p, L in (([np.nan, 0, 0], 1.0), ([0, 0, 0], -1.0), ([0, 0, 0], 1e151)):
        out = np.zeros(3)
        assert lib.orthoglide_inverse_kinematics(np.array(p, dtype=float).ctypes.data, L, out.ctypes.data) == gc.INVALID_INPUT
        with pytest.raises(OrthoglideError):
            kinematics.inverse_kinematics(p, L)


def test_status_messages_name_each_code(lib):
    assert lib.orthoglide_status_message(0) == b"success"
    for status in (gc.INVALID_INPUT, gc.OUTSIDE_WORKSPACE, gc.SERIAL_SINGULARITY, gc.PARALLEL_SINGULARITY):
        assert lib.orthoglide_status_message(status) not in (b"success", b"unknown status")
    assert lib.orthoglide_status_message(99) == b"unknown status"


def test_example_controller_loop_compiles_and_matches_python(tmp_path):
    """generated/c/example.c: the joint values along its circle, as printed (17 digits), are Python's eq. (3)."""
    exe = tmp_path / "example"
    build = subprocess.run([COMPILER, *FLAGS, str(C_DIR / "example.c"), str(C_DIR / "orthoglide.c"), "-o", str(exe), "-lm"], capture_output=True, text=True)
    assert build.returncode == 0 and not build.stderr, build.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, check=True)
    rows = np.array([[float(x) for x in line.split()] for line in run.stdout.splitlines()])
    assert rows.shape == (1001, 4)
    t = np.arange(1001) / 1000
    p = np.stack([0.3 * np.cos(2 * math.pi * t), 0.3 * np.sin(2 * math.pi * t), np.full_like(t, 0.1)], axis=-1)
    np.testing.assert_allclose(rows[:, 0], t, atol=5e-4)
    np.testing.assert_allclose(rows[:, 1:], kinematics.inverse_kinematics(p, 1.0), rtol=1e-14)


def test_pell_poses_refuse_the_same_zone_in_c(lib):
    """The exact poses next to the border of R_L: C's status is Python's, |det J^-1| of the exact solution on either side."""
    for n, k in PELL:
        out = np.zeros(3)
        status = lib.orthoglide_direct_kinematics(np.full(3, float(k)).ctypes.data, float(n), out.ctypes.data)
        with mpmath.workdps(60):
            margin = 4 * (3 * mpmath.mpf(n) ** 2 - 2 * mpmath.mpf(k) ** 2)
        try:
            kinematics.direct_kinematics(np.full(3, float(k)), float(n))
            expected = 0
        except OrthoglideError as error:
            expected = next(code for code, e in chunks.ERRORS.items() if isinstance(error, e) and code != gc.SERIAL_SINGULARITY)
        assert status == expected and (status == gc.OUTSIDE_WORKSPACE) == (margin < 0)


STRICT = ["-Wpedantic", "-Wshadow", "-Wdouble-promotion", "-Wconversion", "-Wstrict-prototypes", "-Wmissing-prototypes", "-Wcast-qual"]


@pytest.mark.parametrize("source", ["orthoglide.c", "example.c"])
def test_the_c_target_compiles_under_stricter_warnings(tmp_path, source):
    """A controller's build may be stricter than ours: NAN is a float, so a conditional with a double needs (double)NAN."""
    run = subprocess.run([COMPILER, *FLAGS, *STRICT, "-c", str(C_DIR / source), "-o", str(tmp_path / "out.o")], capture_output=True, text=True)
    assert run.returncode == 0 and not run.stderr, run.stderr
