"""Time to certify Propositions 1-2 and the Corollary, and to re-check the certificate without searching (not a test).

For each proposition: the mu range, the boxes the branch and bound processed, its leaves by the test that closed
them, undecided and refuted boxes, and the seconds; then the seconds of `check_record` on the certificate just made.
Single-threaded; run it on an idle machine (`uptime`).

Run: .venv/bin/python benchmarks/certify.py [MU_MIN MU_MAX]     (default: the certified domain)
"""

import sys
import time
from fractions import Fraction

from orthoglide_sym import certify
from orthoglide_sym.certify import largest_cube, transmission

mu_range = (Fraction(sys.argv[1]), Fraction(sys.argv[2])) if len(sys.argv) == 3 else certify.DOMAIN
record = {}
total = 0.0
for kind in ("prop1", "corollary", "prop2"):
    if kind == "prop2":
        search = certify.certify_largest_cube(mu_range)
        record[kind] = largest_cube.record(mu_range, largest_cube.MAX_DEPTH, search)
    else:
        search = certify.certify_transmission(kind, mu_range)
        record[kind] = transmission.record(kind, mu_range, transmission.MAX_DEPTH, search)
    total += search.seconds
    tests = ", ".join(f"{k} {v}" for k, v in search.tally().items())
    print(
        f"{kind:9s} mu in [{mu_range[0]}, {mu_range[1]}]: {search.processed:6d} boxes, {len(search.leaves):5d} leaves ({tests}), "
        f"{len(search.undecided)} undecided, {len(search.refuted)} refuted, {search.seconds:6.1f} s"
    )
print(f"certification: {total:.1f} s")
start = time.perf_counter()
checked = certify.check_record(record)
print(f"check without searching: {time.perf_counter() - start:.1f} s, " + ("all hold" if all(c.failure is None for c in checked) else "FAILS"))
