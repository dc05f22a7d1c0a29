"""Fuzzing the public API: each function of a public module's `__all__` meets a hostile argument with an
OrthoglideError, one line, naming that argument, or returns a result free of NaN; never another exception,
never a numpy warning. What the fuzzing found is kept as pinned examples.
"""

import dataclasses
import math
import re
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from orthoglide_sym import certify, constants, design, errors, indices, jacobian, kinematics, qaxis, sensitivity, workspace
from orthoglide_sym.errors import OrthoglideError

pytestmark = pytest.mark.filterwarnings("error")

PUBLIC_MODULES = (kinematics, jacobian, qaxis, indices, design, constants, workspace, sensitivity, certify, errors)

# A valid call of every public function taking arguments; each argument is poisoned in turn.
# Cheap arguments only: the slow knobs (samples, max_depth, cells) are fixed small in the base call and
# poisoned with values outside their range or tiny ones (see `hostile`).
VALID_CALLS = {
    kinematics.inverse_kinematics: dict(p=[0.1, -0.2, 0.3], L=2.0, branch=(1, -1, 1)),
    kinematics.direct_kinematics: dict(rho=[1.0, 1.1, 0.9], L=1.0, mode=-1),
    jacobian.inverse_jacobian: dict(p=[0.1, -0.2, 0.3], L=1.0),
    jacobian.jacobian: dict(p=[0.1, -0.2, 0.3], L=1.0),
    workspace.transmission_factors: dict(p=[[0.1, -0.2, 0.3], [0.0, 0.0, 0.0]], L=1.0),
    qaxis.qaxis_limits: dict(transmission=0.5, L=3.0),
    qaxis.qaxis_point: dict(chi=0.1, L=1.0),
    indices.global_indices: dict(rho_min=0.6, rho_max=1.1, L=1.0),
    indices.check_joint_limits: dict(rho_min=0.6, rho_max=1.1, L=1.0),
    indices.point_formula_indices: dict(rho_min=0.6, rho_max=1.1),
    design.design: dict(cube=200.0, strategy=2, mu=0.5),
    design.sweep: dict(cube=[100.0, 200.0], strategy=2, mu=[0.5, 0.6]),
    design.criterion: dict(mu_min=0.5, mu_max=2.0),
    constants.value: dict(name="mu_star"),
    constants.constants: dict(digits=10),
    workspace.volume: dict(mu_min=0.5, mu_max=None, method="set", samples=32, progress=None, seed=3),
    sensitivity.prototype_design: dict(cube=200.0, mu=0.5),
    sensitivity.encoder_offset: dict(offset=1.0, joints="x", design=sensitivity.prototype_design()),
    certify.certify_transmission: dict(kind="prop1", mu_range=(Fraction(6, 10), Fraction(65, 100)), max_depth=1, progress=None),
    certify.certify_largest_cube: dict(mu_range=(Fraction(6, 10), Fraction(65, 100)), max_depth=1, progress=None),
    certify.check_record: dict(record={}),
    certify.certify_singularity_free: dict(label="box", rho_min=Fraction(1, 2), rho_max=Fraction(11, 10), rho_sum_max=Fraction(3)),
    certify.extreme: dict(index="transmission", pick="min", lo=-0.1, hi=0.1, coordinates="cartesian", rho_sum_max=None,
                          width=Fraction(1, 10**6), max_boxes=1),
    certify.certify_indices: dict(rho_min=0.9, rho_max=1.05, L=1.0, width=Fraction(1, 10**6), max_boxes=1),
    certify.certify_design: dict(design=design.design(200.0, strategy=3, mu=0.8)),
}
CASES = [(f, name) for f, call in VALID_CALLS.items() for name in call]
MESSAGE_LIMIT = 300
"""Longest message: a long value is cut (validate.show), never repeated in full."""

NAN = float("nan")
PINNED = [NAN, math.inf, -math.inf, -1.0, 0.0, -0.0, 1e308, -1e308, 5e-324, 1e-300, 10**400, 1 - 2**-53, 1 + 2**-52,
          "abc", "", "0.5", "__import__('os')", None, True, False, [], [1.0, 2.0], [NAN, 0.0, 0.0], [[0.1, 0.2]],
          {}, object(), complex(1, 1), np.float64(NAN), np.int64(2), np.bool_(True), Fraction(1, 3), (1, 1), (1, 1, 0),
          ("+", "+", "+"), "xx", 2**31, 10**7,
          # text, bytes and bools that float() or numpy would read as numbers (found: all accepted)
          b"0.5", bytearray(b"2"), "٠.٥", np.str_("0.5"), np.array("0.5"), ["0.1", "0.2", "0.3"], ["٠.١", "0.2", "0.3"],
          [b"0.1", b"0.2", b"0.3"], [False] * 3, [True, 0.1, 0.1], np.array([True, False, True]), np.array(["0.1", "0.2", "0.3"]),
          "9" * 5000, 10**5000, [0.1] * 5000]  # long values: cut in the message
hostile = st.one_of(
    st.sampled_from(PINNED),
    st.floats(),
    st.integers(-(10**30), 3) | st.integers(10**7, 10**30),  # never a valid large max_depth, cells or samples
    st.text(max_size=4),
    st.lists(st.floats(), max_size=4),
    st.fractions(),
)


def _has_nan(value) -> bool:
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return _has_nan(dataclasses.asdict(value))
    if isinstance(value, dict):
        return any(_has_nan(v) for v in value.values())
    if isinstance(value, (list, tuple)):
        return any(_has_nan(v) for v in value)
    if isinstance(value, (float, np.floating, np.ndarray)):
        return bool(np.any(np.isnan(value)))
    return False


def _names(message: str, argument: str) -> bool:
    return re.search(rf"(?<![A-Za-z_]){re.escape(argument)}(?![A-Za-z0-9_])", message) is not None  # "2L" names L


def check_call(f, argument, value):
    """f(**valid call with `argument` = value) returns a NaN-free result or raises a one-line OrthoglideError naming it."""
    kwargs = {**VALID_CALLS[f], argument: value}
    try:
        result = f(**kwargs)
    except OrthoglideError as exc:
        message = str(exc)
        assert message and "\n" not in message, f"{f.__name__}: multi-line or empty message {message!r}"
        assert len(message) <= MESSAGE_LIMIT, f"{f.__name__}({argument}=...): a message of {len(message)} characters"
        assert "nan" not in message.lower() or "nan" in repr(value).lower(), f"{f.__name__}: NaN in {message!r}"
        assert _names(message, argument), f"{f.__name__}({argument}={value!r}): message does not name it: {message!r}"
        return
    assert not _has_nan(result), f"{f.__name__}({argument}={value!r}) returned NaN: {result!r}"


@pytest.mark.parametrize("f, argument", CASES, ids=[f"{f.__module__.split('.')[-1]}.{f.__name__}-{a}" for f, a in CASES])
@settings(max_examples=max(1, settings.default.max_examples // 5))  # a fifth of the budget per (function, argument)
@given(value=hostile)
@example(value=10**400)  # float() of a huge int raised OverflowError
@example(value=1e308)  # L = 1e308: L**2 overflowed in eq. (3)
@example(value=1 - 2**-53)  # design(mu = 1 - 2^-53): the unit cube has no edge (ZeroDivisionError)
@example(value=None)  # branch = None: len() of None (TypeError)
@example(value=5)  # joints = 5 / branch = 5: not iterable (TypeError)
@example(value="design")  # encoder_offset(design = 'design'): AttributeError
@example(value=1e-300)  # rho = 1e-300 in eq. (4): 1/rho^2 overflowed; rho_min = 1e-300: garbage indices
@example(value=5.643803094122362e102)  # jacobian(L = 5.6e102): rho^3 overflowed in J
@example(value=1e-309)  # qaxis_limits(transmission = 1e-309): 1/mu = inf, NaN in the message
@example(value=[0.0625, 0.125])  # certify_transmission(mu_range): a series denominator holding 0 crashed arb division
@example(value=[0.0078125, 0.03125])  # the same in 1 / mu^2
@example(value=[0.5, []])  # global_indices(rho_min = a ragged list): numpy's ValueError escaped
@example(value=np.array([True, False, True]))  # constants.value(name): `in` compared it element-wise (ValueError)
def test_hostile_argument(f, argument, value):
    check_call(f, argument, value)


def _spelled(value, as_text):
    """A number (or a list of numbers) spelled by `as_text`; None for an argument that is not numeric."""
    if isinstance(value, (bool, str)) or value is None or callable(value):
        return None
    if isinstance(value, (list, tuple)):
        spelled = [_spelled(v, as_text) for v in value]
        return None if None in spelled else type(value)(spelled)
    return as_text(value) if isinstance(value, (int, float, Fraction)) else None


SPELLINGS = {"str": str, "bytes": lambda v: str(v).encode(), "Arabic-Indic digits": lambda v: str(v).translate(str.maketrans("0123456789", "٠١٢٣٤٥٦٧٨٩")),
             "bool": lambda v: bool(v)}
NUMERIC = [(f, a, k) for f, a in CASES for k in SPELLINGS if _spelled(VALID_CALLS[f][a], SPELLINGS[k]) is not None]


@pytest.mark.parametrize("f, argument, spelling", NUMERIC, ids=[f"{f.__name__}-{a}-{k}" for f, a, k in NUMERIC])
def test_a_number_given_as_text_bytes_or_bool_is_refused(f, argument, spelling):
    """The README's error table: text is refused, even text float() would read (found: mu="0.5", L="2",
    ["٠.١", "0.2", "0.3"], b"2" and [False] * 3 were accepted)."""
    value = _spelled(VALID_CALLS[f][argument], SPELLINGS[spelling])
    with pytest.raises(errors.InputError) as caught:
        f(**{**VALID_CALLS[f], argument: value})
    assert _names(str(caught.value), argument), str(caught.value)


def test_every_public_function_is_fuzzed():
    """Adding a public function without a valid call here fails: the fuzzing covers all of `__all__`."""
    public = {getattr(m, name) for m in PUBLIC_MODULES for name in m.__all__}
    functions = {f for f in public if callable(f) and not isinstance(f, type)}
    no_arguments = {certify.enclose_constants, certify.prototype_singularity}
    assert functions - no_arguments == set(VALID_CALLS)


def test_public_names_exist_and_raise_documented_types():
    """`__all__` lists real names; every exception class of the API derives from OrthoglideError (a ValueError)."""
    for module in PUBLIC_MODULES:
        for name in module.__all__:
            assert hasattr(module, name), f"{module.__name__}.__all__ lists a missing {name}"
    classes = [getattr(m, n) for m in PUBLIC_MODULES for n in m.__all__ if isinstance(getattr(m, n), type)]
    exceptions = [c for c in classes if issubclass(c, BaseException)]
    assert exceptions and all(issubclass(c, OrthoglideError) and issubclass(c, ValueError) for c in exceptions)


@pytest.mark.parametrize("spec, named", [({"mu": 1 - 2**-53}, "mu"), ({"mu_min": 1 - 2**-53, "mu_max": 1 + 2**-52}, "mu_min and mu_max")])
def test_bounds_too_tight_for_double_precision_name_the_argument(spec, named):
    """Strategy 3's cube has no edge in double precision (found: a ZeroDivisionError, then a message not naming mu)."""
    with pytest.raises(errors.InfeasibleDesignError, match=f"^{named} too tight"):
        design.design(200.0, strategy=3, **spec)


criteria = st.dictionaries(st.sampled_from(["mu", "mu_min", "mu_max", "manipulability", "condition"]), hostile, max_size=3)


@given(criteria)
@example({})  # no criterion
@example({"mu": 0.5, "condition": 2.0})  # two criteria
@example({"mu_min": 0.5})  # half of a pair
def test_criterion_combinations(spec):
    """design.criterion: exactly one criterion, else one InputError; qaxis_limits likewise (`transmission` for `mu`)."""
    for f, kwargs in ((design.criterion, spec), (qaxis.qaxis_limits, {("transmission" if k == "mu" else k): v for k, v in spec.items()})):
        try:
            result = f(**kwargs)
        except OrthoglideError as exc:
            assert "\n" not in str(exc) and str(exc)
            continue
        assert not _has_nan(result)
        assert len(kwargs) in (1, 2)
