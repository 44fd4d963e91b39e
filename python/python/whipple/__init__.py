"""whipple: the linearized Carvallo-Whipple bicycle, derived as in R. S. Hand's
1988 thesis, with exact stability analysis.

Speeds: ``Bicycle.eigenvalues``, ``state_matrix``, ``canonical`` and
``plot_eigenvalues`` take m/s; ``Bicycle.stability`` reports in the bicycle's
table unit (``Bicycle.speed_unit``: mph for the thesis's units, m/s for SI),
as ``whipple stability`` does. Eigenvalues are in 1/s.
"""

from __future__ import annotations

from ._whipple import (
    PRESETS,
    Bicycle,
    Crossing,
    DiffReport,
    Estimate,
    Optimum,
    Stability,
    Uncertainty,
    diff,
    explore,
    optimize,
)
from ._whipple import derive as _derive
from .plot import plot_eigenvalues

__all__ = [
    "PRESETS",
    "Bicycle",
    "Crossing",
    "Derivation",
    "DiffReport",
    "Estimate",
    "Optimum",
    "Stability",
    "Uncertainty",
    "derive",
    "diff",
    "explore",
    "optimize",
    "plot_eigenvalues",
]


class Derivation(dict):
    """The derivation's equations (``whipple derive --format json``) as a dict
    of strings in Hand's raw parameters; ``to_sympy()`` parses them."""

    def to_sympy(self) -> dict:
        """The same dict with every expression parsed by SymPy (which must be
        installed): symbols are the parameters' names, ``V`` the speed; the
        steer-axis tilt ``lambda`` (a Python keyword) becomes ``lamda``,
        SymPy's spelling, which prints as the Greek letter."""
        import re

        import sympy

        def parse(value):
            if isinstance(value, dict):
                # "model" and "in" are words, not expressions.
                return {k: v if k in ("model", "in") else parse(v) for k, v in value.items()}
            if isinstance(value, str):
                return sympy.sympify(re.sub(r"\blambda\b", "lamda", value.replace("^", "**")))
            return value

        return parse(dict(self))


def derive(variant: str = "basic") -> Derivation:
    """Derives the lean and steer equations of ``variant`` (``basic``, or
    ``steer-spring``, ``steer-damper``, ``front-gyrostat``, ``rear-gyrostat``
    joined by ``+``, or ``all``) from the model definition: M, C, K, the
    characteristic polynomial A..E, the velocity coefficients and the
    Routh-Hurwitz quantities, as strings (``Derivation.to_sympy()``)."""
    return Derivation(_derive(variant))


Bicycle.plot_eigenvalues = plot_eigenvalues
