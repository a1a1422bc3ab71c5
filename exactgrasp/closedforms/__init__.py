"""Closed-form friction conditions for parametric part families.

One module per family -- :mod:`.ellipse`, :mod:`.rectangle`, :mod:`.sector` --
on two shared ones: :mod:`.symbolic` (sympy expressions from exact numbers,
recorded checks against the library, sign predicates) and :mod:`.lifting`
(the polygon code's constructions on symbolic points).

A part family whose coefficients carry symbols (an ellipse with semi-axes
``a > b > 0``, a ``w x h`` rectangle, a circular sector whose quarter-angle
tangent is ``T``) is run through the *same* formulas as the exact library,
with sympy as the symbolic layer (exact decisions inside the library stay on
python-flint):

* **ellipse** -- the elimination machinery of
  :mod:`exactgrasp.parts.branch` and :func:`exactgrasp.mechanics.bounds.mu_disk`
  with ``a``, ``b`` and ``mu`` symbolic: tangents ``T = (X'W - XW', Y'W -
  YW')``, the parallel-tangent polynomial ``par = TxA TyB - TyA TxB``
  (equation (2)), its branch factor (chosen by comparing with the library's
  ``branch_factor`` at a rational instance), ``D`` (d') and ``d`` as in
  ``branch._pair_system``, ``R(t, mu) = Res_s(F, D - mu d)`` and the
  discriminant of ``R`` in ``t``.  The paper's Figure 8 condition
  ``|2 mu a b / (a^2 - b^2)| < 1`` comes out of the computation.
* **rectangle**, **sector** -- the polygon code's constructions (edge
  orientation ``atan2(e_y, -e_x)``, vertex-pair orientation ``atan2(dx, dy)``,
  arc orientation ``atan2(sigma Ty, -sigma Tx)``, offsets as orientation
  differences, ``tan`` of an angle as cross / dot) applied to symbolic
  points.  The combinatorial structure is taken from the library's exact
  result at a rational sample; every predicate the library decides there is
  re-asked symbolically, and the result is valid wherever none of those
  predicates changes sign (the region is reported).

Every result is compared *exactly* with the library at rational instances
(the ``"checked"`` list); a disagreement raises :class:`ClosedFormError`.

>>> r = derive("ellipse", check=False)
>>> r["threshold"]
'mu_disk = (a**2 - b**2)/(2*a*b)'
>>> r["condition"]
'Gamma_d has a step iff 2*a*b*mu/(a**2 - b**2) < 1, i.e. |2*a*b*mu/(a**2 - b**2)| < 1'

References
----------
Rao & Goldberg (1994), section 2 (equations (2)-(6), frictional set F),
section 3.3 (Theorem 3: ``mu1 = tan(alpha1)``, ``mu2 = tan(alpha2)``) and
Figure 8 (the ellipse condition).
"""
from __future__ import annotations

from .ellipse import derive_ellipse
from .rectangle import derive_rectangle
from .sector import derive_sector
from .symbolic import ClosedFormError  # noqa: F401 (part of the API)

__all__ = ["FAMILIES", "derive", "ClosedFormError"]

FAMILIES = ("ellipse", "rectangle", "sector")


def derive(family: str, **opts) -> dict:
    """Derive closed-form friction conditions for a parametric part family.

    Parameters
    ----------
    family : str
        One of :data:`FAMILIES`.
    **opts
        ``check`` (bool, default True): compare with the exact library at
        rational instances.  ``instances``: extra parameter values to check
        (ellipse: ``(a, b)`` pairs; rectangle: ``(w, h)`` pairs; sector:
        ``T`` values).  Rectangle: ``samples`` (default ``((2, 1), (1, 2))``).
        Sector: ``samples`` (default ``("3/17", "3/10")``).  Ellipse:
        ``boundary`` (bool, default True): also the boundary of F.

    Returns
    -------
    dict
        ``family``, ``parameters``, ``assumptions``, ``derivation`` (list of
        short strings), ``condition``, ``threshold``, ``results`` (name ->
        closed form as text), ``cases`` (rectangle, sector: per region),
        ``checked`` (exact comparisons with the library) and ``_expr`` (the
        sympy expressions; not JSON-serialisable).

    Raises
    ------
    ValueError
        Unknown family or option.
    ClosedFormError
        A check against the library failed or a sample is degenerate.
    """
    if family not in FAMILIES:
        raise ValueError(f"family must be one of {', '.join(FAMILIES)}, not {family!r}")
    allowed = _OPTIONS[family]
    bad = sorted(set(opts) - set(allowed))
    if bad:
        raise ValueError(f"unknown option(s) {', '.join(bad)} for {family!r} (valid: {', '.join(allowed)})")
    return _DERIVERS[family](**opts)


_DERIVERS = {"ellipse": derive_ellipse, "rectangle": derive_rectangle, "sector": derive_sector}


_OPTIONS = {"ellipse": ("check", "instances", "boundary"),
            "rectangle": ("check", "instances", "samples"),
            "sector": ("check", "instances", "samples")}
