//! Printers: plain text (read back by [`Context::parse`] to the same id),
//! LaTeX, and MathML presentation markup. All three share one layout of a
//! canonical expression: sums as signed terms, products as numerator and
//! denominator factors, `x^(1/2)` as a square root.

use super::arena::{Context, ExprId, Func, View};
use super::rational::Rational;

/// Operator precedence of a printed expression, to decide on parentheses.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum = 1,
    Product = 2,
    Power = 3,
    Atom = 4,
}

/// A product laid out as a signed coefficient over numerator and denominator factors.
struct Fraction {
    coeff_num: Rational,
    coeff_den: Rational,
    num: Vec<(ExprId, Rational)>,
    den: Vec<(ExprId, Rational)>,
}

impl Context {
    fn fraction(&self, e: ExprId) -> Fraction {
        let (c, factors) = self.split_coeff(e);
        let c = if c.is_negative() { c.neg() } else { c.clone() };
        let mut f = Fraction {
            coeff_num: Rational::from_big(c.numer(), 1.into()).expect("nonzero"),
            coeff_den: Rational::from_big(c.denom(), 1.into()).expect("nonzero"),
            num: Vec::new(),
            den: Vec::new(),
        };
        for &x in factors.as_slice() {
            let (b, n) = self.split_pow(x);
            if n.is_negative() {
                f.den.push((b, n.neg()));
            } else {
                f.num.push((b, n));
            }
        }
        f
    }

    /// Plain-text form in the parser's syntax.
    pub fn to_text(&self, e: ExprId) -> String {
        let mut s = String::new();
        self.text(e, &mut s);
        s
    }

    fn text(&self, e: ExprId, out: &mut String) {
        match self.view(e) {
            View::Add(ch) => {
                for (i, &t) in ch.iter().enumerate() {
                    let neg = self.leading_negative(t);
                    if i == 0 {
                        if neg {
                            out.push('-');
                        }
                    } else {
                        out.push_str(if neg { " - " } else { " + " });
                    }
                    self.text_term(t, out);
                }
            }
            _ => {
                if self.leading_negative(e) {
                    out.push('-');
                }
                self.text_term(e, out);
            }
        }
    }

    /// Prints `|e|` for a non-sum term.
    fn text_term(&self, e: ExprId, out: &mut String) {
        let f = self.fraction(e);
        let mut num_parts: Vec<String> = Vec::new();
        if !f.coeff_num.is_one() || f.num.is_empty() {
            num_parts.push(f.coeff_num.to_string());
        }
        for (b, n) in &f.num {
            num_parts.push(self.text_power(*b, n));
        }
        out.push_str(&num_parts.join("*"));
        let mut den_parts: Vec<String> = Vec::new();
        if !f.coeff_den.is_one() {
            den_parts.push(f.coeff_den.to_string());
        }
        for (b, n) in &f.den {
            den_parts.push(self.text_power(*b, n));
        }
        if !den_parts.is_empty() {
            out.push('/');
            if den_parts.len() > 1 {
                out.push('(');
                out.push_str(&den_parts.join("*"));
                out.push(')');
            } else {
                out.push_str(&den_parts[0]);
            }
        }
    }

    fn text_power(&self, b: ExprId, n: &Rational) -> String {
        let half = Rational::new(1, 2).expect("nonzero");
        if *n == half {
            return format!("sqrt({})", self.to_text(b));
        }
        let base = match self.view(b) {
            View::Sym(s) => self.symbol_name(s).to_owned(),
            View::Coord(c, k) => format!("{}{}", self.coord_name(c), "'".repeat(k as usize)),
            View::Fun(f, a) => {
                let name = if f == Func::Sin { "sin" } else { "cos" };
                format!("{name}({})", self.to_text(a))
            }
            _ => self.text_atom(b, Prec::Power),
        };
        if n.is_one() {
            base
        } else if n.is_integer() && !n.is_negative() {
            format!("{base}^{n}")
        } else {
            format!("{base}^({n})")
        }
    }

    /// Prints `e` so that it binds at least as tightly as `need`.
    fn text_atom(&self, e: ExprId, need: Prec) -> String {
        let s = self.to_text(e);
        if self.precedence(e) <= need && self.precedence(e) != Prec::Atom {
            format!("({s})")
        } else {
            s
        }
    }

    fn precedence(&self, e: ExprId) -> Prec {
        match self.view(e) {
            View::Add(_) => Prec::Sum,
            View::Num(r) if r.is_negative() || !r.is_integer() => Prec::Sum,
            View::Mul(_) => Prec::Product,
            View::Pow(_, n) if *n == Rational::new(1, 2).expect("nonzero") => Prec::Atom,
            View::Pow(..) => Prec::Power,
            _ => Prec::Atom,
        }
    }

    /// LaTeX form (for `\[ ... \]` display).
    pub fn to_latex(&self, e: ExprId) -> String {
        match self.view(e) {
            View::Add(ch) => {
                let mut out = String::new();
                for (i, &t) in ch.iter().enumerate() {
                    let neg = self.leading_negative(t);
                    if i == 0 {
                        if neg {
                            out.push('-');
                        }
                    } else {
                        out.push_str(if neg { " - " } else { " + " });
                    }
                    out.push_str(&self.latex_term(t));
                }
                out
            }
            _ => {
                let sign = if self.leading_negative(e) { "-" } else { "" };
                format!("{sign}{}", self.latex_term(e))
            }
        }
    }

    fn latex_term(&self, e: ExprId) -> String {
        let f = self.fraction(e);
        let join = |parts: Vec<String>| parts.join(" ");
        let mut num: Vec<String> = Vec::new();
        if !f.coeff_num.is_one() || f.num.is_empty() {
            num.push(f.coeff_num.to_string());
        }
        for (b, n) in &f.num {
            num.push(self.latex_power(*b, n));
        }
        let mut den: Vec<String> = Vec::new();
        if !f.coeff_den.is_one() {
            den.push(f.coeff_den.to_string());
        }
        for (b, n) in &f.den {
            den.push(self.latex_power(*b, n));
        }
        if den.is_empty() {
            join(num)
        } else {
            format!("\\frac{{{}}}{{{}}}", join(num), join(den))
        }
    }

    fn latex_power(&self, b: ExprId, n: &Rational) -> String {
        if *n == Rational::new(1, 2).expect("nonzero") {
            return format!("\\sqrt{{{}}}", self.to_latex(b));
        }
        let base = match self.view(b) {
            View::Sym(s) => {
                let name = self.symbol_name(s);
                self.latex_name(name)
                    .map_or_else(|| latex_name(name), str::to_owned)
            }
            View::Coord(..) => self.latex_coord(b),
            View::Fun(f, a) => {
                let name = if f == Func::Sin { "\\sin" } else { "\\cos" };
                if n.is_one() {
                    return format!("{name}{{\\left({}\\right)}}", self.to_latex(a));
                }
                return format!("{name}^{{{n}}}{{\\left({}\\right)}}", self.to_latex(a));
            }
            View::Num(r) if r.is_integer() && !r.is_negative() => r.to_string(),
            _ => format!("\\left({}\\right)", self.to_latex(b)),
        };
        if n.is_one() {
            base
        } else {
            format!("{base}^{{{n}}}")
        }
    }

    fn latex_coord(&self, e: ExprId) -> String {
        let View::Coord(c, k) = self.view(e) else {
            unreachable!("latex_coord is called on coordinates")
        };
        let n = latex_name(self.coord_name(c));
        match k {
            0 => n,
            1 => format!("\\dot{{{n}}}"),
            2 => format!("\\ddot{{{n}}}"),
            _ => format!("{n}^{{({k})}}"),
        }
    }

    /// MathML presentation markup (a complete `<math>` element).
    pub fn to_mathml(&self, e: ExprId) -> String {
        format!(
            "<math xmlns=\"http://www.w3.org/1998/Math/MathML\">{}</math>",
            self.mathml(e)
        )
    }

    fn mathml(&self, e: ExprId) -> String {
        let mut out = String::from("<mrow>");
        let terms = match self.view(e) {
            View::Add(ch) => ch.to_vec(),
            _ => vec![e],
        };
        for (i, &t) in terms.iter().enumerate() {
            let neg = self.leading_negative(t);
            if neg {
                out.push_str("<mo>&#x2212;</mo>");
            } else if i > 0 {
                out.push_str("<mo>+</mo>");
            }
            out.push_str(&self.mathml_term(t));
        }
        out.push_str("</mrow>");
        out
    }

    fn mathml_term(&self, e: ExprId) -> String {
        let f = self.fraction(e);
        let row =
            |parts: Vec<String>| -> String { format!("<mrow>{}</mrow>", parts.join("<mo>&#x2062;</mo>")) };
        let mut num: Vec<String> = Vec::new();
        if !f.coeff_num.is_one() || f.num.is_empty() {
            num.push(format!("<mn>{}</mn>", f.coeff_num));
        }
        for (b, n) in &f.num {
            num.push(self.mathml_power(*b, n));
        }
        let mut den: Vec<String> = Vec::new();
        if !f.coeff_den.is_one() {
            den.push(format!("<mn>{}</mn>", f.coeff_den));
        }
        for (b, n) in &f.den {
            den.push(self.mathml_power(*b, n));
        }
        if den.is_empty() {
            row(num)
        } else {
            format!("<mfrac>{}{}</mfrac>", row(num), row(den))
        }
    }

    fn mathml_power(&self, b: ExprId, n: &Rational) -> String {
        if *n == Rational::new(1, 2).expect("nonzero") {
            return format!("<msqrt>{}</msqrt>", self.mathml(b));
        }
        let base = match self.view(b) {
            View::Sym(s) => mathml_name(self.symbol_name(s)),
            View::Coord(c, k) => {
                let name = mathml_name(self.coord_name(c));
                match k {
                    0 => name,
                    1 => format!("<mover accent=\"true\">{name}<mo>&#x02D9;</mo></mover>"),
                    2 => format!("<mover accent=\"true\">{name}<mo>&#x00A8;</mo></mover>"),
                    _ => format!("<msup>{name}<mrow><mo>(</mo><mn>{k}</mn><mo>)</mo></mrow></msup>"),
                }
            }
            View::Fun(f, a) => {
                let name = if f == Func::Sin { "sin" } else { "cos" };
                format!(
                    "<mrow><mi>{name}</mi><mo>&#x2061;</mo><mrow><mo>(</mo>{}<mo>)</mo></mrow></mrow>",
                    self.mathml(a)
                )
            }
            View::Num(r) if r.is_integer() && !r.is_negative() => format!("<mn>{r}</mn>"),
            _ => format!("<mrow><mo>(</mo>{}<mo>)</mo></mrow>", self.mathml(b)),
        };
        if n.is_one() {
            base
        } else {
            format!("<msup>{base}<mn>{n}</mn></msup>")
        }
    }
}

const GREEK: [&str; 24] = [
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu",
    "nu", "xi", "omicron", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega",
];

fn greek_index(s: &str) -> Option<usize> {
    GREEK.iter().position(|g| *g == s)
}

/// `chi_r` -> `\chi_{r}`, `R_yy` -> `R_{yy}`.
fn latex_name(name: &str) -> String {
    let word = |w: &str| match greek_index(w) {
        Some(_) if w != "omicron" => format!("\\{w}"),
        _ => w.to_owned(),
    };
    match name.split_once('_') {
        Some((base, sub)) if !base.is_empty() && !sub.is_empty() => {
            let sub: Vec<String> = sub.split('_').map(word).collect();
            format!("{}_{{{}}}", word(base), sub.join(","))
        }
        _ => word(name),
    }
}

fn mathml_name(name: &str) -> String {
    let glyph = |w: &str| match greek_index(w) {
        Some(i) => {
            let mut c = 0x3B1 + i as u32;
            if c >= 0x3C2 {
                c += 1; // skip final sigma
            }
            format!("&#x{c:X};")
        }
        None => w.to_owned(),
    };
    match name.split_once('_') {
        Some((base, sub)) if !base.is_empty() && !sub.is_empty() => {
            let sub: Vec<String> = sub.split('_').map(glyph).collect();
            format!("<msub><mi>{}</mi><mi>{}</mi></msub>", glyph(base), sub.join(","))
        }
        _ => format!("<mi>{}</mi>", glyph(name)),
    }
}
