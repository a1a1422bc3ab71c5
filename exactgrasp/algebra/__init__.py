"""Polynomial algebra (floor 1 of the package): no geometry, no number classes.

The back end is python-flint (see README, "Why python-flint").  Everything the
upper floors need from polynomials goes through :mod:`exactgrasp.algebra.poly`
and, for eliminations of algebraic variables, :mod:`exactgrasp.algebra.elimination`.
"""
from .poly import *  # noqa: F401,F403
from .poly import __all__  # noqa: F401
