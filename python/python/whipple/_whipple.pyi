"""Type stubs of the native module (Rust, PyO3). Speeds: m/s for
eigenvalues, state_matrix, canonical and plots; the bicycle's table unit
(``Bicycle.speed_unit``: mph or m/s) for stability. Eigenvalues in 1/s."""

import os
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

PRESETS: list[str]

Speeds = Union[float, Sequence[float], npt.NDArray[np.floating[Any]], npt.NDArray[np.integer[Any]]]

class Crossing:
    """One crossing of the imaginary axis as the speed rises."""

    speed: float
    """The speed, in the report's unit (``Stability.speed_unit``)."""
    mode: str
    """``"oscillatory"`` (a pair +-i frequency) or ``"real"`` (through zero)."""
    direction: str
    """``"stabilizing"`` or ``"destabilizing"``."""
    frequency: float
    """The frequency (rad/s) of an oscillatory crossing; 0 for a real one."""

class Stability:
    """The exact stability analysis (closed-form Routh-Hurwitz), speeds in ``speed_unit``."""

    @property
    def speed_unit(self) -> str:
        """``"mph"`` or ``"m/s"``."""
    @property
    def stable_intervals(self) -> list[tuple[float, Optional[float]]]:
        """Stable speed intervals ``(low, high)``, ascending; ``high`` None when unbounded."""
    @property
    def crossings(self) -> list[Crossing]:
        """Every crossing of the imaginary axis at a positive speed, ascending."""
    @property
    def weave_speed(self) -> Optional[float]:
        """The lowest stabilizing oscillatory crossing."""
    @property
    def capsize_speed(self) -> Optional[float]:
        """The lowest destabilizing real crossing."""
    @property
    def identically_zero(self) -> list[str]:
        """Criteria that vanish at every speed."""
    @property
    def routh_hurwitz(self) -> dict[str, npt.NDArray[np.float64]]:
        """Criteria A, B, C, D, E, 6 (BC - AD), 7 (BCD - AD^2 - B^2 E) as
        coefficient arrays in V (in/s or m/s: the bicycle's base unit), lowest power first."""
    def is_stable(self, speed: float) -> bool:
        """Whether the bicycle is stable at ``speed`` (``speed_unit``)."""
    def to_dict(self) -> dict[str, Any]:
        """``whipple stability --format json`` as a dict (same Rust code)."""

class Bicycle:
    """A validated bicycle and the standard deviations of its parameters."""

    @staticmethod
    def from_preset(name: str) -> Bicycle:
        """A built-in parameter set (``PRESETS``)."""
    @staticmethod
    def from_file(path: Union[str, "os.PathLike[str]"]) -> Bicycle:
        """A TOML, JSON or BicycleParameters ``.txt`` parameter file."""
    @staticmethod
    def from_benchmark(
        parameters: Mapping[str, Any], name: str = "benchmark parameters", ignore_unsupported: bool = False
    ) -> Bicycle:
        """Meijaard et al.'s parameters (SI): floats or ``uncertainties`` ufloats."""
    @staticmethod
    def from_bicycleparameters(bicycle: Any, ignore_unsupported: bool = False) -> Bicycle:
        """A ``bicycleparameters.Bicycle``, through ``parameters['Benchmark']``."""
    def with_additions(
        self,
        *,
        k_psi: Optional[float] = None,
        c_psi: Optional[float] = None,
        H_gf: Optional[float] = None,
        H_gr: Optional[float] = None,
        k_chi: Optional[float] = None,
        c_chi: Optional[float] = None,
    ) -> Bicycle:
        """Steer spring, steer damper, gyrostats, lean feedback gains (the bicycle's units, Hand's signs)."""
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def units(self) -> str:
        """``"thesis"`` (lbm, in, s, degrees) or ``"si"``."""
    @property
    def speed_unit(self) -> str:
        """The unit of ``stability``'s speeds: ``"mph"`` or ``"m/s"``."""
    @property
    def model(self) -> str:
        """``"basic"`` or the additions with their values."""
    @property
    def parameters(self) -> dict[str, float]:
        """The parameters as given (the bicycle's units)."""
    @property
    def std(self) -> dict[str, float]:
        """Standard deviations the parameters were given with."""
    @property
    def notes(self) -> list[str]: ...
    @property
    def warnings(self) -> list[str]:
        """Implausible inputs, as the CLI warns."""
    def canonical(self) -> dict[str, Any]:
        """2x2 arrays M, C0, C1, K0, K1, K2 (SI, roll and steer right positive) and g."""
    def state_matrix(self, speed: float) -> npt.NDArray[np.float64]:
        """The 4x4 state matrix at ``speed`` (m/s), Hand's coordinates (chi_r, psi, rates)."""
    def eigenvalues(self, speeds: Speeds) -> npt.NDArray[np.complex128]:
        """Eigenvalues (1/s) at each speed (m/s): shape (n, 4)."""
    def stability(
        self, low: Optional[float] = None, high: Optional[float] = None, step: Optional[float] = None
    ) -> Stability:
        """The exact analysis; low/high/step are to_dict()'s table (the CLI's --from/--to/--step)."""
    def modes(self, speeds: Sequence[float]) -> list[dict[str, Any]]:
        """Named modes at each speed (``speed_unit``): ``whipple modes --format json``'s ``speeds``."""
    def response(
        self,
        speed: float,
        input: str = "steer-torque",
        output: str = "steer",
        low: float = 0.01,
        high: float = 100.0,
        n: int = 200,
    ) -> dict[str, Any]:
        """Transfer function, poles, zeros, dc gain and Bode points (Hz) at ``speed`` (``speed_unit``)."""
    def simulate(
        self,
        speed: float,
        duration: float,
        samples: int = 1001,
        initial: Optional[str] = None,
        input: Optional[str] = None,
        modes: bool = False,
    ) -> list[dict[str, Any]]:
        """Exact time response at ``speed`` (``speed_unit``) over ``duration`` s: ``whipple simulate --format json``'s ``runs``."""
    def plot_eigenvalues(self, speeds: Speeds, ax: Any = None) -> Any:
        """Eigenvalues against speed (m/s), stable band shaded, crossings marked (matplotlib)."""
    def uncertainty(
        self,
        method: str = "linear",
        samples: int = 100_000,
        seed: int = 1,
        sigma: Optional[Mapping[str, float]] = None,
        correlations: Optional[tuple[Sequence[str], Sequence[Sequence[float]]]] = None,
        at_speed: Optional[float] = None,
    ) -> Uncertainty:
        """The spread of the weave, capsize and stable-interval speeds (``speed_unit``), ``"linear"`` or ``"monte-carlo"``:
        the bicycle's standard deviations and ``sigma``'s; ``to_dict()`` is ``whipple uncertainty --format json``."""
    def _stability_si(self) -> Stability: ...

class Estimate:
    """One speed with its spread (``speed_unit``); std, p05, p95 None where it has no derivative, ``reason`` says why."""

    value: float
    std: Optional[float]
    p05: Optional[float]
    p95: Optional[float]
    reason: Optional[str]

class Uncertainty:
    """The propagated uncertainty of a bicycle's speeds (``Bicycle.uncertainty``)."""

    @property
    def method(self) -> str: ...
    @property
    def speed_unit(self) -> str: ...
    @property
    def weave_speed(self) -> Optional[Estimate]: ...
    @property
    def capsize_speed(self) -> Optional[Estimate]: ...
    @property
    def stable_intervals(self) -> list[tuple[Optional[Estimate], Optional[Estimate]]]: ...
    @property
    def contributions(self) -> dict[str, list[tuple[str, float]]]:
        """Each parameter's share of each speed's linear variance, largest first, by speed name."""
    @property
    def probability_stable(self) -> Optional[float]: ...
    @property
    def structure_changed(self) -> Optional[float]: ...
    def to_dict(self) -> dict[str, Any]:
        """``whipple uncertainty --format json`` with the same options."""

class Optimum:
    """The best design ``optimize`` found."""

    values: dict[str, float]
    lowest_stable_speed: Optional[float]
    stable_width: float
    weave_speed: Optional[float]
    capsize_speed: Optional[float]
    evaluated: int
    warnings: list[str]
    parameter_file: str

class DiffReport:
    """A published model compared with the derivation."""

    @property
    def agrees(self) -> bool: ...
    @property
    def verdict(self) -> str: ...
    @property
    def differing(self) -> list[str]: ...
    @property
    def text(self) -> str: ...
    def to_dict(self) -> dict[str, Any]: ...

def explore(
    bicycle: Bicycle,
    x: tuple[str, float, float, int],
    y: tuple[str, float, float, int],
    metric: str = "min-stable-speed",
    max_speed: Optional[float] = None,
    allow_implausible: bool = False,
) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]:
    """A stability map: (values[j, i], x values, y values); NaN where a design has none
    or is implausible (unless allow_implausible)."""

def optimize(
    bicycle: Bicycle,
    vary: Mapping[str, tuple[float, float]],
    objective: str = "min-stable-speed",
    max_speed: Optional[float] = None,
    min_width: Optional[float] = None,
    allow_implausible: bool = False,
) -> Optimum:
    """The best design within bounds (plausible designs only, unless allow_implausible)."""

def derive(variant: str = "basic") -> dict[str, Any]:
    """The derivation's equations as strings (``whipple derive --format json``)."""

def diff(path: Union[str, "os.PathLike[str]"]) -> DiffReport:
    """A published model file compared with the derivation."""


