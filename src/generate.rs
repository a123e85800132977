//! Machine-written models, for benchmarks and tests of big models: what converters and fitters produce.

use std::fmt::Write;

/// How a generated union is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Spelling {
    /// `c = [..]; sp = hfSphere(x, c, r); u = u | sp;` per sphere, as a generator writes it: the run
    /// folds into one table (`ir::fold`).
    Run,
    /// Each sphere into a scalar of its own (`s17 = ...; u = u | s17;`): the same function, which no
    /// two groups share the shape of, so nothing folds. The reference a folded run is compared with.
    Distinct,
}

/// The operator that joins the spheres.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Join {
    /// HyperFun's `|`, the R-function union `u + s + sqrt(u² + s²)`. Its value grows inside a sphere
    /// at every term that follows (by about u²/2|s|), and over a few hundred terms it overflows to
    /// inf and then NaN, in f64 as in f32: long `|` chains are unions in sign only where they stay
    /// finite.
    RUnion,
    /// `max(u, s)`: the same set, with a value that stays the nearest sphere's.
    Max,
}

/// A union of `n` spheres of radius `r` with centres uniform in [-5,5]³, from a fixed `seed`, written
/// in `-- @bbox -6,6`: the model of the issue on big models.
pub fn sphere_union(n: usize, r: f64, seed: u64, join: Join, spelling: Spelling) -> String {
    let mut rng = SplitMix(seed);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "-- {n} spheres of radius {r}, seed {seed}: `hypercast generate`{}",
        if join == Join::Max { " --max" } else { "" }
    );
    let _ = writeln!(out, "-- @bbox -6,6");
    out.push_str("my_model(x[3], a[1]) {\n array c[3];\n");
    for i in 0..n {
        // Three decimals, as a converter prints them.
        let c: Vec<f64> = (0..3)
            .map(|_| (rng.unit() * 10_000.0).round() / 1000.0 - 5.0)
            .collect();
        let _ = writeln!(out, "c = [{:.3}, {:.3}, {:.3}];", c[0], c[1], c[2]);
        let name = match spelling {
            Spelling::Run => "sp".to_string(),
            Spelling::Distinct => format!("s{i}"),
        };
        if i == 0 {
            let _ = writeln!(out, "u = hfSphere(x, c, {r});");
        } else {
            let _ = writeln!(out, "{name} = hfSphere(x, c, {r});");
            let _ = match join {
                Join::RUnion => writeln!(out, "u = u | {name};"),
                Join::Max => writeln!(out, "u = max(u, {name});"),
            };
        }
    }
    out.push_str(" my_model = u;\n}\n");
    out
}

/// SplitMix64: a small generator with a fixed sequence for a seed, so that a benchmark's model is the
/// same on every machine.
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
}
