"""Start-up cost: import time of orthoglide_sym and wall time of the README's main command, against
`python -c "import numpy"` in the same run (median of several runs each; ratios are the figures).

    python benchmarks/startup.py [--runs N] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time

CASES = {
    "import_numpy": [sys.executable, "-c", "import numpy"],
    "import_orthoglide_sym": [sys.executable, "-c", "import orthoglide_sym.cli"],
    "design_prototype": [sys.executable, "-m", "orthoglide_sym", "design", "--cube", "200", "--mu", "0.5"],
}


def wall(argv: list[str], runs: int) -> float:
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run(argv, check=True, capture_output=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    seconds = {name: wall(argv, args.runs) for name, argv in CASES.items()}
    base = seconds["import_numpy"]
    result = {f"{k}_s": round(v, 4) for k, v in seconds.items()}
    result |= {f"{k}_over_numpy": round(v / base, 2) for k, v in seconds.items() if k != "import_numpy"}
    print(json.dumps(result, indent=2) if args.json else "\n".join(f"{k:32s} {v}" for k, v in result.items()))


if __name__ == "__main__":
    main()
