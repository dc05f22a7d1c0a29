"""Start-up cost: import time of orthoglide_sym and wall time of the README's commands, as whole processes,
against `python -c "import numpy"` in the same run (median of several runs each; the ratios are the figures).

    python benchmarks/startup.py [--runs N] [--json]

Each case is timed twice: wall time, and the CPU time of the process (user + system, from the kernel's
account of children), which a machine shared with other work disturbs less; the two ratios agree on an
idle machine. The processes run with Python's bytecode cache, as an installed package has it: without
PYTHONDONTWRITEBYTECODE, after one untimed run of each case that fills the cache (__pycache__/, ignored
by git); with the variable set every run would compile the package's sources anew.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import time

COMMAND = [sys.executable, "-m", "orthoglide_sym"]
CASES = {
    "import_numpy": [sys.executable, "-c", "import numpy"],
    "import_orthoglide_sym": [sys.executable, "-c", "import orthoglide_sym.cli"],
    "design_prototype": [*COMMAND, "design", "--cube", "200", "--mu", "0.5"],
    "design_sweep_3": [*COMMAND, "design", "--cube", "200", "--mu", "0.3", "0.4", "0.5", "--json"],
    "indices": [*COMMAND, "indices", "--rho-min", "0.4472", "--rho-max", "1.1785"],
    "ik": [*COMMAND, "ik", "-1e-5", "0", "0"],
}


ENV = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def timed(argv: list[str], runs: int) -> tuple[float, float]:
    """(median wall time, median CPU time) of the process, in seconds, after one untimed run."""
    subprocess.run(argv, check=True, capture_output=True, env=ENV)
    walls, cpus = [], []
    for _ in range(runs):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        start = time.perf_counter()
        subprocess.run(argv, check=True, capture_output=True, env=ENV)
        walls.append(time.perf_counter() - start)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpus.append(after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime)
    return statistics.median(walls), statistics.median(cpus)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=7)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    seconds = {name: timed(argv, args.runs) for name, argv in CASES.items()}
    wall, cpu = seconds["import_numpy"]
    result: dict[str, float] = {}
    for name, (w, c) in seconds.items():
        result |= {f"{name}_s": round(w, 4), f"{name}_cpu_s": round(c, 4)}
        if name != "import_numpy":
            result |= {f"{name}_over_numpy": round(w / wall, 2), f"{name}_cpu_over_numpy": round(c / cpu, 2)}
    print(json.dumps(result, indent=2) if args.json else "\n".join(f"{k:40s} {v}" for k, v in result.items()))


if __name__ == "__main__":
    main()
