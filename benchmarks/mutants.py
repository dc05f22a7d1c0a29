"""The checked-in mutants of `python benchmarks/mutation.py`: realistic bugs, each mapped to the tests that must catch it.

A mutant replaces the text `old`, which occurs exactly once in the file `path`, by `new`. `tests` are pytest node ids
(files, functions, or parametrised cases), a fast, targeted selection: the harness runs them and nothing else.
`why` says what bug the mutant stands for. An equivalent mutant (no test can tell it from the original) carries
the reason in `equivalent` and is listed, not run.

Generated code: a mutant of a generated function is made where such a bug is made, in the derivation or in the
printer (derivations/codegen/), then `regenerate` runs `python -m derivations` in the scratch copy, so that
generated/ and its claim record follow and `--check` passes, as they would after a careless regeneration. A few
mutants edit a generated file in the scratch copy instead: each stands for a defect of the generated code
alone (what a stale file or a bug of the printer would leave) without paying the half minute of regeneration,
and their tests are the runtime's, never `--check`, which would catch them by construction.

The areas: generated (a defect that reaches generated/), runtime (orthoglide_sym, outside certify/), derivations
(the printed forms, the claim rules), and, kept apart at the end, certification (certify/ and the claims read
from derivations/certificates.json).
"""

from __future__ import annotations

from dataclasses import dataclass

AREAS = ("generated", "runtime", "derivations", "certification")


@dataclass(frozen=True)
class Mutant:
    id: str
    area: str
    path: str
    old: str
    new: str
    why: str
    tests: tuple[str, ...] = ()
    regenerate: bool = False
    equivalent: str | None = None

    def __post_init__(self) -> None:
        if self.area not in AREAS:
            raise ValueError(f"{self.id}: unknown area {self.area!r}")
        if not self.tests and not self.equivalent:
            raise ValueError(f"{self.id}: a mutant needs the tests that kill it, or the reason it is equivalent")


KIN, JAC, FACTORS, VOLUME = "tests/test_kinematics.py", "tests/test_jacobian.py", "tests/test_transmission.py", "tests/test_workspace.py"
DESIGN, QAXIS, INDICES, CERTIFY = "tests/test_design.py", "tests/test_qaxis.py", "tests/test_indices.py", "tests/test_certify.py"

GENERATED = (
    Mutant("dk-assembly-mode", "generated", "derivations/kinematics.py",
           "return (-B + m * sp.sqrt(discriminant())) / (2 * A)", "return (-B - m * sp.sqrt(discriminant())) / (2 * A)",
           "eq. (4): the root of the quadratic in t taken with the wrong sign, so m = -1 is the other assembly mode (the generated "
           "direct kinematics; the checked program then disagrees with it: claim eq4-checked)",
           (f"{KIN}::test_dk_of_ik_is_identity_on_every_branch", "tests/test_verdicts.py"), regenerate=True),
    Mutant("ik-radicand", "generated", "derivations/kinematics.py",
           "centre, half_squared = sp.simplify((a + b) / 2), sp.expand(((a - b) / 2) ** 2)",
           "centre, half_squared = sp.simplify((a + b) / 2), sp.expand(((a - b) / 3) ** 2)",
           "eq. (3): the half-distance of the two roots of (1) miscomputed: a wrong radicand (the derivation's check that "
           "the radicands differ by the squared coordinates refuses it)",
           (f"{KIN}::test_generated_kinematics_match_50_digit_references",), regenerate=True),
    Mutant("ik-branch-sign", "generated", "derivations/kinematics.py",
           "rows.append(centre + S[i] * sp.sqrt(half_squared))", "rows.append(centre - S[i] * sp.sqrt(half_squared))",
           "eq. (3): the configuration index attached to the other root, so s = (+1, +1, +1) is the infeasible branch",
           (f"{KIN}::test_generated_kinematics_match_50_digit_references",), regenerate=True),
    Mutant("inverse-jacobian-sign", "generated", "derivations/jacobian.py",
           "                inverse_jacobian(),\n                \"J^-1 = d rho / d p",
           "                -inverse_jacobian(),\n                \"J^-1 = d rho / d p",
           "eq. (5) exported without the minus sign of the implicit-function theorem (the singular values do not change)",
           (f"{JAC}::test_generated_matrices_equal_the_checked_programs_entry_by_entry",), regenerate=True),
    Mutant("printer-transposes-matrices", "generated", "derivations/codegen/python.py",
           'lines.append(f"    _out[..., {i}, {j}] = {printer.doprint(e)}")', 'lines.append(f"    _out[..., {j}, {i}] = {printer.doprint(e)}")',
           "the numpy printer writes every matrix transposed (J^-1 and J: their singular values and determinants do not change)",
           (f"{JAC}::test_generated_matrices_equal_the_checked_programs_entry_by_entry",), regenerate=True),
    Mutant("printer-max-as-min", "generated", "derivations/codegen/python.py",
           'return self._nested("numpy.maximum", expr.args)', 'return self._nested("numpy.minimum", expr.args)',
           "the numpy printer prints Max as numpy.minimum (the cube's joint range (39), rho_min of (36b), the largest cube)",
           (f"{DESIGN}::test_table4_numbers_come_out_of_the_design",), regenerate=True),
    Mutant("qaxis-p-of-chi-sign", "generated", "derivations/jacobian.py",
           'Function("qaxis_p_from_chi", (chi, L), p_of_chi,', 'Function("qaxis_p_from_chi", (chi, L), -p_of_chi,',
           "Section 3.2: p(chi) exported with the wrong sign, the mirror image of the Q-axis point",
           (f"{JAC}::test_qaxis_parametrisation_round_trips",), regenerate=True),
    Mutant("chi-range-16-widened", "generated", "derivations/dexterity.py",
           "return sp.Max(*(lower for _, lower, _ in ends)), sp.Min(*(upper for _, _, upper in ends))",
           "return sp.Min(*(lower for _, lower, _ in ends)), sp.Max(*(upper for _, _, upper in ends))",
           "eq. (16) derived: the smallest lower end and the largest upper end, a chi range that breaks one bound",
           ("tests/test_dexterity.py::test_transmission_chi_range_is_the_largest_admissible_interval",), regenerate=True),
    Mutant("transmission-root-gap", "generated", "derivations/transmission.py",
           "gap = sp.sqrt(3) * t * sine", "gap = sp.sqrt(2) * t * sine",
           "the closed-form transmission factors: sigma_2 from a wrong gap sigma_2 - sigma_3 (the generated staged roots)",
           (f"{FACTORS}::test_the_generated_stages_compose_to_the_factors_as_their_module_says",), regenerate=True),
    Mutant("kernel-root-gap", "generated", "derivations/transmission.py",
           '(gap, sp.sqrt(3) * g["t"] * g["sin_theta"]),', '(gap, sp.sqrt(2) * g["t"] * g["sin_theta"]),',
           "the checked kernel of the factors (the runtime's): sigma_2 from a wrong gap sigma_2 - sigma_3",
           (f"{FACTORS}::test_kernel_matches_svd_in_w0",), regenerate=True),
    Mutant("largest-cube-edge-branch", "generated", "derivations/cube.py",
           "return sp.Max(sp.simplify(at_vertex), sp.simplify(at_edge)), p_max", "return sp.simplify(at_vertex), p_max",
           "Proposition 2: the largest cube's p_min from the vertex branch only, the edge branch forgotten",
           (f"{DESIGN}::test_the_generated_largest_cube_fits_its_joint_box_and_cannot_grow",), regenerate=True),
    Mutant("symmetric-rho-min-36b", "generated", "derivations/global_indices.py",
           'return sp.Max(*(v for k, v in lim.items() if k[1] == "-")), sp.Min(*(v for k, v in lim.items() if k[1] == "+"))',
           'return sp.Min(*(v for k, v in lim.items() if k[1] == "-")), sp.Min(*(v for k, v in lim.items() if k[1] == "+"))',
           "eq. (36b): rho_min the smaller of the Q- and R- bounds instead of the larger (the Corollary fails below mu*)",
           (f"{DESIGN}::test_corollary_strategy3_meets_the_bounds_in_w_rho_and_in_its_cube",), regenerate=True),
    Mutant("ik-outside-vs-singular", "generated", "derivations/kinematics.py",
           "Require(sp.And(*(mi >= -TOL for mi in MARGIN)), OUTSIDE_WORKSPACE", "Require(sp.And(*(mi >= TOL for mi in MARGIN)), OUTSIDE_WORKSPACE",
           "eq. (3)'s checked program: a pose on the cylinders reported as outside them instead of as a serial singularity",
           ("tests/test_singular_approach.py::test_inverse_kinematics_names_the_singularity_within_its_tolerance",), regenerate=True),
    Mutant("factors-no-repair", "generated", "derivations/transmission.py",
           "    sp.Float(32.0),\n", "    sp.Float(1e300),\n",
           "the closed-form factors never repaired next to P1 (sigma_2 from the cancelling gap)",
           (f"{FACTORS}::test_kernel_error_is_within_the_conditioning_of_its_inputs",), regenerate=True),
    Mutant("factors-unsorted", "generated", "derivations/transmission.py",
           'outputs=(Out("factors", (sp.Min(lo, mid0), sp.Max(lo, mid0), sp.Max(hi, l2)),', 'outputs=(Out("factors", (l0, l1, l2),',
           "transmission factors returned in kernel order, not ascending",
           ("tests/test_singular_approach.py::test_transmission_factors_are_ascending_on_the_qaxis",), regenerate=True),
    Mutant("edit-generated-ik-power-of-L", "generated", "generated/kinematics.py",
           "    _x1 = -L**2\n    _x2 = _x1 + pz**2\n    _x3 = px**2\n\n    # Output terms\n    return (\n        px + sx",
           "    _x1 = -L\n    _x2 = _x1 + pz**2\n    _x3 = px**2\n\n    # Output terms\n    return (\n        px + sx",
           "generated eq. (3) with L where L^2 belongs: right at L = 1 (where the runtime calls it), wrong for any other L",
           (f"{KIN}::test_generated_kinematics_match_50_digit_references",)),
    Mutant("edit-generated-dk-margin", "generated", "generated/kinematics.py",
           "+ 4*_x4*_x6 + 4*_x5*_x6 - 2", "+ 4*_x4*_x6 + 4*_x5*_x6 - 2.01",
           "generated (B^2 - 4AC)/B^2 of eq. (4) shifted: the assembly margin the searches use to tell a singular W_rho moves",
           (f"{INDICES}::test_just_below_the_flat_singularity_is_regular",)),
)

RUNTIME = (
    Mutant("dk-mode-ignored", "runtime", "orthoglide_sym/kinematics.py",
           "chunks.run(_gen.checked_direct_kinematics, rho.reshape(-1, 3), L, mode, width=3)",
           "chunks.run(_gen.checked_direct_kinematics, rho.reshape(-1, 3), L, -1, width=3)",
           "eq. (4): the assembly mode argument ignored (always m = -1)",
           (f"{KIN}::test_isotropic_point_and_its_second_assembly_mode",)),
    Mutant("jacobian-returns-inverse", "runtime", "orthoglide_sym/jacobian.py",
           '_at_poses(_gen.checked_jacobian, p, L, "J does not exist there")', '_at_poses(_gen.checked_inverse_jacobian, p, L, "J does not exist there")',
           "jacobian() returns J^-1",
           (f"{JAC}::test_jacobian_is_the_inverse_of_the_inverse_jacobian",)),
    Mutant("volume-student-t", "runtime", "orthoglide_sym/workspace.py",
           "STUDENT_T = 2.3646\n", "STUDENT_T = 1.96\n",
           "the 95% bar from the normal quantile with 7 degrees of freedom (a bar 17% too narrow)",
           (f"{VOLUME}::test_the_student_t_quantile",)),
    Mutant("volume-bisections", "runtime", "orthoglide_sym/workspace.py",
           "BISECTIONS = 32\n", "BISECTIONS = 3\n",
           "the ray volumes' boundaries bisected 3 times instead of 32 (a biased volume the bar does not cover)",
           (f"{VOLUME}::test_a_ray_locates_the_border_of_w0_to_its_bisection_resolution",)),
    Mutant("volume-radial-power", "runtime", "orthoglide_sym/workspace.py",
           "cube = ((lo + hi) / 2) ** 3", "cube = ((lo + hi) / 2) ** 2",
           "the radial integral of r^2 dr taken as r^2 at a change of membership, not r^3",
           (f"{VOLUME}::test_the_default_run_holds_the_reference",)),
    Mutant("w0-membership-boundary", "runtime", "orthoglide_sym/workspace.py",
           "return np.asarray(_gj.parallel_singularity_numerator(*points.T, *rho) < 0, dtype=bool)",
           "return np.asarray(_gj.parallel_singularity_numerator(*points.T, *rho) <= 0, dtype=bool)",
           "W0 membership with the flat singularity itself counted in",
           equivalent="the numerator vanishes on a surface: a point of the quadrature (a rotated product rule, bisected "
                      "radii) lands exactly on it with probability 0, and no volume changes"),
    Mutant("qaxis-ends-swapped", "runtime", "orthoglide_sym/qaxis.py",
           "return QAxisLimits(spec.index, spec.bounds, L, q_plus=qaxis_point(chi1, L), q_minus=qaxis_point(chi2, L))",
           "return QAxisLimits(spec.index, spec.bounds, L, q_plus=qaxis_point(chi2, L), q_minus=qaxis_point(chi1, L))",
           "Section 4: Q+ and Q- swapped (rho_min > rho_max)",
           (f"{QAXIS}::test_transmission_half_gives_the_papers_j_space_0",)),
    Mutant("qaxis-transmission-min-max", "runtime", "orthoglide_sym/qaxis.py",
           "transmission_min=min(factors),", "transmission_min=max(factors),",
           "the Q-axis point's smallest factor reported as its largest",
           (f"{QAXIS}::test_end_indices_and_joint_values_match_the_runtime",)),
    Mutant("criterion-symmetric-upper", "runtime", "orthoglide_sym/criteria.py",
           'return Criterion("transmission", m, 1.0 / m, label(name))', 'return Criterion("transmission", m, 1.0 / m**0.5, label(name))',
           "eq. (35): the symmetric bounds [mu, 1/sqrt(mu)] instead of [mu, 1/mu]",
           (f"{QAXIS}::test_symmetric_mu_min_mu_max_is_the_transmission_criterion",)),
    Mutant("indices-critical-point-names", "runtime", "orthoglide_sym/indices.py",
           "critical_min=low.kind,", "critical_min=high.kind,",
           "global indices: mu_min's critical point named after mu_max's",
           (f"{INDICES}::test_critical_points_named_as_in_the_paper",)),
    Mutant("indices-singular-boundary", "runtime", "orthoglide_sym/indices.py",
           "return bool(box.hi >= _gi.RHO_MAX_REGULAR)", "return bool(box.hi > _gi.RHO_MAX_REGULAR * (1 + 1e-9))",
           "W_rho counted regular a little beyond the flat singularity sqrt(3/2)",
           ("tests/test_singular_approach.py::test_global_indices_as_rho_max_approaches_the_flat_singularity",)),
    Mutant("search-coarse-curves", "runtime", "orthoglide_sym/extremes.py",
           "SAMPLES = 33  # scan points along a curve", "SAMPLES = 3  # scan points along a curve",
           "the extremes' scan along the symmetric curves with 3 points instead of 33 (local extremes missed)",
           equivalent="the first zoom stencil spans a scan step on either side with 33 points: after 3 scan points it rescans each "
                      "half curve at 33, and no extreme the runtime reports moves by more than 1.2e-13 (python "
                      "benchmarks/search_mutants.py: 9314 joint boxes, cut or not, Cartesian cubes and boxes along the switches)"),
    Mutant("search-best-sample-only", "runtime", "orthoglide_sym/extremes.py",
           "k, i = np.nonzero(_local_minima(v, d))", "k, i = np.arange(len(rows)), np.argmin(v, axis=1)",
           "only the best sample of each scanned piece refined, not every local extreme (an interior dip next to a better vertex missed)",
           (f"{INDICES}::test_runtime_indices_equal_a_dense_brute_force_across_the_switches_to_1e_9",)),
    Mutant("search-drops-candidates", "runtime", "orthoglide_sym/extremes.py",
           "active[rows] &= ~(c.value[rows] - spread > best[group[rows]])", "active[rows] &= ~(c.value[rows] > best[group[rows]])",
           "the zoom drops a candidate as soon as it is behind, before its stencil could close the gap",
           (f"{INDICES}::test_runtime_indices_just_below_the_switch_to_q_minus_to_1e_9",)),
    Mutant("search-drop-test-sign", "runtime", "orthoglide_sym/extremes.py",
           "active[rows] &= ~(c.value[rows] - spread > best[group[rows]])", "active[rows] &= ~(c.value[rows] + spread > best[group[rows]])",
           "the drop test with the spread's sign slipped: every candidate, the best one too, dropped after one stencil (extremes to 1e-6)",
           (f"{INDICES}::test_runtime_indices_match_the_oracle_anywhere_in_the_rectangle",)),
    Mutant("search-face-margin", "runtime", "orthoglide_sym/extremes.py",
           "FACE_MARGIN = 1e-12  #", "FACE_MARGIN = 1e-2  #",
           "an extreme inside a face reported only when 1% better than the curves",
           equivalent="no face candidate beats the curves by more than rounding on the boxes the runtime searches (python "
                      "benchmarks/search_mutants.py: no extreme moves at all); a face won only on a cube next to a singularity, "
                      "by five orders of magnitude, where a 1% margin changes nothing"),
    Mutant("search-face-comparison-reversed", "runtime", "orthoglide_sym/extremes.py",
           "c.value[faces[0]] < c.value[best] - FACE_MARGIN", "c.value[faces[0]] > c.value[best] - FACE_MARGIN",
           "the face result preferred when it is worse than the curves' (a comparison reversed)",
           (f"{INDICES}::test_runtime_indices_match_the_oracle_anywhere_in_the_rectangle",)),
    Mutant("design-spec-tolerance", "runtime", "orthoglide_sym/design.py",
           "SPEC_TOLERANCE = 1e-9\n", "SPEC_TOLERANCE = 1e-6\n",
           "the design accepts W_rho a millionth outside the bounds (strategy 3's rho_min lands elsewhere)",
           (f"{DESIGN}::test_symmetric_bounds_by_bisection_reproduce_eq36",)),
    Mutant("design-bisection-steps", "runtime", "orthoglide_sym/design.py",
           "BISECTION_STEPS = 40\n", "BISECTION_STEPS = 24\n",
           "strategy 3's joint limits bisected to 3e-8 instead of 5e-13",
           (f"{DESIGN}::test_symmetric_bounds_by_bisection_reproduce_eq36",)),
    Mutant("design-scaling-by-delta-rho", "runtime", "orthoglide_sym/design.py",
           "L = cube / (u.p_max - u.p_min)\n", "L = cube / (u.rho_max - u.rho_min)\n",
           "stage (ii) scaled by the joint range, as the paper writes (c/delta_rho), not by the cube's edge (claim sec6-scaling)",
           (f"{DESIGN}::test_table4_numbers_come_out_of_the_design",)),
    Mutant("design-software-limit-at-q-minus", "runtime", "orthoglide_sym/design.py",
           "sum_max = float(_gs.software_joint_sum_limit(q.rho_max))", "sum_max = float(_gs.software_joint_sum_limit(q.rho_min))",
           "Section 6's software limit through Q- instead of Q+",
           (f"{DESIGN}::test_the_prototype",)),
    Mutant("design-strategy2-joint-range", "runtime", "orthoglide_sym/design.py",
           "rho_min, rho_max = q.rho_min, q.rho_max\n", "rho_min, rho_max = q.rho_min, 1 + q.p_max\n",
           "strategy 2 given strategy 1's upper joint limit (Table 3 mixed up)",
           (f"{DESIGN}::test_table4_numbers_come_out_of_the_design",)),
    Mutant("sensitivity-offset-sign", "runtime", "orthoglide_sym/sensitivity.py",
           "rho = np.stack(_gk.inverse_kinematics(*commanded.T, 1.0, 1, 1, 1), axis=-1) + delta",
           "rho = np.stack(_gk.inverse_kinematics(*commanded.T, 1.0, 1, 1, 1), axis=-1) - delta",
           "Section 6: the encoder offset applied with the wrong sign",
           ("tests/test_sensitivity.py::test_offset_on_all_joints_matches_the_q_axis_closed_form",)),
    Mutant("claims-summary-miscounts", "runtime", "orthoglide_sym/claims.py",
           "return {v: counts.get(v, 0) for v in verdicts(entries)}", "return {v: counts.get(v, 0) - (v == 'erratum') for v in verdicts(entries)}",
           "the report's and `orthoglide verify`'s summary count one erratum too few",
           ("tests/test_report.py::test_report_without_figures_has_summary_errata_and_one_entry_per_claim",)),
)

DERIVATIONS = (
    Mutant("printed-eq19-halves", "derivations", "derivations/printed.py",
           "EQ19 = (r - sp.sqrt(2 - r**2)) / 2  # p of R+/R-", "EQ19 = (r - sp.sqrt(2 - r**2)) / 3  # p of R+/R-",
           "a printed form mistyped (the /2 of eq. 19 made /3), then regenerated: the claim turns into an erratum",
           ("tests/test_verdicts.py",), regenerate=True),
    Mutant("printed-table4-digit", "derivations", "derivations/printed.py",
           '1: ("1.553", "0.634", "1.919", "1.285", "0.7782"', '1: ("1.554", "0.634", "1.919", "1.285", "0.7782"',
           "a printed number of Table 4 mistyped, then regenerated",
           ("tests/test_verdicts.py",), regenerate=True),
    Mutant("rounds-to-widened", "derivations", "derivations/claims.py",
           "mpmath.mpf(10) ** -decimals / 2 * (1 + mpmath.mpf(10) ** -20)", "mpmath.mpf(10) ** -decimals * 2 * (1 + mpmath.mpf(10) ** -20)",
           "rounds_to accepts two units of the last printed digit instead of half a unit",
           ("tests/test_claims_rules.py",)),
    Mutant("rounds-to-exact-half-refused", "derivations", "derivations/claims.py",
           "mpmath.mpf(10) ** -decimals / 2 * (1 + mpmath.mpf(10) ** -20)", "mpmath.mpf(10) ** -decimals / 2 * (1 - mpmath.mpf(10) ** -20)",
           "rounds_to refuses a value exactly half a unit away (which rounds either way)",
           ("tests/test_claims_rules.py",)),
    Mutant("check-equal-loose-tolerance", "derivations", "derivations/claims.py",
           "NUMERIC_TOLERANCE = mpmath.mpf(10) ** -40", "NUMERIC_TOLERANCE = mpmath.mpf(10) ** -12",
           "the numeric identity check accepts differences of 1e-12 at 50 digits",
           ("tests/test_claims_rules.py",)),
    Mutant("check-equal-one-entry", "derivations", "derivations/claims.py",
           "if all(e == 0 for e in diff):", "if any(e == 0 for e in diff):",
           "a matrix identity 'proved' when one entry of the difference simplifies to 0",
           ("tests/test_claims_rules.py",)),
    Mutant("check-equal-skips-counterexample", "derivations", "derivations/claims.py",
           "if value.has(sp.nan, sp.zoo) or not value.is_number:", "if value.has(sp.nan, sp.zoo) or not value.is_number or value.is_negative:",
           "a negative difference at a sample point skipped instead of reported as a counterexample",
           ("tests/test_claims_rules.py",)),
    Mutant("verdict-restricted-before-erratum", "derivations", "derivations/claims.py",
           "    elif holds_on:\n        verdict = DOMAIN_RESTRICTED\n    elif corrected is not None and text(corrected):\n        verdict = ERRATUM\n",
           "    elif corrected is not None and text(corrected):\n        verdict = ERRATUM\n    elif holds_on:\n        verdict = DOMAIN_RESTRICTED\n",
           "verdict_from: a statement true on a smaller domain and given a correction called an erratum",
           ("tests/test_claims_rules.py",)),
    Mutant("verdict-empty-correction", "derivations", "derivations/claims.py",
           "elif corrected is not None and text(corrected):", "elif corrected is not None:",
           "verdict_from: an empty correction makes an erratum",
           ("tests/test_claims_rules.py",)),
    Mutant("evidence-matches-widened", "derivations", "derivations/evidence.py",
           "return abs(derived - float(shown)) <= half_unit + error", "return abs(derived - float(shown)) <= 2 * half_unit + error",
           "the volumes' claims accept a unit of the printed digit beyond the error bar",
           ("tests/test_evidence.py::test_claims_compare_with_the_printed_precision",)),
)

# ---- certification: certify/ and derivations/certified.py as they stand (the branch and bound of relaxed boxes,
# BoxReport.holds); to be redone against the certification engine that replaces them
CERTIFICATION = (
    Mutant("holds-ignores-undecided", "certification", "orthoglide_sym/certify/transmission.py",
           "return not (self.relaxed or self.undecided or self.refuted)", "return not (self.relaxed or self.refuted)",
           "a branch and bound with undecided boxes summarised as holding",
           (f"{CERTIFY}::test_a_report_with_an_undecided_box_does_not_hold",)),
    Mutant("flint-error-certified", "certification", "orthoglide_sym/certify/transmission.py",
           '    if plain is None:\n        return "?"', '    if plain is None:\n        return "yes"',
           "a box on which flint cannot enclose M (a series denominator or a square root's argument holding 0) counted as certified",
           (f"{CERTIFY}::test_a_box_whose_matrix_cannot_be_enclosed_is_undecided",)),
    Mutant("singularity-undecided-regular", "certification", "orthoglide_sym/certify/singularity.py",
           "            if depth >= SINGULARITY_DEPTH:\n                report.undecided += 1\n",
           "            if depth >= SINGULARITY_DEPTH:\n                report.certified += 1\n",
           "a joint box left undecided at the smallest size counted as proved regular",
           (f"{CERTIFY}::test_an_undecided_singularity_box_is_not_regular",)),
    Mutant("singularity-regular-ignores-undecided", "certification", "orthoglide_sym/certify/singularity.py",
           "return self.singular_point is None and self.undecided == 0", "return self.singular_point is None",
           "a singularity report with undecided boxes called regular",
           (f"{CERTIFY}::test_an_undecided_singularity_box_is_not_regular",)),
    Mutant("box-claim-ignores-holds", "certification", "derivations/certified.py",
           'holds=c["holds"] and not c["refuted"],', 'holds=not c["refuted"],',
           "Proposition 1 and the Corollary confirmed from a certificate with relaxed and undecided boxes",
           ("tests/test_verdicts.py",), regenerate=True),
    Mutant("constants-claim-ignores-width", "certification", "derivations/certified.py",
           "ok &= inside and narrow", "ok &= inside",
           "a constant's enclosure accepted however wide",
           ("tests/test_claims_can_fail.py::test_certificate_claim_fails_when_an_enclosure_is_too_wide",)),
    Mutant("singularity-claim-undecided-as-singular", "certification", "derivations/certified.py",
           'all(state[k]["regular"] is v and (v or state[k]["singular_point"]) for k, v in expected.items())',
           'all(state[k]["regular"] is v for k, v in expected.items())',
           "strategy 1's W_rho taken as proved singular when its certificate is only undecided",
           ("tests/test_claims_can_fail.py::test_singularity_claim_needs_a_proved_singular_point",)),
    Mutant("newton-uniqueness-unchecked", "certification", "orthoglide_sym/certify/constants.py",
           "        if slope.contains(0):\n            raise", "        if False:\n            raise",
           "interval Newton without its uniqueness test (0 in f'(X))",
           (f"{CERTIFY}::test_interval_newton_refuses_a_slope_enclosing_zero",)),
    Mutant("newton-inclusion-unchecked", "certification", "orthoglide_sym/certify/constants.py",
           "if not x.contains_interior(n):", "if False:",
           "interval Newton without its inclusion test N(X) in X: no root proved",
           (f"{CERTIFY}::test_interval_newton_refuses_an_interval_without_a_root",)),
    Mutant("prop1-recorded-certificate", "certification", "orthoglide_sym/certify/transmission.py",
           "return tlo[0] <= thi[1] and tlo[1] <= thi[2]", "return tlo[0] <= thi[1]",
           "the symmetry reduction of the branch and bound loosened: the boxes processed differ from the record",
           (f"{CERTIFY}::test_prop1_and_the_corollary_reproduce_the_recorded_certificates",)),
)

MUTANTS = GENERATED + RUNTIME + DERIVATIONS + CERTIFICATION
