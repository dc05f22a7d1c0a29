"""Wall time of `orthoglide figures` and `orthoglide report` (defaults, --draft, --no-figures) as whole processes,
each into a fresh folder, against `python -c "import matplotlib.pyplot"` in the same run (median of several runs):
wall seconds, and the processes' CPU seconds (user + system), which other load on the machine disturbs less.

    python benchmarks/report.py [--runs N] [--json]
"""

from __future__ import annotations

import argparse
import json
import resource
import statistics
import subprocess
import sys
import tempfile
import time

COMMAND = [sys.executable, "-m", "orthoglide_sym"]
CASES = {
    "import_pyplot": [sys.executable, "-c", "import matplotlib.pyplot"],
    "figures": [*COMMAND, "figures", "--out", "{out}"],
    "figures_draft": [*COMMAND, "figures", "--draft", "--out", "{out}"],
    "report": [*COMMAND, "report", "--out", "{out}"],
    "report_draft": [*COMMAND, "report", "--draft", "--out", "{out}"],
    "report_no_figures": [*COMMAND, "report", "--no-figures", "--out", "{out}"],
}


def _cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(argv: list[str], runs: int) -> tuple[float, float]:
    """(median wall seconds, median CPU seconds) of the command."""
    walls, cpus = [], []
    for _ in range(runs):
        with tempfile.TemporaryDirectory() as out:
            start, cpu = time.perf_counter(), _cpu()
            subprocess.run([a.format(out=out) for a in argv], check=True, capture_output=True)
            walls.append(time.perf_counter() - start)
            cpus.append(_cpu() - cpu)
    return statistics.median(walls), statistics.median(cpus)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    seconds = {name: timed(argv, args.runs) for name, argv in CASES.items()}
    base = seconds["import_pyplot"][0]
    result = {f"{k}_s": round(wall, 2) for k, (wall, _) in seconds.items()}
    result |= {f"{k}_cpu_s": round(cpu, 2) for k, (_, cpu) in seconds.items()}
    result |= {f"{k}_over_pyplot": round(wall / base, 1) for k, (wall, _) in seconds.items() if k != "import_pyplot"}
    print(json.dumps(result, indent=2) if args.json else "\n".join(f"{k:32s} {v}" for k, v in result.items()))


if __name__ == "__main__":
    main()
