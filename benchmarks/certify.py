"""Time to certify Proposition 1 over mu in [0.3, 0.95] and the number of boxes (not a test).

Run: .venv/bin/python benchmarks/certify.py [DEPTH]
"""

import sys
import time

from orthoglide_sym import certify

depth = int(sys.argv[1]) if len(sys.argv) > 1 else certify.MAX_DEPTH
start = time.perf_counter()
report = certify.certify_transmission("prop1", max_depth=depth)
print(f"{time.perf_counter() - start:.1f} s, {report.processed} boxes")
print(report.summary())
