//! Worked examples of the engine, one line each: `check!(input => expected)`
//! parses both sides in one context and asserts equal ids after the stated
//! operation.

use whipple_derivation::engine::{Context, Orders, Scale, Series};

/// `check!(ctx, op, "input" => "expected")` with `op` one of `id`, `expand`,
/// `simplify`, or `d(var)`.
macro_rules! check {
    ($ctx:ident, id, $a:expr => $b:expr) => {{
        let a = $ctx.parse($a).unwrap();
        let b = $ctx.parse($b).unwrap();
        assert_eq!(a, b, "{} => {} (got {})", $a, $b, $ctx.to_text(a));
    }};
    ($ctx:ident, expand, $a:expr => $b:expr) => {{
        let a = $ctx.parse($a).unwrap();
        let a = $ctx.expand(a);
        let b = $ctx.parse($b).unwrap();
        assert_eq!(a, b, "{} => {} (got {})", $a, $b, $ctx.to_text(a));
    }};
    ($ctx:ident, simplify, $a:expr => $b:expr) => {{
        let a = $ctx.parse($a).unwrap();
        let a = $ctx.simplify(a);
        let b = $ctx.parse($b).unwrap();
        let b = $ctx.simplify(b);
        assert_eq!(a, b, "{} => {} (got {})", $a, $b, $ctx.to_text(a));
    }};
    ($ctx:ident, d($v:expr), $a:expr => $b:expr) => {{
        let a = $ctx.parse($a).unwrap();
        let v = $ctx.parse($v).unwrap();
        let d = $ctx.diff(a, v);
        let d = $ctx.expand(d);
        let b = $ctx.parse($b).unwrap();
        let b = $ctx.expand(b);
        assert_eq!(d, b, "d({}, {}) => {} (got {})", $a, $v, $b, $ctx.to_text(d));
    }};
}

#[test]
fn canonical_forms() {
    let mut c = Context::new();
    check!(c, id, "x + y" => "y + x");
    check!(c, id, "2*x + 3*x" => "5*x");
    check!(c, id, "x*x^2" => "x^3");
    check!(c, id, "x - x" => "0");
    check!(c, id, "x + y - (x + y)" => "0");
    check!(c, id, "2*(x + y)" => "2*x + 2*y");
    check!(c, id, "(x*y)^2" => "x^2*y^2");
    check!(c, id, "(x^2)^3" => "x^6");
    check!(c, id, "sqrt(x)*sqrt(x)" => "x");
    check!(c, id, "sqrt(9/4)" => "3/2");
    check!(c, id, "sqrt(5)*sqrt(5)*sqrt(5)" => "5*sqrt(5)");
    check!(c, id, "5^(-1/2)" => "sqrt(5)/5");
    check!(c, id, "0.6*x" => "3/5*x");
    check!(c, id, "x/x" => "1");
    check!(c, id, "sin(-x)" => "-sin(x)");
    check!(c, id, "cos(-x)" => "cos(x)");
    check!(c, id, "sin(0)" => "0");
    check!(c, id, "dot(q)" => "q'");
    check!(c, id, "dot(q*q)" => "2*q*q'");
    check!(c, id, "1/(a*b)" => "a^-1*b^(-1)");
}

#[test]
fn expansion() {
    let mut c = Context::new();
    check!(c, expand, "(x + 1)^2" => "x^2 + 2*x + 1");
    check!(c, expand, "(a + b)*(a - b)" => "a^2 - b^2");
    check!(c, expand, "x*(y + z) - x*y" => "x*z");
    check!(c, expand, "(a + b)^3 - (a^3 + 3*a^2*b + 3*a*b^2 + b^3)" => "0");
}

#[test]
fn trigonometric_normal_form() {
    let mut c = Context::new();
    check!(c, simplify, "sin(2*a) - 2*sin(a)*cos(a)" => "0");
    check!(c, simplify, "sin(lambda)^2 + cos(lambda)^2" => "1");
    check!(c, simplify, "cos(2*a)" => "cos(a)^2 - sin(a)^2");
    check!(c, simplify, "sin(a + b)" => "sin(a)*cos(b) + cos(a)*sin(b)");
    check!(c, simplify, "sin(a)^3 + sin(a)*cos(a)^2" => "sin(a)");
}

#[test]
fn derivatives() {
    let mut c = Context::new();
    check!(c, d("x"), "x*x" => "2*x");
    check!(c, d("x"), "sin(x^2)" => "2*x*cos(x^2)");
    check!(c, d("x"), "sqrt(x)" => "1/(2*sqrt(x))");
    check!(c, d("q'"), "q'^2*q" => "2*q'*q");
    check!(c, d("a"), "1/(a + b)" => "-1/(a + b)^2");
    let e = c.parse("sin(q)*p'").unwrap();
    let d = c.dt(e);
    check_eq(&mut c, d, "cos(q)*q'*p' + sin(q)*p''");
}

fn check_eq(c: &mut Context, got: whipple_derivation::engine::ExprId, want: &str) {
    let w = c.parse(want).unwrap();
    assert_eq!(c.expand(got), c.expand(w), "got {}", c.to_text(got));
}

fn small_orders(c: &mut Context, names: &[&str]) -> Orders {
    let mut o = Orders::new();
    for n in names {
        let q = c.coordinate(n);
        o.coordinate(q, Scale::Small);
    }
    o
}

#[test]
fn implicit_solve_to_third_order() {
    let mut c = Context::new();
    let orders = small_orders(&mut c, &["x", "y"]);
    let mut s = Series::new(orders);
    let f = c.parse("y + x*y + x^2").unwrap();
    let y = c.parse("y").unwrap();
    let sol = s.solve_implicit(&mut c, f, y, 3).unwrap();
    check_eq(&mut c, sol, "-x^2 + x^3");
}

#[test]
fn three_small_rotations_to_second_order() {
    // Rz(a) Ry(b) Rx(c) about small angles, to second order, against the
    // product of the second-order expansions written by hand.
    let mut c = Context::new();
    let orders = small_orders(&mut c, &["a", "b", "cc"]);
    let mut s = Series::new(orders);
    let e = c.parse("cos(a)*cos(b)*cos(cc) + sin(a)*sin(b)*sin(cc)").unwrap();
    let got = s.expand(&mut c, e, 2).unwrap();
    check_eq(&mut c, got, "1 - a^2/2 - b^2/2 - cc^2/2");
    let e = c.parse("sin(a)*cos(b) + sqrt(1 + b)*b - 1/(1 + a)").unwrap();
    let got = s.expand(&mut c, e, 2).unwrap();
    check_eq(&mut c, got, "a + b + b^2/2 - 1 + a - a^2");
}

#[test]
fn printers_round_trip_and_render() {
    let mut c = Context::new();
    for src in [
        "-x + 3/4*y^2/(a*b)",
        "sqrt(m_r)*sin(lambda)^2",
        "2*chi_r''*psi'/(c_w + c_f)^3",
    ] {
        let e = c.parse(src).unwrap();
        let text = c.to_text(e);
        assert_eq!(c.parse(&text).unwrap(), e, "{src} printed as {text}");
    }
    let e = c.parse("chi_r'*sin(lambda)/c_w").unwrap();
    assert_eq!(
        c.to_latex(e),
        "\\frac{\\dot{\\chi_{r}} \\sin{\\left(\\lambda\\right)}}{c_{w}}"
    );
    assert!(c.to_mathml(e).starts_with("<math"));
}

#[test]
fn parse_errors_name_the_position() {
    let mut c = Context::new();
    let err = c.parse("x + * y").unwrap_err();
    assert_eq!(err.position, 4);
    let err = c.parse("x^y").unwrap_err();
    assert_eq!(err.position, 2);
    let err = c.parse("1/0").unwrap_err();
    assert_eq!(err.position, 2);
    let err = c.parse("foo(x)").unwrap_err();
    assert_eq!(err.position, 0);
    let err = c.parse("(x + 1").unwrap_err();
    assert_eq!(err.position, 6);
    c.parse("m").unwrap();
    assert!(c.parse("m'").is_err());
}

#[test]
fn number_literals_are_capped_in_length() {
    // Converting a literal is quadratic in its digits: a megabyte of them
    // took over 20 s before the cap; now it is refused at once.
    let mut c = Context::new();
    let huge = "7".repeat(1_000_000);
    let start = std::time::Instant::now();
    let err = c.parse(&format!("x + {huge}")).unwrap_err();
    assert!(start.elapsed().as_secs_f64() < 1.0, "{:?}", start.elapsed());
    assert_eq!(err.position, 4);
    assert!(err.expected.contains("at most 400 digits"), "{err}");
    assert!(err.to_string().len() < 200, "the message echoes the literal");
    let fraction = format!("0.{}", "1".repeat(401));
    assert!(c.parse(&fraction).is_err());
    c.parse(&format!("{}e-300", "1".repeat(400))).unwrap();
}

#[test]
fn merged_square_roots_of_a_sum_are_normalised() {
    // Found by the randomized parser run: sqrt(s)*sqrt(s) is the sum s, and
    // as a factor it must take the same canonical form as s written out.
    let mut c = Context::new();
    check!(c, id, "sqrt(2 + (m/4)^2)*sqrt(2 + (m/4)^2)*m/(1 + y^2)" => "m*(2 + m^2/16)/(1 + y^2)");
    let e = c.parse("sqrt(2 + (m/4)^2)*(sqrt(2 + (m/4)^2)*m)").unwrap();
    let text = c.to_text(e);
    assert_eq!(c.parse(&text).unwrap(), e, "{text}");
}

#[test]
fn fractions_compare_after_clearing_denominators() {
    let mut ctx = Context::new();
    let a = ctx.parse("x/(x + y) + y/(x + y)").unwrap();
    let one = ctx.one();
    // Expansion alone keeps 1/(x + y) as a factor...
    assert!(!ctx.equal_simplified(a, one));
    // ...clearing it proves the identity.
    assert!(ctx.equal_fractions(a, one));
    let b = ctx
        .parse("m*(z - (m*z + n*w)/(m + n))^2 + n*(w - (m*z + n*w)/(m + n))^2")
        .unwrap();
    let c = ctx.parse("m*n*(z - w)^2/(m + n)").unwrap();
    assert!(ctx.equal_fractions(b, c));
    let d = ctx.parse("sin(t)/cos(t) * cos(t)^2").unwrap();
    let e = ctx.parse("sin(t)*cos(t) + x/(x+y)").unwrap();
    assert!(!ctx.equal_fractions(d, e));
}

#[test]
fn identifiers_and_top_level_terms_carry_positions() {
    use whipple_derivation::engine::{identifiers, top_level_terms};
    let src = "a*sin(lambda) - (b + c)^2/d + 2e-3*x'' - dot(q)";
    let names: Vec<(usize, &str)> = identifiers(src).unwrap();
    assert_eq!(
        names,
        [
            (0, "a"),
            (6, "lambda"),
            (17, "b"),
            (21, "c"),
            (26, "d"),
            (35, "x"),
            (45, "q")
        ]
    );
    let terms: Vec<&str> = top_level_terms(src)
        .unwrap()
        .into_iter()
        .map(|r| &src[r])
        .collect();
    assert_eq!(
        terms,
        ["a*sin(lambda)", "- (b + c)^2/d", "+ 2e-3*x''", "- dot(q)"]
    );
    assert_eq!(top_level_terms("-a^-2 - b").unwrap(), [0..5, 6..9]);
    assert!(identifiers("a $ b").is_err());
}

#[test]
fn expanded_size_bounds_share_common_denominators() {
    let mut ctx = Context::new();
    let mut terms = |text: &str| {
        let e = ctx.parse(text).unwrap();
        ctx.expanded_size_bound(e, &|_| None).terms()
    };
    // a + b over w: two terms above, one below.
    assert_eq!(terms("a/w + b/w"), 3.0);
    // (a + b)^2 has three terms (its support: the monomials of degree 2 in a, b).
    assert_eq!(terms("(a + b)^2"), 4.0);
    // Different denominators multiply: (a y + b x)/(x y).
    assert_eq!(terms("a/x + b/y"), 3.0);
    // The highest power of a shared factor: (a (x + y) + b)/(x + y)^2.
    assert_eq!(terms("a/(x + y) + b/(x + y)^2"), 3.0 + 4.0);
    // An identity raised to the 16th: far too large to expand.
    assert!(terms("((a + b)/(c + d) + (c + d)/(a + b))^16") > 1e9);
}

/// The number of terms `text` expands to, and the bound's estimate of it.
fn expanded_and_estimated(ctx: &mut Context, text: &str) -> (usize, f64) {
    let e = ctx.parse(text).unwrap();
    let estimate = ctx.expanded_size_bound(e, &|_| None).numerator;
    let x = ctx.expand(e);
    (ctx.terms(x).len(), estimate)
}

#[test]
fn the_size_estimate_is_what_expansion_produces_for_powers_of_sums() {
    let mut ctx = Context::new();
    // (h + a + b)^k: every monomial of degree k in three atoms, C(k + 2, 2).
    for k in [1, 2, 3, 7, 20, 40] {
        let (actual, estimate) = expanded_and_estimated(&mut ctx, &format!("(h + a + b)^{k}"));
        assert_eq!(actual, (k + 1) * (k + 2) / 2, "k = {k}");
        assert_eq!(estimate, actual as f64, "k = {k}");
    }
    // The case of the issue, not expanded here: 80,601 terms, not 3^400.
    let e = ctx.parse("(h + a + b)^400").unwrap();
    assert_eq!(ctx.expanded_size_bound(e, &|_| None).numerator, 80_601.0);
    // Mixed degrees: (1 + a + b)^k has every monomial of degree <= k.
    for k in [2, 5, 11] {
        let (actual, estimate) = expanded_and_estimated(&mut ctx, &format!("(1 + a + b)^{k}"));
        assert_eq!(estimate, actual as f64, "k = {k}");
    }
    // A product of sums in distinct atoms: the product rule is exact.
    let (actual, estimate) = expanded_and_estimated(&mut ctx, "(a + b)*(c + d + e)*(f + g)");
    assert_eq!((actual, estimate), (12, 12.0));
}

#[test]
fn the_size_estimate_bounds_random_expansions_from_above() {
    // A deterministic stream of random polynomials: sums of products of
    // powers of sums in a few atoms, with numbers.
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = |n: u64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state % n
    };
    let atoms = ["a", "b", "c", "d"];
    let mut ctx = Context::new();
    for case in 0..300 {
        let sum = |next: &mut dyn FnMut(u64) -> u64| -> String {
            let n = 1 + next(3);
            let terms: Vec<String> = (0..n)
                .map(|_| match next(4) {
                    0 => format!("{}", 1 + next(5)),
                    _ => atoms[next(4) as usize].to_string(),
                })
                .collect();
            format!("({})", terms.join(" + "))
        };
        let factors: Vec<String> = (0..1 + next(3))
            .map(|_| format!("{}^{}", sum(&mut next), 1 + next(4)))
            .collect();
        let text = format!("{} + {}", factors.join("*"), sum(&mut next));
        let (actual, estimate) = expanded_and_estimated(&mut ctx, &text);
        assert!(
            estimate >= actual as f64,
            "case {case}: {text}: {estimate} < {actual}"
        );
        // Realistic, not only an upper bound: within a small factor.
        assert!(
            estimate <= 4.0 * actual.max(1) as f64 + 4.0,
            "case {case}: {text}: {estimate} vs {actual}"
        );
    }
}

#[test]
fn the_work_estimate_grows_as_repeated_squaring_does() {
    let mut ctx = Context::new();
    let work = |ctx: &mut Context, text: &str| {
        let e = ctx.parse(text).unwrap();
        ctx.expanded_size_bound(e, &|_| None).products
    };
    // Expansion starts from 1 and multiplies in (1 by a sum of n is n products).
    // (a + b)^2: squaring the two terms (4), then 1 by the square's 3 terms.
    assert_eq!(work(&mut ctx, "(a + b)^2"), 7.0);
    // (a + b)^3: 1 by the base (2), squaring (4), the base by the square (2*3).
    assert_eq!(work(&mut ctx, "(a + b)^3"), 12.0);
    // A product of three sums: 1*2, 2*2, then the partial product's 4 by 2.
    assert_eq!(work(&mut ctx, "(a + b)*(c + d)*(e + f)"), 14.0);
    // The (h + a + b)^400: few terms but 10^8 products or more.
    assert!(work(&mut ctx, "(h + a + b)^400") > 1e8);
}
