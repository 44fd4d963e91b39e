"""The package's own behaviour: numpy shapes, errors as Python exceptions,
maps and optimisation checked design by design, the optional extras."""

import math

import numpy as np
import pytest

import whipple

BENCHMARK = {
    "w": 1.02, "c": 0.08, "lam": math.pi / 10, "g": 9.81, "rR": 0.3, "mR": 2.0, "IRxx": 0.0603,
    "IRyy": 0.12, "xB": 0.3, "zB": -0.9, "mB": 85.0, "IBxx": 9.2, "IByy": 11.0, "IBzz": 2.8,
    "IBxz": 2.4, "xH": 0.9, "zH": -0.7, "mH": 4.0, "IHxx": 0.05892, "IHyy": 0.06, "IHzz": 0.00708,
    "IHxz": -0.00756, "rF": 0.35, "mF": 3.0, "IFxx": 0.1405, "IFyy": 0.28,
}


def test_from_benchmark_is_the_preset():
    ours = whipple.Bicycle.from_benchmark(BENCHMARK).stability()
    preset = whipple.Bicycle.from_preset("benchmark").stability()
    assert ours.stable_intervals == preset.stable_intervals
    # Meijaard et al. (2007), Table 2: weave 4.292382 m/s, capsize 6.024262 m/s.
    assert ours.weave_speed == pytest.approx(4.2923825, abs=1e-6)
    assert ours.capsize_speed == pytest.approx(6.0242620, abs=1e-6)


def test_ufloats_keep_nominal_and_std():
    from uncertainties import ufloat

    values = dict(BENCHMARK, mB=ufloat(85.0, 1.5), w=ufloat(1.02, 0.01))
    b = whipple.Bicycle.from_benchmark(values)
    assert b.std == {"mB": 1.5, "w": 0.01}
    assert b.parameters["mB"] == 85.0
    assert b.stability().stable_intervals == whipple.Bicycle.from_benchmark(BENCHMARK).stability().stable_intervals


def test_eigenvalues_shapes_and_the_state_matrix():
    b = whipple.Bicycle.from_preset("benchmark")
    assert b.eigenvalues(5.0).shape == (1, 4)
    assert b.eigenvalues([0, 1, 2]).shape == (3, 4)
    assert b.eigenvalues(np.arange(4)).shape == (4, 4)  # integers are speeds too
    assert b.eigenvalues(np.array([], dtype=float)).shape == (0, 4)
    for v in [0.0, 3.0, 4.5, 8.0]:
        a = b.state_matrix(v)
        assert a.shape == (4, 4)
        numpy_eig = np.sort_complex(np.linalg.eigvals(a))  # numpy as the oracle
        ours = np.sort_complex(b.eigenvalues(v)[0])
        assert np.allclose(ours, numpy_eig, rtol=1e-10, atol=1e-10)
    # thesis units: speeds are still m/s
    s = whipple.Bicycle.from_preset("schwinn-varsity")
    a = s.state_matrix(4.0)
    assert np.allclose(np.sort_complex(np.linalg.eigvals(a)), np.sort_complex(s.eigenvalues(4.0)[0]), rtol=1e-9)


def test_stable_means_negative_real_parts():
    for name in whipple.PRESETS:
        b = whipple.Bicycle.from_preset(name)
        st = b._stability_si()
        speeds = np.linspace(0.05, 15, 300)
        eig = b.eigenvalues(speeds)
        for v, z in zip(speeds, eig):
            near = any(abs(v - c.speed) < 1e-3 for c in st.crossings)
            if not near:
                assert st.is_stable(v) == bool(np.all(z.real < 0)), (name, v)


@pytest.mark.parametrize(
    "call, exception, text",
    [
        (lambda: whipple.Bicycle.from_file("/no/such/file.toml"), FileNotFoundError, "/no/such/file.toml"),
        (lambda: whipple.Bicycle.from_file("/"), OSError, "cannot read"),
        (lambda: whipple.Bicycle.from_benchmark(dict(BENCHMARK, mB=-1.0)), ValueError, "field mB"),
        (lambda: whipple.Bicycle.from_benchmark(dict(BENCHMARK, mB="heavy")), ValueError, "field mB"),
        (lambda: whipple.Bicycle.from_benchmark(dict(BENCHMARK, wheel=1.0)), ValueError, "wheel"),
        (lambda: whipple.Bicycle.from_preset("benchmark").eigenvalues(-1.0), ValueError, "--speeds -1"),
        (lambda: whipple.Bicycle.from_preset("benchmark").eigenvalues([1.0, math.nan]), ValueError, "NaN"),
        (lambda: whipple.Bicycle.from_preset("benchmark").eigenvalues(np.ones((2, 2))), ValueError, "1-D"),
        (lambda: whipple.Bicycle.from_preset("benchmark").with_additions(c_psi=math.inf), ValueError, "c_psi"),
        (lambda: whipple.explore(whipple.Bicycle.from_preset("benchmark"), x=("nope", 0, 1, 5), y=("c", 0, 1, 5)), ValueError, "nope"),
        (lambda: whipple.explore(whipple.Bicycle.from_preset("benchmark"), x=("w", 0, 1, 1), y=("c", 0, 1, 5)), ValueError, "x"),
        (lambda: whipple.explore(whipple.Bicycle.from_preset("benchmark"), x=("w", 1, 2, 5), y=("c", 0, 1, 5), metric="speed"), ValueError, "metric"),
        (lambda: whipple.optimize(whipple.Bicycle.from_preset("benchmark"), vary={}), ValueError, "vary"),
        (lambda: whipple.optimize(whipple.Bicycle.from_preset("benchmark"), vary={"c": (0, 0.1)}, objective="x"), ValueError, "objective"),
        (lambda: whipple.derive("tandem"), ValueError, "tandem"),
        (lambda: whipple.diff("/no/such/model.toml"), FileNotFoundError, "model.toml"),
    ],
)
def test_errors_are_python_exceptions(call, exception, text):
    with pytest.raises(exception) as e:
        call()
    assert text in str(e.value)


def test_explore_cells_are_each_designs_analysis():
    b = whipple.Bicycle.from_benchmark(BENCHMARK)
    values, xs, ys = whipple.explore(b, x=("c", 0.0, 0.2, 9), y=("lam", 0.1, 0.5, 7))
    assert values.shape == (7, 9) and xs.shape == (9,) and ys.shape == (7,)
    assert xs[0] == 0.0 and xs[-1] == 0.2 and ys[-1] == 0.5
    for j, lam in enumerate(ys):
        for i, c in enumerate(xs):
            s = whipple.Bicycle.from_benchmark(dict(BENCHMARK, c=float(c), lam=float(lam))).stability()
            expected = s.stable_intervals[0][0] if s.stable_intervals else math.nan
            assert values[j, i] == pytest.approx(expected, rel=1e-12, nan_ok=True), (c, lam)
    weave, _, _ = whipple.explore(b, x=("c", 0.0, 0.2, 9), y=("lam", 0.1, 0.5, 7), metric="weave")
    s = whipple.Bicycle.from_benchmark(dict(BENCHMARK, c=0.1, lam=0.3)).stability()
    assert weave[3, 4] == pytest.approx(s.weave_speed, rel=1e-12)


def test_optimize_finds_a_design_no_worse_than_a_grid(tmp_path):
    b = whipple.Bicycle.from_benchmark(BENCHMARK)
    best = whipple.optimize(b, vary={"c": (0.0, 0.2)}, objective="max-stable-width", max_speed=10)
    assert 0.0 <= best.values["c"] <= 0.2
    widths, _, _ = whipple.explore(b, x=("c", 0.0, 0.2, 101), y=("g", 9.81, 9.82, 2), metric="stable-width", max_speed=10)
    assert best.stable_width >= np.nanmax(widths[0]) - 1e-9
    path = tmp_path / "best.toml"
    path.write_text(best.parameter_file)
    again = whipple.Bicycle.from_file(str(path)).stability()
    width = sum(min(h if h is not None else 10, 10) - low for low, h in again.stable_intervals if low < 10)
    assert width == pytest.approx(best.stable_width, rel=1e-9)
    assert again.stable_intervals[0][0] == pytest.approx(best.lowest_stable_speed, rel=1e-9)


def test_additions_keep_and_replace():
    b = whipple.Bicycle.from_preset("benchmark").with_additions(c_psi=-1.0)
    bb = b.with_additions(k_psi=-3.0)
    assert bb.parameters["c_psi"] == -1.0 and bb.parameters["k_psi"] == -3.0
    assert "c_psi = -1" in bb.model and "k_psi = -3" in bb.model
    assert whipple.Bicycle.from_preset("benchmark").model == "basic"
    fed = whipple.Bicycle.from_preset("benchmark").with_additions(k_chi=20.0)
    assert fed.parameters["k_chi"] == 20.0 and "k_chi = 20" in fed.model
    assert fed.stability().stable_intervals != whipple.Bicycle.from_preset("benchmark").stability().stable_intervals
    assert np.any(b.canonical()["C0"] != 0)


def test_derivation_parses_with_sympy():
    sympy = pytest.importorskip("sympy")
    d = whipple.derive()
    assert set(d["M"]) == {"chi_chi", "chi_psi", "psi_chi", "psi_psi"}
    parsed = d.to_sympy()
    m = parsed["M"]["chi_chi"]
    assert isinstance(m, sympy.Expr)
    assert sympy.simplify(m - parsed["M"]["chi_chi"]) == 0
    assert {str(s) for s in m.free_symbols} >= {"m_r", "h_r", "R_yy"}


def test_plot_eigenvalues_draws_the_band_and_crossings():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    b = whipple.Bicycle.from_preset("benchmark")
    ax = b.plot_eigenvalues(np.linspace(0, 10, 101))
    assert len(ax.patches) == 1  # the stable band
    verticals = [line for line in ax.lines if len(set(line.get_xdata())) == 1]
    assert sorted(round(line.get_xdata()[0], 6) for line in verticals) == [4.292383, 6.024262]


def test_optimize_and_explore_leave_implausible_designs_out_unless_admitted():
    b = whipple.Bicycle.from_preset("schwinn-varsity")
    # A front frame with inertia and no mass scores best; it does not count unless admitted.
    admitted = whipple.optimize(b, vary={"m_f": (0.0, 100.0)}, allow_implausible=True)
    assert admitted.values["m_f"] == 0.0
    assert any("m_f = 0: a body with inertia" in w for w in admitted.warnings)
    assert "# warning: m_f = 0" in admitted.parameter_file
    best = whipple.optimize(b, vary={"m_f": (0.0, 100.0)})
    assert best.values["m_f"] > 0.0 and best.warnings == []
    assert best.lowest_stable_speed > admitted.lowest_stable_speed
    # Mass centres on or below the ground (h_r <= 0) are NaN unless admitted.
    values, xs, _ = whipple.explore(b, x=("h_r", -100.0, 100.0, 5), y=("c_f", 0.0, 1.0, 2))
    every, _, _ = whipple.explore(b, x=("h_r", -100.0, 100.0, 5), y=("c_f", 0.0, 1.0, 2), allow_implausible=True)
    assert np.isnan(values[:, xs <= 0]).all() and not np.isnan(every[:, xs <= 0]).all()
    assert np.array_equal(values[:, xs > 0], every[:, xs > 0], equal_nan=True)
    with pytest.raises(ValueError, match="min_width"):
        whipple.optimize(b, vary={"c_f": (0.0, 1.0)}, objective="max-stable-width", min_width=2.0)
    with pytest.raises(ValueError, match="beyond half a turn"):
        whipple.explore(b, x=("lambda", 80.0, 1000.0, 5), y=("c_f", 0.0, 1.0, 2))
