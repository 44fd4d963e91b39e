"""whipple against BicycleParameters (the oracle) on every bicycle it ships:
canonical matrices to 1e-12 and eigenvalues to 1e-10, relative."""

import warnings

import numpy as np
import pytest

import whipple
from conftest import bp_bicycles

SPEEDS = np.linspace(0.0, 10.0, 51)


@pytest.fixture(scope="module")
def shipped(bp_data):
    import bicycleparameters as bp

    names = bp_bicycles(bp_data)
    assert len(names) >= 9, names
    out = {}
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        for name in names:
            out[name] = bp.Bicycle(name, pathToData=str(bp_data))
    return out


def close(a, b, tol):
    scale = max(1.0, float(np.max(np.abs(b))))
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b)))) <= tol * scale


def test_canonical_matches_bicycleparameters(shipped):
    for name, b in shipped.items():
        ours = whipple.Bicycle.from_bicycleparameters(b, ignore_unsupported=True).canonical()
        theirs = dict(zip(["M", "C1", "K0", "K2"], b.canonical(nominal=True)))
        for key, value in theirs.items():
            assert close(ours[key], value, 1e-12), (name, key, ours[key], value)
        assert np.all(ours["C0"] == 0) and np.all(ours["K1"] == 0), name


def matched(ours, theirs):
    """The largest distance from each of ours to the nearest of theirs (each used once)."""
    left = list(theirs)
    worst = 0.0
    for z in ours:
        k = int(np.argmin([abs(z - w) for w in left]))
        worst = max(worst, abs(z - left.pop(k)) / max(1.0, abs(z)))
    return worst


def test_eigenvalues_match_bicycleparameters(shipped):
    for name, b in shipped.items():
        ours = whipple.Bicycle.from_bicycleparameters(b, ignore_unsupported=True).eigenvalues(SPEEDS)
        theirs, _ = b.eig(SPEEDS)
        assert ours.shape == (len(SPEEDS), 4) and ours.dtype == np.complex128
        worst = max(matched(o, t) for o, t in zip(ours, theirs))
        assert worst <= 1e-10, (name, worst)


def test_the_text_file_and_the_object_are_the_same_bicycle(shipped, bp_data):
    for name, b in shipped.items():
        path = bp_data / "bicycles" / name / "Parameters" / f"{name}Benchmark.txt"
        # Rigid's split fork (G and S beside H) is read as its front frame H,
        # from the file and from the object alike.
        from_file = whipple.Bicycle.from_file(str(path))
        from_object = whipple.Bicycle.from_bicycleparameters(b, ignore_unsupported=True)
        a, b2 = from_file.stability().stable_intervals, from_object.stability().stable_intervals
        flat = lambda ivs: [x if x is not None else -1.0 for iv in ivs for x in iv]  # noqa: E731
        assert flat(a) == pytest.approx(flat(b2), rel=1e-12), name
    # Rigid needs no ignore_unsupported any more: nothing of it is left out.
    rigid = lambda **kw: whipple.Bicycle.from_bicycleparameters(shipped["Rigid"], **kw)  # noqa: E731
    assert rigid().stability().stable_intervals == rigid(ignore_unsupported=True).stability().stable_intervals


def test_standard_deviations_are_kept(shipped):
    nonzero = 0
    for b in shipped.values():
        ours = whipple.Bicycle.from_bicycleparameters(b, ignore_unsupported=True)
        for key, value in b.parameters["Benchmark"].items():
            assert ours.parameters[key] == value.nominal_value
            assert ours.std[key] == value.std_dev
        nonzero += any(s > 0 for s in ours.std.values())
    assert nonzero >= 5


def test_stable_speeds_bracket_bicycleparameters_sign_changes(shipped):
    """Independent check of the exact intervals: BicycleParameters' eigenvalues
    are stable just inside each interval and unstable just outside."""
    for name, b in shipped.items():
        ours = whipple.Bicycle.from_bicycleparameters(b, ignore_unsupported=True).stability()
        for low, high in ours.stable_intervals:
            inside = [low * 1.001] + ([high * 0.999] if high else [])
            outside = [low * 0.999] + ([high * 1.001] if high else [])
            ev_in, _ = b.eig(np.array(inside))
            ev_out, _ = b.eig(np.array(outside))
            assert np.all(ev_in.real < 0), name
            assert np.all(np.any(ev_out.real > 0, axis=1)), name
