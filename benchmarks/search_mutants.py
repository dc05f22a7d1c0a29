"""How far each mutant of the extremes' search (orthoglide_sym/extremes.py, in benchmarks/mutants.py) moves the
extremes the runtime reports: the evidence behind the ones listed as equivalent, and the size of the error of the others.

    python benchmarks/search_mutants.py [BOXES [SEED]]      # default 3000 random boxes, seed 0 (about a minute a mutant)

Each mutant is compiled from its mutated source into a module of its own beside the original (nothing is written) and
both search the same boxes: random joint boxes in the regular region (half of them cut by a software limit
rho_x + rho_y + rho_z <= s), random Cartesian cubes inside W0, and the boxes along the switches (27)-(30) of the
global indices. Only the extremes the runtime uses are compared: both ends of the transmission factors, the smallest
manipulability, the largest condition number and the smallest assembly margin. Printed: the largest difference
(absolute for the smallest values, relative for the largest), where, and how many differences exceed 1e-9 (the
accuracy the tests hold the search to).
"""

from __future__ import annotations

import sys
import time
import types
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from orthoglide_sym.generated import global_indices as gi  # noqa: E402

from benchmarks.mutants import MUTANTS, Mutant  # noqa: E402
from benchmarks.mutation import applied  # noqa: E402
from orthoglide_sym import extremes  # noqa: E402

REPORTED = {"transmission": (0, 1), "manipulability": (0,), "condition": (1,), "assembly_margin": (0,)}
"""index: the picks (0 the minimum, 1 the maximum) the runtime reports or checks against a bound."""


def mutated(mutant: Mutant) -> types.ModuleType:
    module = types.ModuleType(f"orthoglide_sym._mutant_{mutant.id.replace('-', '_')}")
    module.__package__ = "orthoglide_sym"
    sys.modules[module.__name__] = module  # dataclasses look their module up
    exec(compile(applied(mutant), mutant.path, "exec"), module.__dict__)
    return module


def boxes(count: int, seed: int) -> list[tuple[tuple[float, float, str, float | None], str]]:
    rng = np.random.default_rng(seed)
    out: list[tuple[tuple[float, float, str, float | None], str]] = []
    joint = list(REPORTED)
    for _ in range(count):
        lo = rng.uniform(0.02, 1.2)
        hi = rng.uniform(lo + 1e-3, 1.2247)
        cut = float(rng.uniform(3 * lo, 3 * hi)) if rng.random() < 0.5 else None
        out.append(((lo, hi, "joint", cut), joint[rng.integers(len(joint))]))
    for _ in range(count // 2):
        lo = rng.uniform(-0.55, 0.2)
        out.append(((lo, rng.uniform(lo + 1e-3, 0.3), "cartesian", None), joint[rng.integers(3)]))
    switches = [(lo, hi) for lo in np.r_[np.linspace(0.1, 0.13, 301), np.linspace(0.235, 0.245, 301)] for hi in (1.0, 1.02, 1.08, 1.12, 1.15, 1.2, 1.22)]
    switches += [(lo + d, hi) for lo, hi in np.transpose(gi.qq_curve(np.linspace(0.01, 0.24, 60))) for d in (-1e-4, -1e-6, 0, 1e-6, 1e-4)]
    switches += [(lo, hi + d) for lo, hi in np.transpose(gi.rq_curve(np.linspace(-0.48, -0.02, 60))) for d in (-1e-4, -1e-6, 0, 1e-6, 1e-4)]
    out += [((float(lo), float(hi), "joint", None), "transmission") for lo, hi in switches if 0 < lo < hi < 1.2247]
    return out


def compare(module: types.ModuleType, queries: list[tuple[tuple[float, float, str, float | None], str]], reference: list) -> tuple[float, str, int]:
    found = module.search([(module.Box(*b), index) for b, index in queries])
    worst, where, over = 0.0, "", 0
    for (b, index), ours, theirs in zip(queries, reference, found):
        for pick in REPORTED[index]:
            a, m = ours[pick].value, theirs[pick].value
            if not np.isfinite(a) and not np.isfinite(m):
                continue
            d = abs(m - a) / (max(1.0, abs(a)) if pick == 1 else 1.0) if np.isfinite(a) and np.isfinite(m) else np.inf
            over += d > 1e-9
            if d > worst:
                worst, where = d, f"{index} {extremes.PICKS[pick]} over {b}: {a!r} -> {m!r}"
    return worst, where, over


def main(argv: list[str]) -> int:
    count = int(argv[0]) if argv else 3000
    seed = int(argv[1]) if len(argv) > 1 else 0
    queries = boxes(count, seed)
    reference = extremes.search([(extremes.Box(*b), index) for b, index in queries])
    print(f"{len(queries)} boxes (seed {seed})")
    for mutant in (m for m in MUTANTS if m.path == "orthoglide_sym/extremes.py"):
        start = time.perf_counter()
        worst, where, over = compare(mutated(mutant), queries, reference)
        kind = "equivalent" if mutant.equivalent else "counted"
        print(f"{mutant.id} ({kind}): largest difference {worst:.3g}, {over} above 1e-9, {time.perf_counter() - start:.0f} s" + (f"; {where}" if worst else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
