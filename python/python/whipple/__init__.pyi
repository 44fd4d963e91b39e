from typing import Any

from ._whipple import (
    PRESETS as PRESETS,
    Bicycle as Bicycle,
    Crossing as Crossing,
    DiffReport as DiffReport,
    Estimate as Estimate,
    Optimum as Optimum,
    Stability as Stability,
    Uncertainty as Uncertainty,
    diff as diff,
    explore as explore,
    optimize as optimize,
)

class Derivation(dict[str, Any]):
    def to_sympy(self) -> dict[str, Any]: ...

def derive(variant: str = "basic") -> Derivation: ...
def plot_eigenvalues(bicycle: Bicycle, speeds: Any, ax: Any = None) -> Any: ...
