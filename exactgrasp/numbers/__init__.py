"""Exact numbers (floor 2): real algebraic numbers and orientations on S^1."""
from .real import Real, FILTER_STATS, as_real, certified_sign, is_exact_number, to_ball, poly_sign_at, rational_between
from .orientation import Orientation, Interval, ZERO, PI, HALF_PI, ccw_between

__all__ = ["Real", "FILTER_STATS", "as_real", "certified_sign", "is_exact_number", "to_ball", "poly_sign_at", "rational_between",
           "Orientation", "Interval", "ZERO", "PI", "HALF_PI", "ccw_between"]
