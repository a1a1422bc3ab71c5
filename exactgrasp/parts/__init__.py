"""Parts (floor 3): whitelisted parser, part model, loading, exact convex hull."""
from .model import PartSpec, RationalArc
from .hull import Hull, convex_hull

__all__ = ["PartSpec", "RationalArc", "Hull", "convex_hull"]
