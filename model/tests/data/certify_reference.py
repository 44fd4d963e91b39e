"""Reference structures for model/tests/certify.rs: designs within 1e-13 of
degenerate points and their crossings, computed at 60 digits with mpmath.

Run from the repository root: python3 model/tests/data/certify_reference.py
(mpmath 1.3.0). Writes model/tests/data/certify_reference.json.

Independent of whipple's numerics: only the generated matrix formulas
(`coefficients_in` of model/generated/{basic,augmented}.rs, transcribed
here as text) are shared. The characteristic polynomial is det(M s^2 + C s
+ K) expanded here; the crossings are found from the eigenvalues: the
candidate speeds are the positive real roots of E(V) and of
BCD - AD^2 - B^2 E (mpmath polyroots at 60 digits), and between them the
number of eigenvalues with positive real part is counted from the roots of
the quartic in s at 60 digits. A candidate where that count changes is a
crossing: real when E vanishes there, else oscillatory; stabilizing when
the count falls.
"""
import json
import re
from mpmath import mp, mpf, findroot, polyroots

mp.dps = 60

NAMES = ["m_r", "l_r", "h_r", "R_yy", "R_yz", "R_zz", "C_r", "a_r", "m_f", "l_f", "h_f", "F_yy", "F_yz",
         "F_zz", "C_f", "a_f", "c_w", "c_f", "lambda", "g"]
ADDITIONS = ["k_psi", "c_psi", "H_gf", "H_gr", "k_chi", "c_chi"]
BASE = {"m_r": "87", "l_r": "0.2931", "h_r": "0.8862", "R_yy": "9.9637", "R_yz": "-2.7517", "R_zz": "3.0362",
        "C_r": "0.12", "a_r": "0.3", "m_f": "7", "l_f": "-0.0686", "h_f": "0.55", "F_yy": "0.40942",
        "F_yz": "0.07956", "F_zz": "0.17227", "C_f": "0.28", "a_f": "0.35", "c_w": "1.02", "c_f": "0.0761",
        "lambda": "0.31416", "g": "9.81"}


def transcribe(path):
    """The body of `coefficients_in` as a Python function of p (a list)."""
    text = open(path).read()
    body = text[text.index("pub fn coefficients_in"):]
    body = body[body.index("{\n    let z") + 1:]
    body = body[:body.index("\n}\n")]
    body = body.replace("[[z; 2]; 2]", "[[z, z], [z, z]]")
    statements = []
    for stmt in body.split(";"):
        stmt = " ".join(stmt.split())
        if not stmt:
            continue
        stmt = re.sub(r"(\d+)usize", r"\1", stmt)
        stmt = re.sub(r"T::from\(([-0-9.]+)\)", r"mpf('\1')", stmt)
        stmt = stmt.replace("sin(", "mp.sin(").replace("cos(", "mp.cos(")
        if stmt.startswith("let "):
            statements.append("    " + stmt[4:])
        else:
            statements.append("    return " + stmt)
    source = "def f(p):\n" + "\n".join(statements) + "\n"
    scope = {"mp": mp, "mpf": mpf}
    exec(source, scope)
    return scope["f"]


BASIC = transcribe("model/generated/basic.rs")
AUGMENTED = transcribe("model/generated/augmented.rs")


def pmul(a, b):
    out = [mpf(0)] * (len(a) + len(b) - 1)
    for i, x in enumerate(a):
        for j, y in enumerate(b):
            out[i + j] += x * y
    return out


def padd(a, b, sign=1):
    n = max(len(a), len(b))
    a = a + [mpf(0)] * (n - len(a))
    b = b + [mpf(0)] * (n - len(b))
    return [x + sign * y for x, y in zip(a, b)]


def criteria(values):
    """A..E and Delta3 as polynomials in V (ascending), from the matrices."""
    p = [mpf(values[n]) for n in NAMES]
    if any(mpf(values.get(k, "0")) != 0 for k in ADDITIONS):
        p += [mpf(values.get(k, "0")) for k in ADDITIONS]
        matrices = AUGMENTED(p)[0]
    else:
        matrices = BASIC(p)[0]
    # entry(i, j) as a polynomial in s whose coefficients are polynomials in V.
    def entry(i, j):
        by_s = {}
        for m, power in ((0, 2), (1, 1), (2, 0)):
            by_s[power] = [matrices[m][k][i][j] for k in range(3)]
        return by_s
    def smul(x, y):
        out = {}
        for a, pa in x.items():
            for b, pb in y.items():
                out[a + b] = padd(out.get(a + b, [mpf(0)]), pmul(pa, pb))
        return out
    d = smul(entry(0, 0), entry(1, 1))
    for k, v in smul(entry(0, 1), entry(1, 0)).items():
        d[k] = padd(d.get(k, [mpf(0)]), v, -1)
    a = [d.get(4 - n, [mpf(0)]) for n in range(5)]  # A..E
    A, B, C, D, E = a
    delta3 = padd(padd(pmul(pmul(B, C), D), pmul(A, pmul(D, D)), -1), pmul(pmul(B, B), E), -1)
    return a, delta3


def peval(p, x):
    return sum(c * x ** k for k, c in enumerate(p))


def positive_roots(p):
    p = list(p)
    while p and p[-1] == 0:
        p.pop()
    while p and p[0] == 0:
        p.pop(0)
    if len(p) < 2:
        return []
    roots = polyroots(list(reversed(p)), maxsteps=500, extraprec=400)
    return sorted(r.real for r in roots if abs(r.imag) < mpf(10) ** -40 and r.real > 0)


def unstable(a, v):
    q = [peval(c, v) for c in a]
    while q and q[0] == 0:
        q.pop(0)
    roots = polyroots(q, maxsteps=500, extraprec=400)
    return sum(1 for r in roots if r.real > 0)


def structure(values):
    a, delta3 = criteria(values)
    candidates = sorted([(v, "real") for v in positive_roots(a[4])] +
                        [(v, "oscillatory") for v in positive_roots(delta3)])
    edges = [mpf(0)] + [c[0] for c in candidates]
    counts = []
    for i, low in enumerate(edges):
        high = edges[i + 1] if i + 1 < len(edges) else None
        v = (low + high) / 2 if high is not None else low * 2 + 1
        counts.append(unstable(a, v))
    crossings = []
    for i, (v, mode) in enumerate(candidates):
        change = counts[i + 1] - counts[i]
        if change == 0:
            continue
        crossings.append({"speed": mp.nstr(v, 30), "mode": mode,
                          "direction": "stabilizing" if change < 0 else "destabilizing"})
    intervals = []
    for i, c in enumerate(counts):
        if c == 0:
            low = edges[i]
            high = edges[i + 1] if i + 1 < len(edges) else None
            intervals.append([mp.nstr(low, 30), None if high is None else mp.nstr(high, 30)])
    return {"crossings": crossings, "stable_intervals": intervals,
            "gaps": [mp.nstr(edges[i + 1] - edges[i], 5) for i in range(len(edges) - 1)]}


def as_written(x):
    """The decimal a 17-digit rounding of x reads back as (Python's repr is
    the shortest round-trip decimal, as Rust's Display of f64)."""
    return repr(float(mp.nstr(x, 17)))


def tuned(name, degenerate, guess, extra=None):
    """`name` solved so that `degenerate` (of the design) vanishes."""
    values = dict(BASE, **(extra or {}))
    def f(t):
        v = dict(values)
        v[name] = t
        return degenerate(v)
    if isinstance(guess, tuple):
        return findroot(f, tuple(mpf(g) for g in guess), solver="anderson", tol=mpf(10) ** -55), values
    return findroot(f, mpf(guess), tol=mpf(10) ** -55), values


def with_value(values, name, t):
    v = dict(values)
    v[name] = t
    return v


def double_zero(v):
    # D and E vanish at one speed: e0 d3 = e2 d1 (E = e0 + e2 V^2, D = d1 V + d3 V^3).
    a, _ = criteria(v)
    e0, e2, d1, d3 = a[4][0], a[4][2], a[3][1], a[3][3]
    return e0 * d3 - e2 * d1


def weave_at_capsize(v):
    # The pair +-i w of the cubic where E = 0: BC - AD = 0 there.
    a, _ = criteria(v)
    x = -a[4][0] / a[4][2]
    B = a[1][1] * mp.sqrt(x)
    C = a[2][0] + a[2][2] * x
    D = (a[3][1] + a[3][3] * x) * mp.sqrt(x)
    return B * C - a[0][0] * D


def merging(v):
    # (4.7a) / V^2 = r0 + r2 x + r4 x^2 with a double root.
    _, d3 = criteria(v)
    r0, r2, r4 = d3[2], d3[4], d3[6]
    return r2 * r2 - 4 * r0 * r4


def weave_fold(v):
    # BCD - AD^2 - B^2 E with a double root: its value at the critical
    # point between 1 and 5 m/s where the two roots meet.
    _, d3 = criteria(v)
    d = [k * c for k, c in enumerate(d3)][1:]
    crit = min(positive_roots(d), key=lambda x: abs(x - mpf("2.8")))
    return peval(d3, crit)


CASES = [
    ("double zero eigenvalue", "l_r", double_zero, "0.02", None),
    ("weave and capsize at one speed", "h_f", weave_at_capsize, "0.55", None),
    ("two roots of (4.7a) merging (a real pair)", "c_f", merging, "0.0761", None),
    ("two oscillatory crossings merging, with additions", "k_chi", weave_fold, ("11", "14"), {"k_psi": "10"}),
]

if __name__ == "__main__":
    import sys
    out = []
    for label, name, f, guess, extra in CASES:
        try:
            t, values = tuned(name, f, guess, extra)
        except Exception as e:  # noqa: BLE001 - report which case did not converge
            print(label, "did not converge:", e, file=sys.stderr)
            continue
        for rel in ("-1e-13", "1e-13"):
            written = as_written(t * (1 + mpf(rel)))
            design = with_value(values, name, written)
            s = structure(design)
            print(label, rel, name, written, s, file=sys.stderr)
            out.append({"case": label, "parameter": name, "offset": rel, "values": design, **s})
    json.dump({"provenance": "model/tests/data/certify_reference.py, mpmath %s, mp.dps = 60" % __import__("mpmath").__version__,
               "designs": out}, open("model/tests/data/certify_reference.json", "w"), indent=1)
