"""Design speed in-process: one prototype design (the three strategies, 200 mm cube, mu = 0.5), a sweep of 50
values of mu, and the global indices of one joint box, against `python -c "import numpy"` as a process in the
same run (a yardstick of the machine's speed; the ratios are comparable across machines).

    python benchmarks/design.py [--runs N] [--json]

Prints, for each case, the median wall and CPU (process) time in seconds and their ratio to the yardstick.
Each case runs once before it is timed (the first call pays numpy's one-time set-up).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from collections.abc import Callable

import numpy as np

from orthoglide_sym import design, indices

MUS = list(np.linspace(0.3, 0.9, 50))
CASES: dict[str, Callable[[], object]] = {
    "design_prototype": lambda: design.design(200.0, mu=0.5),
    "sweep_50_mu": lambda: design.sweep(200.0, mu=MUS),
    "global_indices": lambda: indices.global_indices(0.4472, 1.1785),
}


def timed(work: Callable[[], object], runs: int) -> tuple[float, float]:
    work()
    walls, cpus = [], []
    for _ in range(runs):
        wall, cpu = time.perf_counter(), time.process_time()
        work()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return statistics.median(walls), statistics.median(cpus)


def yardstick(runs: int) -> float:
    """Median wall time of `python -c "import numpy"` (with the bytecode cache, as in benchmarks/startup.py)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    walls = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import numpy"], check=True, env=env)
        walls.append(time.perf_counter() - start)
    return statistics.median(walls)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    base = yardstick(min(args.runs, 9))
    result: dict[str, float] = {"import_numpy_process_s": round(base, 4)}
    for name, work in CASES.items():
        wall, cpu = timed(work, args.runs if name != "sweep_50_mu" else max(3, args.runs // 5))
        result |= {f"{name}_s": round(wall, 4), f"{name}_cpu_s": round(cpu, 4), f"{name}_over_numpy": round(wall / base, 3)}
    print(json.dumps(result, indent=2) if args.json else "\n".join(f"{k:32s} {v}" for k, v in result.items()))


if __name__ == "__main__":
    main()
