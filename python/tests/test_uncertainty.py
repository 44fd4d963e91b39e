"""Bicycle.uncertainty: the CLI's `whipple uncertainty` number for number,
an independent check of the linear spread by numpy finite differences of
the exact speeds, and bad input as ValueError."""

import math

import numpy as np
import pytest

import whipple
from conftest import ROOT

BROWSER = ROOT / "model" / "tests" / "data" / "bicycleparameters" / "BrowserBenchmark.txt"
SIGMA = {"c": 0.005, "lam": 0.005, "mB": 0.5}


def cli_args(sigma):
    return [arg for name, value in sigma.items() for arg in ("--sigma", f"{name}={value!r}")]


def test_linear_to_dict_is_the_cli_json(cli_json):
    ours = whipple.Bicycle.from_preset("benchmark").uncertainty(sigma=SIGMA, at_speed=5.0)
    assert ours.to_dict() == cli_json(
        "uncertainty", "--preset", "benchmark", "--format", "json", "--at-speed", "5", *cli_args(SIGMA)
    )


def test_monte_carlo_with_correlations_to_dict_is_the_cli_json(cli_json, tmp_path):
    names, matrix = ["c", "lam"], [[1.0, -0.8], [-0.8, 1.0]]
    path = tmp_path / "rho.txt"
    path.write_text("c, lam\n1, -0.8\n-0.8, 1\n")
    bike = whipple.Bicycle.from_preset("benchmark")
    ours = bike.uncertainty(
        method="monte-carlo", samples=5000, seed=3, sigma=SIGMA, correlations=(names, matrix), at_speed=5.0
    )
    theirs = cli_json(
        "uncertainty", "--preset", "benchmark", "--format", "json", "--method", "monte-carlo",
        "--samples", "5000", "--seed", "3", "--correlations", str(path), "--at-speed", "5", *cli_args(SIGMA),
    )
    assert ours.to_dict() == theirs
    assert ours.method == "monte-carlo"
    assert ours.structure_changed == theirs["structure_changed"]
    assert ours.weave_speed.std == theirs["weave_speed"]["std"]


def test_a_files_own_uncertainties_are_the_clis(cli_json):
    bike = whipple.Bicycle.from_file(str(BROWSER))
    ours = bike.uncertainty()
    assert ours.to_dict() == cli_json("uncertainty", "--params", str(BROWSER), "--format", "json")
    # stability and canonical carry the same linear spread.
    report = bike.stability().to_dict()["uncertainty"]
    assert report["weave_speed"] == ours.to_dict()["weave_speed"]


def test_the_attributes_are_the_dicts_numbers():
    u = whipple.Bicycle.from_preset("benchmark").uncertainty(sigma=SIGMA)
    d = u.to_dict()
    assert u.speed_unit == d["speed_unit"] == "m/s"
    for key in ["value", "std", "p05", "p95", "reason"]:
        assert getattr(u.weave_speed, key) == d["weave_speed"][key]
        assert getattr(u.capsize_speed, key) == d["capsize_speed"][key]
    (low, high), = u.stable_intervals
    assert low.value == d["stable_intervals"][0]["low"]["value"]
    assert high.std == d["stable_intervals"][0]["high"]["std"]
    shares = dict(u.contributions["weave_speed"])
    assert set(shares) == set(SIGMA)
    assert math.isclose(sum(shares.values()), 1.0, rel_tol=1e-12)
    assert str(u).startswith("weave speed    4.292 ± 0.0")


def exact_std(parameters, sigma, speed):
    """The linear standard deviation of a speed by central differences of the
    exact analysis (a step of 1e-4 sigma): an independent route to it."""
    grad = []
    for name, s in sigma.items():
        h = 1e-4 * s
        up, down = dict(parameters), dict(parameters)
        up[name] += h
        down[name] -= h
        f = lambda p: getattr(whipple.Bicycle.from_benchmark(p).stability(), speed)
        grad.append((f(up) - f(down)) / (2 * h))
    return float(np.sqrt(np.sum((np.array(grad) * np.array(list(sigma.values()))) ** 2)))


def test_the_linear_spread_matches_finite_differences_of_the_exact_speeds_on_random_designs():
    base = whipple.Bicycle.from_preset("benchmark").parameters
    rng = np.random.default_rng(16)
    names = ["w", "c", "lam", "rR", "rF", "mB", "xB", "zB", "mF", "IFxx", "IFyy", "IRyy"]
    checked = 0
    for _ in range(12):
        design = {k: (v * rng.uniform(0.9, 1.1) if k in names else v) for k, v in base.items()}
        bike = whipple.Bicycle.from_benchmark(design)
        if bike.stability().weave_speed is None or bike.stability().capsize_speed is None:
            continue
        sigma = {k: 0.01 * abs(design[k]) for k in names}
        u = bike.uncertainty(sigma=sigma)
        for speed in ["weave_speed", "capsize_speed"]:
            ours = getattr(u, speed).std
            assert math.isclose(ours, exact_std(design, sigma, speed), rel_tol=1e-5), speed
        checked += 1
    assert checked >= 8


def test_uncertainties_values_are_propagated():
    uncertainties = pytest.importorskip("uncertainties")
    parameters = dict(whipple.Bicycle.from_preset("benchmark").parameters)
    parameters["c"] = uncertainties.ufloat(parameters["c"], 0.005)
    bike = whipple.Bicycle.from_benchmark(parameters)
    assert bike.std == {"c": 0.005}
    given = whipple.Bicycle.from_preset("benchmark").uncertainty(sigma={"c": 0.005})
    assert bike.uncertainty().weave_speed.std == given.weave_speed.std
    assert bike.stability().to_dict()["uncertainty"]["weave_speed"]["std"] == given.weave_speed.std


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"sigma": {"mB": -1.0}}, "sigma of mB"),
        ({"sigma": {"mB": float("nan")}}, "sigma of mB"),
        ({"sigma": {"nope": 1.0}}, "sigma of nope"),
        ({"sigma": {"mB": 1.0}, "correlations": (["mB", "c"], [[1, 2], [2, 1]])}, "correlations"),
        ({"sigma": {"mB": 1.0}, "correlations": (["mB", "c"], [[1, 0.99], [0.9, 1]])}, "correlations"),
        ({"sigma": {"mB": 1.0}, "correlations": (["mB", "zz"], [[1, 0], [0, 1]])}, "sigma of zz"),
        ({"sigma": {"mB": 1.0}, "method": "monte-carlo", "samples": 0}, "--samples"),
        ({"sigma": {"mB": 1.0}, "method": "monte-carlo", "samples": 2**62}, "--samples"),
        ({"sigma": {"mB": 1.0}, "samples": -1}, "samples"),
        ({"sigma": {"mB": 1.0}, "method": "bayes"}, "method"),
        ({"sigma": {"mB": 1.0}, "at_speed": -1.0}, "--at-speed"),
        ({}, "no uncertainties"),
    ],
)
def test_bad_input_is_a_value_error_naming_it(kwargs, message):
    with pytest.raises(ValueError, match=message.replace("-", r"\-")):
        whipple.Bicycle.from_preset("benchmark").uncertainty(**kwargs)
