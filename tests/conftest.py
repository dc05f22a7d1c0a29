"""Hypothesis profiles (ci: derandomised, the default; fuzz: long local runs) and mpmath hygiene."""

import os

import mpmath
import pytest
from hypothesis import HealthCheck, settings

settings.register_profile("ci", deadline=None, derandomize=True, print_blob=True, max_examples=200,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("fuzz", deadline=None, max_examples=20000, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


@pytest.fixture(autouse=True)
def _reset_mpmath_precision():
    """mpmath precision is global state: restore it after every test."""
    dps = mpmath.mp.dps
    yield
    mpmath.mp.dps = dps
