"""Exceptions of the public API. All derive from OrthoglideError (a ValueError)."""

__all__ = ["OrthoglideError", "InputError", "OutsideWorkspaceError", "SingularPoseError", "InfeasibleDesignError"]


class OrthoglideError(ValueError):
    """Base class: the message names the offending argument and says what was expected."""


class InputError(OrthoglideError):
    """An argument is malformed: NaN, infinite, out of its domain, or inconsistent with another."""


class OutsideWorkspaceError(OrthoglideError):
    """A point (or joint vector) has no kinematic solution, or lies outside the region asked for."""


class SingularPoseError(OrthoglideError):
    """A pose on a serial (det J = 0) or parallel (det J^-1 = 0) singularity."""


class InfeasibleDesignError(OrthoglideError):
    """No design meets the requested bounds."""
