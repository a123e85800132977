//! Polynomials in the three world coordinates, of total degree at most [`MAX_DEGREE`], and the
//! univariate tools the exact-root solver needs.

use crate::eval::library::BINOM;
use glam::DVec3;
use std::collections::BTreeMap;

pub const MAX_DEGREE: u32 = 8;

/// The most coefficients a polynomial in one variable of degree at most [`MAX_DEGREE`] has.
pub const MAX_COEFFICIENTS: usize = MAX_DEGREE as usize + 1;

/// A polynomial in x, y, z: exponent triple → coefficient (no zero coefficients stored).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Poly {
    terms: BTreeMap<[u8; 3], f64>,
}

impl Poly {
    pub fn constant(c: f64) -> Poly {
        let mut p = Poly::default();
        p.add_term([0, 0, 0], c);
        p
    }

    /// The coordinate `axis` (0, 1, 2).
    pub fn var(axis: usize) -> Poly {
        let mut e = [0u8; 3];
        e[axis] = 1;
        let mut p = Poly::default();
        p.add_term(e, 1.0);
        p
    }

    fn add_term(&mut self, e: [u8; 3], c: f64) {
        if c == 0.0 {
            return;
        }
        let v = self.terms.entry(e).or_insert(0.0);
        *v += c;
        if *v == 0.0 {
            self.terms.remove(&e);
        }
    }

    pub fn degree(&self) -> u32 {
        self.terms
            .keys()
            .map(|e| u32::from(e[0]) + u32::from(e[1]) + u32::from(e[2]))
            .max()
            .unwrap_or(0)
    }

    /// The value if the polynomial is a constant.
    pub fn as_constant(&self) -> Option<f64> {
        match self.terms.len() {
            0 => Some(0.0),
            1 => self.terms.get(&[0, 0, 0]).copied(),
            _ => None,
        }
    }

    pub fn add(&self, o: &Poly) -> Poly {
        let mut p = self.clone();
        for (e, c) in &o.terms {
            p.add_term(*e, *c);
        }
        p
    }

    pub fn scale(&self, k: f64) -> Poly {
        let mut p = Poly::default();
        for (e, c) in &self.terms {
            p.add_term(*e, c * k);
        }
        p
    }

    pub fn sub(&self, o: &Poly) -> Poly {
        self.add(&o.scale(-1.0))
    }

    /// The product, or `None` past [`MAX_DEGREE`].
    pub fn mul(&self, o: &Poly) -> Option<Poly> {
        if self.degree() + o.degree() > MAX_DEGREE {
            return None;
        }
        let mut p = Poly::default();
        for (a, ca) in &self.terms {
            for (b, cb) in &o.terms {
                p.add_term([a[0] + b[0], a[1] + b[1], a[2] + b[2]], ca * cb);
            }
        }
        Some(p)
    }

    pub fn square(&self) -> Option<Poly> {
        self.mul(self)
    }

    pub fn eval(&self, p: DVec3) -> f64 {
        let mut pw = [[1.0f64; 9]; 3];
        for axis in 0..3 {
            for k in 1..9 {
                pw[axis][k] = pw[axis][k - 1] * p[axis];
            }
        }
        self.terms
            .iter()
            .map(|(e, c)| c * pw[0][e[0] as usize] * pw[1][e[1] as usize] * pw[2][e[2] as usize])
            .sum()
    }

    /// The same polynomial in coordinates relative to `c`: Q(q) = P(c + q).
    pub fn shifted(&self, c: DVec3) -> Poly {
        let axes: Vec<Poly> = (0..3)
            .map(|i| Poly::var(i).add(&Poly::constant(c[i])))
            .collect();
        let mut out = Poly::default();
        for (e, k) in &self.terms {
            let mut t = Poly::constant(*k);
            for axis in 0..3 {
                for _ in 0..e[axis] {
                    // Degrees never grow: the shifted term has the same total degree.
                    t = t
                        .mul(&axes[axis])
                        .expect("same degree as the original term");
                }
            }
            out = out.add(&t);
        }
        out
    }

    pub fn terms(&self) -> impl Iterator<Item = ([u8; 3], f64)> + '_ {
        self.terms.iter().map(|(e, c)| (*e, *c))
    }
}

/// Where a polynomial may be `>= 0` within a box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Reach {
    /// Nowhere in the box: negative throughout.
    Nowhere,
    /// Only inside this box (a little larger than the cells that may hold `P >= 0`).
    Within(crate::scene::Aabb),
    /// Not bounded (yet): anywhere.
    Anywhere,
}

/// Bisection steps per face of [`reach`]'s box, and rounds over the six faces.
const REACH_STEPS: u32 = 14;
const REACH_ROUNDS: usize = 2;

/// Whether `p` may be `>= 0` somewhere in the box `a..b`: the polynomial's Taylor form about the box's
/// centre (each monomial of the shifted polynomial ranges over `[0, M]` or `[-M, M]`), so a quadric is
/// bounded tightly, not with the dependency error of naive interval arithmetic.
fn may_reach(p: &Poly, a: DVec3, b: DVec3) -> bool {
    let (c, h) = ((a + b) * 0.5, (b - a) * 0.5);
    // The shifted polynomial's coefficients, dense over the exponents it can have (each at most the
    // highest of its axis): a shift by the binomial theorem, without the maps `Poly::shifted`
    // allocates. A quadric has 27 of them.
    let mut top = [0usize; 3];
    for (e, _) in p.terms() {
        for axis in 0..3 {
            top[axis] = top[axis].max(usize::from(e[axis]));
        }
    }
    let (ny, nz) = (top[1] + 1, top[2] + 1);
    let mut q = vec![0.0f64; (top[0] + 1) * ny * nz];
    let binom = |n: u8, k: u8| -> f64 {
        (0..k).fold(1.0, |acc, i| acc * f64::from(n - i) / f64::from(i + 1))
    };
    for (e, k) in p.terms() {
        for i in 0..=e[0] {
            let fx = k * binom(e[0], i) * c.x.powi((e[0] - i).into());
            for j in 0..=e[1] {
                let fy = fx * binom(e[1], j) * c.y.powi((e[1] - j).into());
                for l in 0..=e[2] {
                    let f = fy * binom(e[2], l) * c.z.powi((e[2] - l).into());
                    q[(usize::from(i) * ny + usize::from(j)) * nz + usize::from(l)] += f;
                }
            }
        }
    }
    // A quadratic in one coordinate, `a q² + b q` over [-h, h], is bounded exactly (at an end or the
    // vertex): the Taylor form's `|b| h` there is what made a sphere's box span the whole scene when
    // a face's slab is centred far from the sphere. Every other monomial gets the Taylor bound.
    let at = |e: [usize; 3]| q[(e[0] * ny + e[1]) * nz + e[2]];
    let mut pure = [false; 3];
    let (mut upper, mut scale) = (q[0], q[0].abs());
    for axis in 0..3 {
        if top[axis] > 2 {
            continue;
        }
        pure[axis] = true;
        let unit = |k: usize| {
            let mut e = [0; 3];
            e[axis] = k;
            e
        };
        let (a, b) = (
            if top[axis] == 2 { at(unit(2)) } else { 0.0 },
            if top[axis] >= 1 { at(unit(1)) } else { 0.0 },
        );
        let w = h[axis];
        let f = |t: f64| a * t * t + b * t;
        let mut m = f(-w).max(f(w));
        if a < 0.0 {
            let v = -b / (2.0 * a);
            if v.abs() <= w {
                m = m.max(f(v));
            }
        }
        upper += m;
        scale += a.abs() * w * w + b.abs() * w;
    }
    for (idx, &k) in q.iter().enumerate().skip(1) {
        if k == 0.0 {
            continue;
        }
        let e = [idx / (ny * nz), idx / nz % ny, idx % nz];
        let one_axis = (0..3).find(|&i| e.iter().enumerate().all(|(j, x)| j == i || *x == 0));
        if one_axis.is_some_and(|i| pure[i]) {
            continue;
        }
        let m = k.abs() * h.x.powi(e[0] as i32) * h.y.powi(e[1] as i32) * h.z.powi(e[2] as i32);
        let even = e.iter().all(|x| x % 2 == 0);
        upper += if even && k < 0.0 { 0.0 } else { m };
        scale += m;
    }
    // Rounding in the shift and the sum is far below this margin.
    upper >= -1e-9 * scale.max(1e-300)
}

/// Where `p` may be `>= 0` within `within`: the box with each face moved in, by bisection, as far as
/// the slab it sweeps is proven negative ([`may_reach`]). The exact-root solver skips a leaf on rays
/// that miss its box.
pub fn reach(p: &Poly, within: &crate::scene::Aabb) -> Reach {
    match within.shrunk(REACH_ROUNDS, REACH_STEPS, |a, b| may_reach(p, a, b)) {
        Some(b) => Reach::Within(b),
        None => Reach::Nowhere,
    }
}

/// The Chebyshev points `cos(π(j+½)/(n+1))` of [-1, 1], j = 0..=n.
pub fn chebyshev_nodes(n: usize) -> Vec<f64> {
    (0..=n)
        .map(|j| (std::f64::consts::PI * (j as f64 + 0.5) / (n as f64 + 1.0)).cos())
        .collect()
}

/// Monomial coefficients (`c[k]` multiplies `s^k`) of the degree-`n` polynomial through the values at the
/// `n + 1` Chebyshev points. Interpolating there is well conditioned, so the restriction of a leaf to a ray
/// is exact to rounding without expanding it symbolically.
pub fn interpolate(values: &[f64]) -> Vec<f64> {
    let n = values.len() - 1;
    let m = (n + 1) as f64;
    // Chebyshev coefficients by the discrete cosine transform.
    let mut cheb = vec![0.0; n + 1];
    for (k, ck) in cheb.iter_mut().enumerate() {
        let mut s = 0.0;
        for (j, v) in values.iter().enumerate() {
            s += v * (std::f64::consts::PI * k as f64 * (j as f64 + 0.5) / m).cos();
        }
        *ck = s * 2.0 / m;
    }
    cheb[0] *= 0.5;
    // T_k in the monomial basis, by T_{k+1} = 2 s T_k - T_{k-1}.
    let mut out = vec![0.0; n + 1];
    let mut t_prev = vec![0.0; n + 1];
    let mut t_cur = vec![0.0; n + 1];
    t_prev[0] = 1.0;
    if n >= 1 {
        t_cur[1] = 1.0;
    }
    for (k, ck) in cheb.iter().enumerate() {
        let tk: &Vec<f64> = if k == 0 { &t_prev } else { &t_cur };
        for (o, t) in out.iter_mut().zip(tk) {
            *o += ck * t;
        }
        if k >= 1 && k < n {
            let mut next = vec![0.0; n + 1];
            for i in 0..n {
                next[i + 1] += 2.0 * t_cur[i];
            }
            for i in 0..=n {
                next[i] -= t_prev[i];
            }
            t_prev = std::mem::replace(&mut t_cur, next);
        }
    }
    out
}

/// A polynomial laid out for fast evaluation at many points: flat terms, powers only up to its degree.
#[derive(Clone, Debug)]
pub struct Flat {
    terms: Vec<([usize; 3], f64)>,
    degree: usize,
}

impl Flat {
    pub fn new(p: &Poly) -> Flat {
        Flat {
            terms: p
                .terms()
                .map(|(e, c)| ([e[0] as usize, e[1] as usize, e[2] as usize], c))
                .collect(),
            degree: p.degree() as usize,
        }
    }

    pub fn eval(&self, p: DVec3) -> f64 {
        let mut pw = [[1.0f64; MAX_DEGREE as usize + 1]; 3];
        for axis in 0..3 {
            for k in 1..=self.degree {
                pw[axis][k] = pw[axis][k - 1] * p[axis];
            }
        }
        self.terms
            .iter()
            .map(|(e, c)| c * pw[0][e[0]] * pw[1][e[1]] * pw[2][e[2]])
            .sum()
    }
}

/// Interpolation at the Chebyshev points of one degree, as a precomputed matrix: values at the nodes in,
/// monomial coefficients out. Built once per leaf, used for every ray.
#[derive(Clone, Debug)]
pub struct Interpolator {
    pub nodes: Vec<f64>,
    /// `matrix[k][j]`: the contribution of the value at node j to the coefficient of s^k.
    matrix: Vec<Vec<f64>>,
}

impl Interpolator {
    pub fn new(n: usize) -> Interpolator {
        let columns: Vec<Vec<f64>> = (0..=n)
            .map(|j| {
                let mut e = vec![0.0; n + 1];
                e[j] = 1.0;
                interpolate(&e)
            })
            .collect();
        let matrix = (0..=n)
            .map(|k| columns.iter().map(|c| c[k]).collect())
            .collect();
        Interpolator {
            nodes: chebyshev_nodes(n),
            matrix,
        }
    }

    /// The monomial coefficients (as many as there are nodes; the rest 0), on the stack.
    pub fn coefficients(&self, values: &[f64]) -> [f64; MAX_COEFFICIENTS] {
        let mut out = [0.0; MAX_COEFFICIENTS];
        for (o, row) in out.iter_mut().zip(&self.matrix) {
            *o = row.iter().zip(values).map(|(m, v)| m * v).sum();
        }
        out
    }
}

/// Calls the copy of the function `$f` made for degree `$n` (0 to [`MAX_DEGREE`]): its loops then have
/// known lengths and unroll to straight multiply-adds. With the degree read at run time they branched
/// and checked bounds at every step, which took a third of exact mode's time on the torus.
macro_rules! by_degree {
    ($n:expr, $f:ident ( $($arg:expr),* )) => {
        match $n {
            0 => $f::<0>($($arg),*),
            1 => $f::<1>($($arg),*),
            2 => $f::<2>($($arg),*),
            3 => $f::<3>($($arg),*),
            4 => $f::<4>($($arg),*),
            5 => $f::<5>($($arg),*),
            6 => $f::<6>($($arg),*),
            7 => $f::<7>($($arg),*),
            _ => $f::<{ $crate::roots::poly::MAX_DEGREE as usize }>($($arg),*),
        }
    };
}
pub(crate) use by_degree;

/// The coefficients of `c(at + w·u)` in u (as many as `c` has, the rest 0): the Taylor shift to `at` by
/// repeated synthetic division, then the scale.
pub fn reparametrized(c: &[f64], at: f64, w: f64) -> [f64; MAX_COEFFICIENTS] {
    by_degree!(c.len() - 1, reparametrized_of(c, at, w))
}

fn reparametrized_of<const N: usize>(c: &[f64], at: f64, w: f64) -> [f64; MAX_COEFFICIENTS] {
    let mut a = [0.0; MAX_COEFFICIENTS];
    a[..=N].copy_from_slice(&c[..=N]);
    if at != 0.0 {
        for i in 0..N {
            for j in (i..N).rev() {
                a[j] += at * a[j + 1];
            }
        }
    }
    let mut scale = 1.0;
    for ak in a.iter_mut().take(N + 1) {
        *ak *= scale;
        scale *= w;
    }
    a
}

/// `TO_BERNSTEIN[n][k][j]` = C(k, j) / C(n, j): what the monomial coefficient of u^j adds to the k-th
/// Bernstein coefficient of degree n on [0, 1]. A table, because the proofs below run once per ray.
const TO_BERNSTEIN: [[[f64; MAX_COEFFICIENTS]; MAX_COEFFICIENTS]; MAX_COEFFICIENTS] = {
    let mut t = [[[0.0; MAX_COEFFICIENTS]; MAX_COEFFICIENTS]; MAX_COEFFICIENTS];
    let mut n = 0;
    while n < MAX_COEFFICIENTS {
        let mut k = 0;
        while k <= n {
            let mut j = 0;
            while j <= k {
                t[n][k][j] = BINOM[k][j] as f64 / BINOM[n][j] as f64;
                j += 1;
            }
            k += 1;
        }
        n += 1;
    }
    t
};

/// The Bernstein coefficients of `c` on [lo, hi] (as many as `c` has, the rest 0). The polynomial lies
/// within their convex hull there; the first and last are its values at the ends.
pub fn bernstein(c: &[f64], lo: f64, hi: f64) -> [f64; MAX_COEFFICIENTS] {
    by_degree!(c.len() - 1, bernstein_of(c, lo, hi))
}

fn bernstein_of<const N: usize>(c: &[f64], lo: f64, hi: f64) -> [f64; MAX_COEFFICIENTS] {
    let a = reparametrized_of::<N>(c, lo, hi - lo);
    let mut b = [0.0; MAX_COEFFICIENTS];
    for (k, bk) in b.iter_mut().enumerate().take(N + 1) {
        let row = &TO_BERNSTEIN[N][k];
        *bk = (0..=k).map(|j| row[j] * a[j]).sum();
    }
    b
}

/// Whether the polynomial `c` is proven negative on [lo, s): its Bernstein coefficients on [lo, s]
/// are, but for the last (the value at s). Where `s` is a root, that makes it the first root in
/// [lo, hi], with no derivative solved: a polynomial that rises steadily to its root passes, one that
/// nears zero before it (a ray that grazes first) does not.
pub fn negative_before(c: &[f64], lo: f64, s: f64) -> bool {
    let n = c.len() - 1;
    bernstein(c, lo, s)[..n].iter().all(|&b| b < 0.0)
}

/// How many times [`below`] may halve its interval: a ray that passes within a few percent of a
/// surface takes three or four halvings; one that is closer still is left to the full solve.
const BELOW_HALVINGS: u32 = 5;

/// Whether the polynomial `c` is proven below `-margin` on all of [lo, hi], by its Bernstein
/// coefficients there, or on halves of it cut by de Casteljau's rule where the hull is too loose (a
/// ray that passes near a surface). False where it is not proven: at once where a piece's end, a value
/// of the polynomial, is not below, or after [`BELOW_HALVINGS`]. A ray that misses a leaf costs this,
/// where the roots of its derivatives took far longer to show that it has none.
pub fn below(c: &[f64], lo: f64, hi: f64, margin: f64) -> bool {
    by_degree!(c.len() - 1, below_of(c, lo, hi, margin))
}

fn below_of<const N: usize>(c: &[f64], lo: f64, hi: f64, margin: f64) -> bool {
    let mut stack = [([0.0; MAX_COEFFICIENTS], 0u32); BELOW_HALVINGS as usize + 1];
    stack[0] = (bernstein_of::<N>(c, lo, hi), 0);
    let mut len = 1;
    while len > 0 {
        len -= 1;
        let (b, depth) = stack[len];
        if b[0] >= -margin || b[N] >= -margin {
            return false;
        }
        if b[..=N].iter().all(|&v| v < -margin) {
            continue;
        }
        if depth == BELOW_HALVINGS {
            return false;
        }
        // de Casteljau at the middle: the left half's coefficients are the first of each row, the
        // right half's the last, of the triangle of averages.
        let (mut left, mut right, mut row) = ([0.0; MAX_COEFFICIENTS], [0.0; MAX_COEFFICIENTS], b);
        for k in 0..=N {
            left[k] = row[0];
            right[N - k] = row[N - k];
            for i in 0..N - k {
                row[i] = 0.5 * (row[i] + row[i + 1]);
            }
        }
        // Right below left on the stack, so that the left half, nearer the eye, is tried first.
        stack[len] = (right, depth + 1);
        stack[len + 1] = (left, depth + 1);
        len += 2;
    }
    true
}

/// A root of `c` in [lo, hi] by Newton's iteration from `s`, where it converges within a few steps.
/// Near a simple root the error squares each step, so two steps predict the next iterate's error
/// (step³ / last step²); where that is within rounding the iterate is taken without a step to
/// confirm it, which was a fourth of exact mode's Newton steps.
pub fn newton_root(c: &[f64], mut s: f64, lo: f64, hi: f64) -> Option<f64> {
    let mut last: Option<f64> = None;
    for _ in 0..8 {
        let (f, df) = horner_with_derivative(c, s);
        if f == 0.0 {
            return Some(s);
        }
        let next = s - f / df;
        if !(lo..=hi).contains(&next) {
            return None;
        }
        let step = (next - s).abs();
        let rounding = 4.0 * f64::EPSILON * next.abs().max(1.0);
        if step <= rounding || last.is_some_and(|l| step * step * step <= rounding * l * l) {
            return Some(next);
        }
        last = Some(step);
        s = next;
    }
    None
}

pub fn horner(c: &[f64], s: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * s + k)
}

/// A few values on the stack: the solver runs once per ray and leaf, and the small vectors of its
/// recursion (quartic, cubic, quadratic) took a good part of its time. 24 holds what one level can find:
/// a root per monotone piece, the end, and a double root at each critical point.
#[derive(Clone, Copy)]
pub struct Few {
    v: [f64; 24],
    n: usize,
}

impl Few {
    pub fn new() -> Few {
        Few { v: [0.0; 24], n: 0 }
    }

    pub fn push(&mut self, x: f64) {
        self.v[self.n] = x;
        self.n += 1;
    }

    pub fn as_slice(&self) -> &[f64] {
        &self.v[..self.n]
    }
}

impl Default for Few {
    fn default() -> Few {
        Few::new()
    }
}

impl std::ops::Deref for Few {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        self.as_slice()
    }
}

impl std::fmt::Debug for Few {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.as_slice().fmt(f)
    }
}

/// The real roots of the polynomial `c` in `[lo, hi]`, sorted, double roots included once ([`each_root`]).
pub fn roots_in(c: &[f64], lo: f64, hi: f64) -> Few {
    let mut out = Few::new();
    each_root(c, lo, hi, &mut |x| {
        out.push(x);
        false
    });
    out
}

/// Hands the real roots of the polynomial `c` in `[lo, hi]` to `visit` in increasing order, double roots
/// once, until `visit` returns true (then true). Degree ≤ 2 in closed form; higher degrees split at the
/// roots of the derivative, visited the same way, so that each piece is monotone and holds at most one
/// root, found by safeguarded Newton. The pieces are solved only as far as the caller looks: the ray
/// that enters a quartic leaf needs its first root, which takes the derivative's first root, not all
/// seven of the two degrees' roots (exact mode's CPU time was mostly this). On the stack: the solver
/// calls this once per ray and leaf.
pub fn each_root(c: &[f64], lo: f64, hi: f64, visit: &mut dyn FnMut(f64) -> bool) -> bool {
    // Leading coefficients that are zero relative to the rest lower the degree.
    let scale = c.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut n = c.len();
    while n > 1 && c[n - 1].abs() <= scale * 1e-14 {
        n -= 1;
    }
    let c = &c[..n];
    // Roots within rounding of the last one visited are that one.
    let mut last: Option<f64> = None;
    let mut emit = |x: f64| {
        if !(x >= lo && x <= hi && x.is_finite())
            || last.is_some_and(|l| x - l <= 1e-15 * (hi - lo))
        {
            return false;
        }
        last = Some(x);
        visit(x)
    };
    match n {
        0 | 1 => false,
        2 => emit(-c[0] / c[1]),
        3 => {
            let mut found = Few::new();
            quadratic(c[2], c[1], c[0], &mut found);
            let mut r = [found.v[0], found.v[1]];
            if found.n == 2 && r[1] < r[0] {
                r.swap(0, 1);
            }
            r[..found.n].iter().any(|&x| emit(x))
        }
        _ => {
            let mut dc = [0.0; MAX_DEGREE as usize + 1];
            for k in 1..n {
                dc[k - 1] = c[k] * k as f64;
            }
            // Each piece from `a` to the next critical point: a root at its start, the one where it
            // changes sign, and the critical point where the polynomial touches zero (a double root).
            let mut a = lo;
            let mut fa = horner(c, a);
            let mut piece = |b: f64, fb: f64, critical: bool| {
                let stop = (fa == 0.0 && emit(a))
                    || (fa.signum() != fb.signum()
                        && fa != 0.0
                        && fb != 0.0
                        && emit(root_in_piece(c, a, b, fa)))
                    || (critical && fb.abs() <= scale * 1e-15 && emit(b));
                a = b;
                fa = fb;
                stop
            };
            each_root(&dc[..n - 1], lo, hi, &mut |x| piece(x, horner(c, x), true))
                || piece(hi, horner(c, hi), false)
                || (fa == 0.0 && emit(hi))
        }
    }
}

/// The root of `c` in the monotone piece [a, b], where it changes sign (`fa` its value at a): Newton's
/// iteration kept inside the shrinking bracket, bisecting where a step would leave it. Plain bisection
/// took some 52 halvings to reach f64's precision, and most of exact mode's CPU time.
fn root_in_piece(c: &[f64], mut a: f64, mut b: f64, fa: f64) -> f64 {
    let sa = fa.signum();
    let mut x = 0.5 * (a + b);
    for _ in 0..200 {
        let (f, df) = horner_with_derivative(c, x);
        if f == 0.0 {
            return x;
        }
        if f.signum() == sa {
            a = x;
        } else {
            b = x;
        }
        let newton = x - f / df;
        let next = if newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        // Converged: a step within rounding of x, or a bracket that can't be split any more.
        if (next - x).abs() <= 4.0 * f64::EPSILON * x.abs() || next <= a || next >= b {
            return next.clamp(a, b);
        }
        x = next;
    }
    x
}

/// `c` and its derivative at s, by Horner's rule.
pub fn horner_with_derivative(c: &[f64], s: f64) -> (f64, f64) {
    c.iter()
        .rev()
        .fold((0.0, 0.0), |(f, df), &k| (f * s + k, df * s + f))
}

/// Roots of `a s² + b s + c`, without cancellation; a double root once.
fn quadratic(a: f64, b: f64, c: f64, out: &mut Few) {
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        // A ray that only grazes: keep the touching point when the discriminant is zero to rounding.
        if disc > -1e-14 * (b * b + (4.0 * a * c).abs()) {
            out.push(-b / (2.0 * a));
        }
        return;
    }
    if disc == 0.0 {
        out.push(-b / (2.0 * a));
        return;
    }
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    if q == 0.0 {
        out.push(0.0);
        return;
    }
    out.push(q / a);
    out.push(c / q);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_recovers_monomials() {
        let c = [0.5, -2.0, 0.25, 3.0, -1.0];
        let nodes = chebyshev_nodes(4);
        let vals: Vec<f64> = nodes.iter().map(|&s| horner(&c, s)).collect();
        let got = interpolate(&vals);
        for (g, w) in got.iter().zip(c) {
            assert!((g - w).abs() < 1e-13, "{got:?}");
        }
        let pre = Interpolator::new(4).coefficients(&vals);
        for (g, w) in pre.iter().zip(c) {
            assert!((g - w).abs() < 1e-13, "{pre:?}");
        }
    }

    /// The polynomial `c` (lowest power first) times (s - r) for each r in `roots`.
    fn times_roots(mut c: Vec<f64>, roots: &[f64]) -> Vec<f64> {
        for x in roots {
            let mut n = vec![0.0; c.len() + 1];
            for (i, v) in c.iter().enumerate() {
                n[i + 1] += v;
                n[i] -= v * x;
            }
            c = n;
        }
        c
    }

    #[test]
    fn roots_of_known_polynomials() {
        // (s - 0.5)(s + 0.25)(s - 0.75)(s + 0.9)
        let r = [0.5, -0.25, 0.75, -0.9];
        let c = times_roots(vec![1.0], &r);
        let got = roots_in(&c, -1.0, 1.0);
        let mut want = r.to_vec();
        want.sort_by(f64::total_cmp);
        assert_eq!(got.len(), 4, "{got:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-12);
        }
        // A double root of a quartic: (s - 0.3)² (s² + 1)
        let c = [0.09, -0.6, 1.09, -0.6, 1.0];
        let got = roots_in(&c, -1.0, 1.0);
        assert_eq!(got.len(), 1, "{got:?}");
        assert!((got[0] - 0.3).abs() < 1e-7);
        let mut few = Few::new();
        quadratic(1.0, 0.0, 0.0, &mut few);
        assert_eq!(few.as_slice(), [0.0]);
        let mut none = Few::new();
        quadratic(1.0, 0.0, 1.0, &mut none);
        assert!(none.as_slice().is_empty());
    }

    #[test]
    fn a_root_from_a_guess_is_proven_first_or_not_at_all() {
        // Roots at -0.5, 0.2, 0.6 and 0.9 of a quartic negative at -1.
        let c: Vec<f64> = times_roots(vec![1.0], &[-0.5, 0.2, 0.6, 0.9])
            .iter()
            .map(|v| -v)
            .collect();
        assert!(horner(&c, -1.0) < 0.0);
        let first = newton_root(&c, -0.45, -1.0, 1.0).unwrap();
        assert!((first + 0.5).abs() < 1e-14);
        assert!(negative_before(&c, -1.0, first));
        // Newton from near the second root finds it, which is not the first.
        let second = newton_root(&c, 0.25, -1.0, 1.0).unwrap();
        assert!((second - 0.2).abs() < 1e-14);
        assert!(!negative_before(&c, -1.0, second));
        // (s + 0.2)² (s - 0.3) touches zero at -0.2, before its root at 0.3.
        let dip = times_roots(vec![1.0], &[-0.2, -0.2, 0.3]);
        let root = newton_root(&dip, 0.35, -1.0, 1.0).unwrap();
        assert!((root - 0.3).abs() < 1e-14);
        assert!(!negative_before(&dip, -1.0, root));
    }

    #[test]
    fn a_miss_is_proven_where_the_polynomial_stays_below_and_only_there() {
        // -(s² + 0.1): its hull on [-1, 1] reaches above zero (the middle coefficient is 0.9), so
        // the proof takes halvings.
        let dip = [-0.1, 0.0, -1.0];
        assert!(bernstein(&dip, -1.0, 1.0)[1] > 0.0);
        assert!(below(&dip, -1.0, 1.0, 0.0));
        assert!(below(&dip, -1.0, 1.0, 0.05));
        // Not below a margin it comes within, nor where it touches zero or crosses it.
        assert!(!below(&dip, -1.0, 1.0, 0.2));
        assert!(!below(&[0.0, 0.0, -1.0], -1.0, 1.0, 0.0));
        let quartic = times_roots(vec![-1.0], &[0.3, 0.35, 2.0, 3.0]);
        assert!(!below(&quartic, -1.0, 1.0, 0.0));
        // ... but below on an interval short of its roots, however it is placed.
        assert!(below(&quartic, -1.0, 0.29, 0.0));
        assert!(below(&quartic, 0.36, 1.9, 0.0));
        // The Bernstein coefficients' ends are the values at the ends.
        let b = bernstein(&quartic, -0.7, 0.9);
        assert!((b[0] - horner(&quartic, -0.7)).abs() < 1e-12);
        assert!((b[4] - horner(&quartic, 0.9)).abs() < 1e-12);
    }

    #[test]
    fn each_root_visits_in_order_and_stops_where_told() {
        // (s + 0.6)(s - 0.1)(s - 0.2)(s - 0.7)(s - 0.9) (s² + 0.5) and (s - 0.3)² (s² + 1), whose one
        // root is a double root at a critical point.
        let c = times_roots(vec![0.5, 0.0, 1.0], &[-0.6, 0.1, 0.2, 0.7, 0.9]);
        for poly in [c, vec![0.09, -0.6, 1.09, -0.6, 1.0]] {
            let all = roots_in(&poly, -1.0, 1.0);
            let mut seen = Vec::new();
            assert!(!each_root(&poly, -1.0, 1.0, &mut |x| {
                seen.push(x);
                false
            }));
            assert_eq!(seen, all.as_slice());
            for k in 0..all.len() {
                let mut visits = 0;
                let stopped = each_root(&poly, -1.0, 1.0, &mut |x| {
                    assert_eq!(x, all[visits]);
                    visits += 1;
                    visits == k + 1
                });
                assert!(stopped);
                assert_eq!(visits, k + 1);
            }
        }
    }

    #[test]
    fn roots_reach_f64_precision_however_close_or_near_the_ends() {
        // s (s - 1e-4) (s + 0.5) (s - 0.999999) (s² + 1): two roots close together, one by the end.
        let c = times_roots(vec![1.0, 0.0, 1.0], &[0.0, 1e-4, -0.5, 0.999999]);
        let got = roots_in(&c, -1.0, 1.0);
        let want = [-0.5, 0.0, 1e-4, 0.999999];
        assert_eq!(got.len(), 4, "{got:?}");
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-15, "{got:?}");
        }
    }

    #[test]
    fn polynomial_arithmetic() {
        let x = Poly::var(0);
        let y = Poly::var(1);
        let p = x
            .mul(&x)
            .unwrap()
            .add(&y.scale(2.0))
            .sub(&Poly::constant(1.0));
        assert_eq!(p.degree(), 2);
        assert_eq!(p.eval(DVec3::new(3.0, 0.5, 9.0)), 9.0);
        assert!(Poly::var(2)
            .mul(&Poly::var(2))
            .unwrap()
            .square()
            .unwrap()
            .square()
            .unwrap()
            .mul(&x)
            .is_none());
        assert_eq!(Poly::constant(2.0).as_constant(), Some(2.0));
        let c = DVec3::new(1.0, -2.0, 0.5);
        let q = p.shifted(c);
        let at = DVec3::new(0.3, 0.7, -1.1);
        assert!((q.eval(at) - p.eval(c + at)).abs() < 1e-12);
    }
}
