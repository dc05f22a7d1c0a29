"""How often the error bars of `workspace.volume` cover the independent references (not a test).

Run from the repository root: .venv/bin/python benchmarks/volume_coverage.py [SAMPLES [SEEDS]]

For every region of tests/volume_references.json (the rays reading, and the set reading where an upper
bound makes the two differ), SEEDS runs at SAMPLES directions: the share of stated 95% bars that hold
the reference, the median |error| / bar, and the median bar. Nominal coverage: 0.95.
"""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from orthoglide_sym import workspace  # noqa: E402
from tests import volume_reference  # noqa: E402

samples = int(sys.argv[1]) if len(sys.argv) > 1 else 1024
seeds = range(int(sys.argv[2]) if len(sys.argv) > 2 else 20)
references = volume_reference.load()
cases = [(name, "rays") for name in volume_reference.REGIONS] + [(name, "set") for name in ("table2-3", "table2-6", "mu-max-1.3")]
held = total = 0
for name, method in cases:
    reference = references["w0" if name == "w0" else f"{name}-{method}"]["fraction"]
    runs = [workspace.volume(*volume_reference.REGIONS[name], method, samples, seed=seed) for seed in seeds]
    ratio = np.array([abs(r.fraction - reference) / r.error for r in runs])
    held += int(np.sum(ratio <= 1))
    total += len(runs)
    print(f"{name:12} {method:4}  covered {np.mean(ratio <= 1):.2f}  median |error|/bar {np.median(ratio):.2f}  "
          f"median bar {np.median([r.error for r in runs]):.1e}")
print(f"all: {held} of {total} bars hold the reference ({held / total:.3f}); {samples} directions, {len(seeds)} seeds")
