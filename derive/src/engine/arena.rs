//! The hash-consed expression arena and canonical construction.
//!
//! Invariant: every node's children have smaller ids than the node itself
//! (the node vector is in post-order), and a node is stored at most once, so
//! structurally equal expressions have equal [`ExprId`]s.
//!
//! Canonical form, established by the constructors:
//! - sums are n-ary, flattened, with like terms merged (`2*x + 3*x = 5*x`),
//!   terms sorted by [`Context::cmp`], the constant (if any) first, and a
//!   numeric factor distributed over a sum (`2*(x+y) = 2*x + 2*y`);
//! - products are n-ary, flattened, with equal bases merged into powers
//!   (`x*x^2 = x^3`), at most one leading rational coefficient (never `1`);
//! - powers have a rational exponent other than 0 and 1; an integer power of a
//!   product is distributed, `(b^e)^n = b^(e*n)` for integer `n`;
//! - `sin` and `cos` are odd and even: `sin(-x) = -sin(x)`, `cos(-x) = cos(x)`.

use super::rational::Rational;
use hashbrown::HashTable;
use rustc_hash::{FxHashMap, FxHasher};
use std::cmp::Ordering;
use std::hash::{Hash, Hasher};

/// A handle to an expression in a [`Context`]. Cheap to copy; equal ids mean
/// structurally equal (canonical) expressions.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct ExprId(u32);

impl ExprId {
    /// The position of this node in the arena (children before parents).
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// A parameter (a constant symbol such as `m_r` or `lambda`).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct SymbolId(u32);

/// A time-dependent coordinate `q(t)`.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct CoordId(u32);

/// The elementary functions the engine knows.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum Func {
    /// Sine.
    Sin,
    /// Cosine.
    Cos,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Node {
    Num(u32),
    Sym(SymbolId),
    Coord(CoordId, u32),
    Add(u32, u32),
    Mul(u32, u32),
    Pow(ExprId, u32),
    Fun(Func, ExprId),
}

/// A borrowed view of one node, for matching on the shape of an expression.
#[derive(Clone, Copy, Debug)]
pub enum View<'a> {
    /// A rational constant.
    Num(&'a Rational),
    /// A parameter.
    Sym(SymbolId),
    /// The `order`-th time derivative of a coordinate (`order == 0` is `q`).
    Coord(CoordId, u32),
    /// A canonical sum.
    Add(&'a [ExprId]),
    /// A canonical product.
    Mul(&'a [ExprId]),
    /// `base ^ exponent`.
    Pow(ExprId, &'a Rational),
    /// `sin(arg)` or `cos(arg)`.
    Fun(Func, ExprId),
}

/// The arena: owns every node, symbol and coordinate. There is no global
/// state; pass the context explicitly.
pub struct Context {
    nodes: Vec<Node>,
    pool: Vec<ExprId>,
    nums: Vec<Rational>,
    num_index: FxHashMap<Rational, u32>,
    table: HashTable<ExprId>,
    symbols: Vec<String>,
    coords: Vec<String>,
    names: FxHashMap<String, Name>,
    latex_names: FxHashMap<String, String>,
    pub(crate) caches: super::ops::Caches,
    zero: ExprId,
    one: ExprId,
}

/// What a name refers to in a context.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Name {
    /// A parameter.
    Symbol(SymbolId),
    /// A coordinate.
    Coordinate(CoordId),
}

#[derive(Clone, Copy)]
enum Key<'a> {
    Num(u32),
    Sym(SymbolId),
    Coord(CoordId, u32),
    Add(&'a [ExprId]),
    Mul(&'a [ExprId]),
    Pow(ExprId, u32),
    Fun(Func, ExprId),
}

fn hash_key(key: &Key) -> u64 {
    let mut h = FxHasher::default();
    match *key {
        Key::Num(n) => (0u8, n).hash(&mut h),
        Key::Sym(s) => (1u8, s).hash(&mut h),
        Key::Coord(c, k) => (2u8, c, k).hash(&mut h),
        Key::Add(ch) => (3u8, ch).hash(&mut h),
        Key::Mul(ch) => (4u8, ch).hash(&mut h),
        Key::Pow(b, e) => (5u8, b, e).hash(&mut h),
        Key::Fun(f, a) => (6u8, f, a).hash(&mut h),
    }
    h.finish()
}

impl Default for Context {
    fn default() -> Self {
        Self::new()
    }
}

impl Context {
    /// An empty context holding only the constants 0 and 1.
    pub fn new() -> Context {
        let mut ctx = Context {
            nodes: Vec::new(),
            pool: Vec::new(),
            nums: Vec::new(),
            num_index: FxHashMap::default(),
            table: HashTable::new(),
            symbols: Vec::new(),
            coords: Vec::new(),
            names: FxHashMap::default(),
            latex_names: FxHashMap::default(),
            caches: Default::default(),
            zero: ExprId(0),
            one: ExprId(0),
        };
        ctx.zero = ctx.num(Rational::ZERO);
        ctx.one = ctx.num(Rational::ONE);
        ctx
    }

    /// Number of distinct nodes stored.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the arena holds no nodes (never true: 0 and 1 always exist).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Approximate heap bytes used by the arena's own tables.
    pub fn heap_bytes(&self) -> usize {
        self.nodes.capacity() * std::mem::size_of::<Node>()
            + self.pool.capacity() * std::mem::size_of::<ExprId>()
            + self.table.capacity() * (std::mem::size_of::<ExprId>() + 1)
            + self.nums.capacity() * std::mem::size_of::<Rational>()
    }

    fn key_eq(a: &Key, b: &Key) -> bool {
        match (a, b) {
            (Key::Num(x), Key::Num(y)) => x == y,
            (Key::Sym(x), Key::Sym(y)) => x == y,
            (Key::Coord(x, i), Key::Coord(y, j)) => x == y && i == j,
            (Key::Add(x), Key::Add(y)) | (Key::Mul(x), Key::Mul(y)) => x == y,
            (Key::Pow(x, i), Key::Pow(y, j)) => x == y && i == j,
            (Key::Fun(f, x), Key::Fun(g, y)) => f == g && x == y,
            _ => false,
        }
    }

    fn intern(&mut self, key: Key) -> ExprId {
        let hash = hash_key(&key);
        let Context {
            nodes, pool, table, ..
        } = self;
        let found = table.find(hash, |&id| {
            let node = nodes[id.index()];
            let existing = match node {
                Node::Add(s, l) => Key::Add(&pool[s as usize..(s + l) as usize]),
                Node::Mul(s, l) => Key::Mul(&pool[s as usize..(s + l) as usize]),
                Node::Num(n) => Key::Num(n),
                Node::Sym(s) => Key::Sym(s),
                Node::Coord(c, k) => Key::Coord(c, k),
                Node::Pow(b, e) => Key::Pow(b, e),
                Node::Fun(f, a) => Key::Fun(f, a),
            };
            Self::key_eq(&existing, &key)
        });
        if let Some(&id) = found {
            return id;
        }
        let id = ExprId(nodes.len() as u32);
        let node = match key {
            Key::Num(n) => Node::Num(n),
            Key::Sym(s) => Node::Sym(s),
            Key::Coord(c, k) => Node::Coord(c, k),
            Key::Add(ch) | Key::Mul(ch) => {
                debug_assert!(ch.iter().all(|c| c.0 < id.0), "children precede parents");
                let start = pool.len() as u32;
                pool.extend_from_slice(ch);
                if matches!(key, Key::Add(_)) {
                    Node::Add(start, ch.len() as u32)
                } else {
                    Node::Mul(start, ch.len() as u32)
                }
            }
            Key::Pow(b, e) => {
                debug_assert!(b.0 < id.0, "children precede parents");
                Node::Pow(b, e)
            }
            Key::Fun(f, a) => {
                debug_assert!(a.0 < id.0, "children precede parents");
                Node::Fun(f, a)
            }
        };
        nodes.push(node);
        let Context {
            nodes, pool, table, ..
        } = self;
        table.insert_unique(hash, id, |&other| {
            let node = nodes[other.index()];
            let k = match node {
                Node::Add(s, l) => Key::Add(&pool[s as usize..(s + l) as usize]),
                Node::Mul(s, l) => Key::Mul(&pool[s as usize..(s + l) as usize]),
                Node::Num(n) => Key::Num(n),
                Node::Sym(s) => Key::Sym(s),
                Node::Coord(c, k) => Key::Coord(c, k),
                Node::Pow(b, e) => Key::Pow(b, e),
                Node::Fun(f, a) => Key::Fun(f, a),
            };
            hash_key(&k)
        });
        id
    }

    fn num_slot(&mut self, r: Rational) -> u32 {
        if let Some(&i) = self.num_index.get(&r) {
            return i;
        }
        let i = self.nums.len() as u32;
        self.nums.push(r.clone());
        self.num_index.insert(r, i);
        i
    }

    // ----- atoms -------------------------------------------------------------

    /// The rational constant `r`.
    pub fn num(&mut self, r: Rational) -> ExprId {
        let slot = self.num_slot(r);
        self.intern(Key::Num(slot))
    }

    /// The integer constant `n`.
    pub fn int(&mut self, n: i64) -> ExprId {
        self.num(Rational::integer(n))
    }

    /// The constant `num/den` (panics on a zero denominator, a programming error).
    pub fn frac(&mut self, num: i64, den: i64) -> ExprId {
        self.num(Rational::new(num, den).expect("frac: zero denominator"))
    }

    /// 0.
    pub fn zero(&self) -> ExprId {
        self.zero
    }

    /// 1.
    pub fn one(&self) -> ExprId {
        self.one
    }

    /// What `name` refers to, if it has been used.
    pub fn lookup(&self, name: &str) -> Option<Name> {
        self.names.get(name).copied()
    }

    /// The parameter called `name`, created on first use. Panics if the name
    /// already denotes a coordinate (use [`Context::try_symbol`] for input).
    pub fn symbol(&mut self, name: &str) -> ExprId {
        self.try_symbol(name).expect("name is a coordinate")
    }

    /// The parameter called `name`; `None` if the name denotes a coordinate.
    pub fn try_symbol(&mut self, name: &str) -> Option<ExprId> {
        let sym = match self.names.get(name) {
            Some(Name::Symbol(s)) => *s,
            Some(Name::Coordinate(_)) => return None,
            None => {
                let s = SymbolId(self.symbols.len() as u32);
                self.symbols.push(name.to_owned());
                self.names.insert(name.to_owned(), Name::Symbol(s));
                s
            }
        };
        Some(self.intern(Key::Sym(sym)))
    }

    /// Declares (or finds) the coordinate `name`. Panics if the name already
    /// denotes a parameter (use [`Context::try_coordinate`] for input).
    pub fn coordinate(&mut self, name: &str) -> CoordId {
        self.try_coordinate(name).expect("name is a parameter")
    }

    /// The coordinate called `name`; `None` if the name denotes a parameter.
    pub fn try_coordinate(&mut self, name: &str) -> Option<CoordId> {
        match self.names.get(name) {
            Some(Name::Coordinate(c)) => Some(*c),
            Some(Name::Symbol(_)) => None,
            None => {
                let c = CoordId(self.coords.len() as u32);
                self.coords.push(name.to_owned());
                self.names.insert(name.to_owned(), Name::Coordinate(c));
                Some(c)
            }
        }
    }

    /// The `order`-th time derivative of coordinate `c` as an expression.
    pub fn coord(&mut self, c: CoordId, order: u32) -> ExprId {
        self.intern(Key::Coord(c, order))
    }

    /// Sets how the LaTeX printer writes the parameter `name` (e.g. `F_ll` as
    /// `F'_{\lambda\lambda}`).
    pub fn set_latex_name(&mut self, name: &str, latex: &str) {
        self.latex_names.insert(name.to_owned(), latex.to_owned());
    }

    /// The LaTeX override of a parameter's name, if one was set.
    pub fn latex_name(&self, name: &str) -> Option<&str> {
        self.latex_names.get(name).map(String::as_str)
    }

    /// A parameter's name.
    pub fn symbol_name(&self, s: SymbolId) -> &str {
        &self.symbols[s.0 as usize]
    }

    /// A coordinate's name.
    pub fn coord_name(&self, c: CoordId) -> &str {
        &self.coords[c.0 as usize]
    }

    // ----- raw interning (callers guarantee canonical form) -----------------

    pub(crate) fn add_node(&mut self, terms: &[ExprId]) -> ExprId {
        self.intern(Key::Add(terms))
    }

    pub(crate) fn mul_node(&mut self, factors: &[ExprId]) -> ExprId {
        self.intern(Key::Mul(factors))
    }

    pub(crate) fn pow_node(&mut self, base: ExprId, exp: Rational) -> ExprId {
        let slot = self.num_slot(exp);
        self.intern(Key::Pow(base, slot))
    }

    pub(crate) fn fun_node(&mut self, f: Func, arg: ExprId) -> ExprId {
        self.intern(Key::Fun(f, arg))
    }

    // ----- inspection --------------------------------------------------------

    /// The shape of expression `e`.
    pub fn view(&self, e: ExprId) -> View<'_> {
        match self.nodes[e.index()] {
            Node::Num(n) => View::Num(&self.nums[n as usize]),
            Node::Sym(s) => View::Sym(s),
            Node::Coord(c, k) => View::Coord(c, k),
            Node::Add(s, l) => View::Add(&self.pool[s as usize..(s + l) as usize]),
            Node::Mul(s, l) => View::Mul(&self.pool[s as usize..(s + l) as usize]),
            Node::Pow(b, n) => View::Pow(b, &self.nums[n as usize]),
            Node::Fun(f, a) => View::Fun(f, a),
        }
    }

    /// The children of `e` (empty for atoms).
    pub fn children(&self, e: ExprId) -> Vec<ExprId> {
        match self.view(e) {
            View::Add(c) | View::Mul(c) => c.to_vec(),
            View::Pow(b, _) => vec![b],
            View::Fun(_, a) => vec![a],
            _ => Vec::new(),
        }
    }

    /// The rational value of `e` if it is a constant.
    pub fn as_num(&self, e: ExprId) -> Option<&Rational> {
        match self.view(e) {
            View::Num(r) => Some(r),
            _ => None,
        }
    }

    /// Whether `e` is the constant 0.
    pub fn is_zero(&self, e: ExprId) -> bool {
        e == self.zero
    }

    /// Splits a term into its rational coefficient and the remaining factors.
    pub fn split_coeff(&self, e: ExprId) -> (&Rational, Factors<'_>) {
        match self.nodes[e.index()] {
            Node::Num(n) => (&self.nums[n as usize], Factors::Slice(&[])),
            Node::Mul(s, l) => {
                let ch = &self.pool[s as usize..(s + l) as usize];
                match self.nodes[ch[0].index()] {
                    Node::Num(n) => (&self.nums[n as usize], Factors::Slice(&ch[1..])),
                    _ => (&ONE, Factors::Slice(ch)),
                }
            }
            _ => (&ONE, Factors::One(e)),
        }
    }

    /// Splits a factor into base and exponent (`x` is `x^1`).
    pub fn split_pow(&self, e: ExprId) -> (ExprId, Rational) {
        match self.nodes[e.index()] {
            Node::Pow(b, n) => (b, self.nums[n as usize].clone()),
            _ => (e, Rational::ONE),
        }
    }

    // ----- the total order ---------------------------------------------------

    /// The canonical total order: terms compare by their non-numeric factors
    /// (lexicographically by base, then exponent), then by coefficient.
    pub fn cmp(&self, a: ExprId, b: ExprId) -> Ordering {
        if a == b {
            return Ordering::Equal;
        }
        let (ca, fa) = self.split_coeff(a);
        let (cb, fb) = self.split_coeff(b);
        self.cmp_factor_lists(fa.as_slice(), fb.as_slice())
            .then_with(|| ca.cmp(cb))
    }

    fn cmp_factor_lists(&self, fa: &[ExprId], fb: &[ExprId]) -> Ordering {
        for (x, y) in fa.iter().zip(fb) {
            if x == y {
                continue;
            }
            let (bx, ex) = self.split_pow(*x);
            let (by, ey) = self.split_pow(*y);
            let o = self.cmp_base(bx, by).then_with(|| ex.cmp(&ey));
            if o != Ordering::Equal {
                return o;
            }
        }
        fa.len().cmp(&fb.len())
    }

    fn rank(&self, e: ExprId) -> u8 {
        match self.nodes[e.index()] {
            Node::Num(_) => 0,
            Node::Sym(_) => 1,
            Node::Coord(..) => 2,
            Node::Fun(Func::Sin, _) => 3,
            Node::Fun(Func::Cos, _) => 4,
            Node::Add(..) => 5,
            Node::Mul(..) => 6,
            Node::Pow(..) => 7,
        }
    }

    /// Order of bases inside a product.
    pub(crate) fn cmp_base(&self, a: ExprId, b: ExprId) -> Ordering {
        if a == b {
            return Ordering::Equal;
        }
        let r = self.rank(a).cmp(&self.rank(b));
        if r != Ordering::Equal {
            return r;
        }
        match (self.view(a), self.view(b)) {
            (View::Num(x), View::Num(y)) => x.cmp(y),
            (View::Sym(x), View::Sym(y)) => self.symbol_name(x).cmp(self.symbol_name(y)).then(x.cmp(&y)),
            (View::Coord(x, i), View::Coord(y, j)) => self
                .coord_name(x)
                .cmp(self.coord_name(y))
                .then(x.cmp(&y))
                .then(i.cmp(&j)),
            (View::Fun(_, x), View::Fun(_, y)) => self.cmp(x, y),
            (View::Add(x), View::Add(y)) | (View::Mul(x), View::Mul(y)) => {
                for (p, q) in x.iter().zip(y) {
                    let o = self.cmp(*p, *q);
                    if o != Ordering::Equal {
                        return o;
                    }
                }
                x.len().cmp(&y.len())
            }
            (View::Pow(x, e), View::Pow(y, f)) => self.cmp_base(x, y).then_with(|| e.cmp(f)),
            _ => unreachable!("equal ranks have equal shapes"),
        }
    }
}

static ONE: Rational = Rational::ONE;

/// The non-numeric factors of a term: a slice of a product, or the term itself.
#[derive(Clone, Copy, Debug)]
pub enum Factors<'a> {
    /// Factors stored in the arena.
    Slice(&'a [ExprId]),
    /// A term that is not a product is its own single factor.
    One(ExprId),
}

impl Factors<'_> {
    /// The factors as a slice.
    pub fn as_slice(&self) -> &[ExprId] {
        match self {
            Factors::Slice(s) => s,
            Factors::One(e) => std::slice::from_ref(e),
        }
    }
}
