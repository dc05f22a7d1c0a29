"""The verdict and the method of every claim of the record, pinned.

The derivations compute every verdict (never typed in there); this table is the reviewed expectation of their
outcome. A change to a printed form (derivations/printed.py), a derivation, a certificate or the rules of
`derivations.claims` that gives a claim another verdict, or checks it another way, fails here until the table is
edited with it, in the same commit: a changed verdict is a deliberate, reviewed edit. A claim added to or removed
from the record fails here too.
"""

from derivations.claims import METHODS, VERDICTS
from orthoglide_sym import claims

# id: (verdict, method), in the order of the record
PINNED = {
    # Section 2.1
    "eq1":                         ("confirmed", "symbolic"),
    "eq2":                         ("confirmed", "symbolic"),
    # Section 2.2
    "eq3":                         ("confirmed", "symbolic"),
    "eq3-branch":                  ("confirmed", "symbolic"),
    # Section 2.3
    "eq4":                         ("confirmed", "symbolic"),
    "eq4-quadratic":               ("confirmed", "symbolic"),
    "eq4-roots":                   ("confirmed", "symbolic"),
    "eq4-index-m":                 ("confirmed", "symbolic"),
    "eq4-region":                  ("confirmed", "symbolic"),
    "eq3-checked":                 ("confirmed", "symbolic"),
    "eq4-checked":                 ("confirmed", "symbolic"),
    # Section 3.1
    "eq5":                         ("confirmed", "symbolic"),
    "eq6":                         ("confirmed", "symbolic"),
    "eq6-singularities":           ("confirmed", "symbolic"),
    "sec3.1-bar-singularity":      ("domain-restricted", "symbolic"),
    # Section 3.2
    "eq7":                         ("confirmed", "symbolic"),
    "eq7-parametrisation":         ("confirmed", "symbolic"),
    "eq7-interval":                ("confirmed", "symbolic"),
    "eq7-monotone":                ("confirmed", "symbolic"),
    "eq7-inverse":                 ("confirmed", "symbolic"),
    "table1":                      ("erratum", "symbolic"),
    "eq5-checked":                 ("confirmed", "symbolic"),
    # Section 4.1
    "eq8":                         ("confirmed", "symbolic"),
    "eq9":                         ("domain-restricted", "symbolic"),
    "eq10":                        ("confirmed", "symbolic"),
    "eq10-roots":                  ("erratum", "numeric"),
    "eq10-range":                  ("confirmed", "symbolic"),
    # Section 4.2
    "eq11":                        ("confirmed", "symbolic"),
    "eq12":                        ("confirmed", "symbolic"),
    "eq12-charpoly":               ("confirmed", "symbolic"),
    "eq12-eigenvalues":            ("confirmed", "symbolic"),
    "eq13":                        ("confirmed", "symbolic"),
    "eq13-inverses":               ("confirmed", "symbolic"),
    "eq13-range":                  ("confirmed", "symbolic"),
    # Section 4.3
    "eq14":                        ("confirmed", "numeric"),
    "eq15":                        ("confirmed", "symbolic"),
    "eq16":                        ("erratum", "numeric"),
    "eq16-range":                  ("confirmed", "symbolic"),
    # Section 5.1
    "eq17":                        ("confirmed", "symbolic"),
    "eq19":                        ("confirmed", "symbolic"),
    "eq18":                        ("confirmed", "symbolic"),
    "eq20":                        ("confirmed", "symbolic"),
    "eq20-ranges":                 ("erratum", "symbolic"),
    "eq21":                        ("erratum", "symbolic"),
    "eq22-charpoly":               ("confirmed", "symbolic"),
    "eq22":                        ("confirmed", "symbolic"),
    "eq23":                        ("confirmed", "symbolic"),
    "eq23-coordinate":             ("confirmed", "symbolic"),
    "eq24":                        ("confirmed", "symbolic"),
    "eq24-ranges":                 ("erratum", "symbolic"),
    "eq25":                        ("erratum", "symbolic"),
    "eq26-charpoly":               ("confirmed", "symbolic"),
    "eq26":                        ("confirmed", "symbolic"),
    # Section 5.2
    "eq27":                        ("erratum", "numeric"),
    "eq27-constants":              ("confirmed", "numeric"),
    "eq28a":                       ("confirmed", "symbolic"),
    "eq28b":                       ("confirmed", "symbolic"),
    "eq30a":                       ("confirmed", "symbolic"),
    "eq30b":                       ("confirmed", "symbolic"),
    "eq29":                        ("confirmed", "numeric"),
    "sec5.2-singular-free":        ("confirmed", "symbolic"),
    "eq31-chi_Q":                  ("erratum", "symbolic"),
    "eq31-chi_R":                  ("erratum", "symbolic"),
    "eq31":                        ("confirmed", "symbolic"),
    "eq33":                        ("confirmed", "symbolic"),
    "eq31-condition":              ("erratum", "numeric"),
    "eq32":                        ("domain-restricted", "numeric"),
    "eq34":                        ("confirmed", "symbolic"),
    "eq35":                        ("definition", "definition"),
    "eq36a":                       ("confirmed", "numeric"),
    "eq36b":                       ("confirmed", "numeric"),
    "mu-star":                     ("confirmed", "symbolic"),
    # Section 5.3
    "eq37":                        ("definition", "definition"),
    "eq38":                        ("confirmed", "symbolic"),
    "eq39":                        ("confirmed", "symbolic"),
    "sec5.3-threshold":            ("confirmed", "symbolic"),
    "sec5.3-strategy2-0.54":       ("confirmed", "numeric"),
    "prop1":                       ("confirmed", "certified"),
    "prop2":                       ("confirmed", "certified"),
    "corollary":                   ("confirmed", "certified"),
    "table3":                      ("confirmed", "numeric"),
    # Section 6
    "sec6-J-Space0":               ("confirmed", "numeric"),
    "sec6-C-Space0":               ("confirmed", "numeric"),
    "sec6-J-Space1":               ("confirmed", "numeric"),
    "sec6-C-Space2":               ("confirmed", "numeric"),
    "sec6-J-Space3":               ("confirmed", "numeric"),
    "sec6-C-Space3":               ("confirmed", "numeric"),
    "sec6-software-limit":         ("confirmed", "numeric"),
    "sec6-scaling":                ("erratum", "symbolic"),
    "table4":                      ("confirmed", "numeric"),
    "sec6-prototype":              ("confirmed", "symbolic"),
    "sec6-12-percent":             ("confirmed", "symbolic"),
    "sec6-range-shrinks":          ("confirmed", "numeric"),
    "sec6-pareto":                 ("domain-restricted", "numeric"),
    # Section 5.3
    "certificate-congruence":      ("confirmed", "symbolic"),
    "certificate-symmetry":        ("confirmed", "symbolic"),
    "certificate-scaling":         ("confirmed", "symbolic"),
    "certificate-largest-cube":    ("confirmed", "symbolic"),
    # Section 4.3
    "sec4.3-transmission-factors": ("confirmed", "symbolic"),
    "sec4.3-kernel":               ("confirmed", "numeric"),
    # Section 3.1
    "fig3-volume":                 ("not-reproduced", "numeric"),
    # Section 4.3
    "table2":                      ("not-reproduced", "numeric"),
    # Section 6
    "sec6-encoder-offset":         ("not-reproduced", "numeric"),
    # Section 5.2
    "constants-certified":         ("confirmed", "certified"),
    # Section 6
    "sec6-singularity-certified":  ("confirmed", "certified"),
    # Section 5.2
    "eq27-switches-certified":     ("erratum", "certified"),
    "eq27-shortfall-certified":    ("erratum", "certified"),
    "eq27-values-certified":       ("erratum", "certified"),
    "eq27-condition-certified":    ("erratum", "certified"),
    "eq29-condition-certified":    ("confirmed", "certified"),
    "eq31-condition-certified":    ("erratum", "certified"),
    "eq33-condition-certified":    ("erratum", "certified"),
    "eq32-range-certified":        ("erratum", "certified"),
    "eq36-certified":              ("confirmed", "certified"),
    # Section 5.3
    "sec5.3-strategy2-certified":  ("confirmed", "certified"),
}


def test_every_claim_of_the_record_is_pinned_and_nothing_else():
    record = [c["id"] for c in claims.claims()]
    assert sorted(set(record) - PINNED.keys()) == [], "claims of the record missing from PINNED"
    assert sorted(PINNED.keys() - set(record)) == [], "PINNED claims no longer in the record"


def test_every_claim_has_its_pinned_verdict_and_method():
    changed = {c["id"]: f"{PINNED[c['id']]} -> {(c['verdict'], c['method'])}" for c in claims.claims()
               if c["id"] in PINNED and (c["verdict"], c["method"]) != PINNED[c["id"]]}
    assert changed == {}


def test_the_pinned_verdicts_and_methods_are_the_records_own():
    """No typo in the table: each pinned verdict and method is one the record knows."""
    assert {v for v, _ in PINNED.values()} <= set(VERDICTS)
    assert {m for _, m in PINNED.values()} <= set(METHODS)
