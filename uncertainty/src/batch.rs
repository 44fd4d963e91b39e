//! The batched Monte Carlo kernel. Samples are drawn and analysed in
//! chunks of [`CHUNK`]: a chunk's standard normals fill one column per
//! uncertain parameter (structure of arrays), the correlation's Cholesky
//! factor mixes whole columns, and each sample of the chunk is then
//! analysed exactly by the maps' own kernel
//! ([`whipple_explore::evaluate::analyse_values`]: the generated
//! coefficient functions and the closed-form Routh–Hurwitz analysis, no
//! allocation). Chunks run in parallel; chunk `c` draws from its own
//! generator seeded by `(seed, c)`, so a seed gives the same samples, bit
//! for bit, whatever the number of threads.

use crate::sigma::Uncertainties;
use crate::speeds::Speed;
use rayon::prelude::{IndexedParallelIterator, ParallelIterator, ParallelSliceMut};
use whipple_explore::evaluate::analyse_values;
use whipple_model::hurwitz::{Crossing, Hurwitz, Interval};
use whipple_model::values::{Field, FormValues, Template};

/// Samples per chunk: small enough that a chunk's columns stay in cache,
/// large enough that the threads rarely meet.
pub const CHUNK: usize = 1024;

/// A valid sample (its form's ranges hold and its coefficients are finite).
pub const VALID: u8 = 1;
/// A sample whose crossing structure is the nominal design's.
pub const SAME: u8 = 2;
/// A sample stable at the requested speed.
pub const STABLE: u8 = 4;

/// Draws the samples of a set's uncertain parameters: normal about the
/// nominal values with their standard deviations, correlated through the
/// Cholesky factor of the correlation matrix.
#[derive(Clone, Debug)]
pub struct Sampler {
    base: FormValues,
    fields: Vec<Field>,
    sigma: Vec<f64>,
    /// The factor's nonzero entries by row (only the diagonal when independent).
    factor: Vec<Vec<(usize, f64)>>,
    seed: u64,
}

impl Sampler {
    /// The sampler of `u` about `template`'s nominal values, from `seed`.
    pub fn new(template: &Template, u: &Uncertainties, seed: u64) -> Sampler {
        let factor = u
            .correlation_factor()
            .iter()
            .map(|row| row.iter().copied().enumerate().filter(|e| e.1 != 0.0).collect())
            .collect();
        Sampler {
            base: *template.base(),
            fields: u.fields.iter().map(|f| f.0).collect(),
            sigma: u.fields.iter().map(|f| f.1).collect(),
            factor,
            seed,
        }
    }

    /// The number of uncertain parameters (columns of a chunk).
    pub fn columns(&self) -> usize {
        self.fields.len()
    }

    /// Fills `x` with the values of chunk `chunk`'s `len` samples: column
    /// `r` (`x[r * len..(r + 1) * len]`) holds the `r`-th uncertain
    /// parameter's. `z` is scratch of the same size (`columns() * len`).
    pub fn draw(&self, chunk: u64, len: usize, z: &mut [f64], x: &mut [f64]) {
        let mut rng = SplitMix(self.seed ^ chunk.wrapping_add(1).wrapping_mul(0xd1b5_4a32_d192_ed03));
        for pair in z.chunks_mut(2) {
            let (a, b) = rng.normal_pair();
            pair[0] = a;
            if let Some(slot) = pair.get_mut(1) {
                *slot = b;
            }
        }
        for (r, row) in self.factor.iter().enumerate() {
            let column = &mut x[r * len..(r + 1) * len];
            column.fill(0.0);
            for &(c, l) in row {
                for (a, b) in column.iter_mut().zip(&z[c * len..(c + 1) * len]) {
                    *a += l * b;
                }
            }
            let (mean, sigma) = (self.base.get(self.fields[r]), self.sigma[r]);
            for a in column.iter_mut() {
                *a = mean + sigma * *a;
            }
        }
    }

    /// Sample `i`'s values from a chunk's columns `x` of `len` samples.
    pub fn values(&self, x: &[f64], len: usize, i: usize) -> FormValues {
        let mut values = self.base;
        for (r, field) in self.fields.iter().enumerate() {
            values.set(*field, x[r * len + i]);
        }
        values
    }
}

/// What every sample gives: the speeds (NaN where a sample has none) and
/// its flags ([`VALID`], [`SAME`], [`STABLE`]).
pub struct Samples {
    /// Chunk-major: chunk `c`'s `len` samples take `speeds.len() * len`
    /// values, one column per speed.
    values: Vec<f64>,
    /// One per sample.
    pub flags: Vec<u8>,
    /// The speeds.
    speeds: usize,
}

impl Samples {
    /// Every sample's value of the `j`-th speed that it has, in sample order.
    pub fn column(&self, j: usize) -> Vec<f64> {
        let stride = self.speeds.max(1);
        self.values
            .chunks(CHUNK * stride)
            .flat_map(|c| {
                let len = c.len() / stride;
                &c[j * len..(j + 1) * len]
            })
            .copied()
            .filter(|x| !x.is_nan())
            .collect()
    }

    /// The fraction of the samples with `flag`.
    pub fn fraction(&self, flag: u8) -> f64 {
        let count = self.flags.iter().filter(|f| **f & flag != 0).count();
        count as f64 / self.flags.len() as f64
    }
}

/// Analyses `samples` samples of `sampler` with the kernel of the maps,
/// keeping `speeds` of each (an interval end only where the sample's
/// crossing structure is `nominal`'s) and whether it is stable at `at_speed`.
pub fn run(
    template: &Template,
    sampler: &Sampler,
    nominal: &Hurwitz,
    speeds: &[Speed],
    at_speed: Option<f64>,
    samples: usize,
) -> Samples {
    let stride = speeds.len().max(1);
    let mut values = vec![f64::NAN; samples * stride];
    let mut flags = vec![0u8; samples];
    let n = sampler.columns();
    values
        .par_chunks_mut(CHUNK * stride)
        .zip(flags.par_chunks_mut(CHUNK))
        .enumerate()
        .for_each_init(
            || (vec![0.0; n * CHUNK], vec![0.0; n * CHUNK]),
            |(z, x), (c, (out, flags))| {
                let len = flags.len();
                sampler.draw(c as u64, len, &mut z[..n * len], &mut x[..n * len]);
                for (i, flag) in flags.iter_mut().enumerate() {
                    let Ok(h) = analyse_values(template, &sampler.values(x, len, i)) else {
                        continue;
                    };
                    let same = same_structure(&h, nominal);
                    *flag = VALID
                        | if same { SAME } else { 0 }
                        | if at_speed.is_some_and(|v| h.is_stable(v)) {
                            STABLE
                        } else {
                            0
                        };
                    for (j, speed) in speeds.iter().enumerate() {
                        out[j * len + i] = sample_speed(&h, *speed, same).unwrap_or(f64::NAN);
                    }
                }
            },
        );
    Samples {
        values,
        flags,
        speeds: speeds.len(),
    }
}

/// Whether `a` and `b` have the same crossing structure: the stable
/// intervals' shapes (bounded or not) and the crossings' modes and
/// directions, in order.
pub fn same_structure(a: &Hurwitz, b: &Hurwitz) -> bool {
    let bounded = |iv: &Interval| iv.high.is_some();
    let kind = |c: &Crossing| (c.mode, c.direction);
    a.intervals
        .iter()
        .map(bounded)
        .eq(b.intervals.iter().map(bounded))
        && a.crossings.iter().map(kind).eq(b.crossings.iter().map(kind))
}

/// The speed of one sample: the weave and capsize speeds of any sample,
/// an interval end only if its structure is the nominal one.
fn sample_speed(h: &Hurwitz, speed: Speed, same: bool) -> Option<f64> {
    match speed {
        Speed::Weave => h.weave_speed(),
        Speed::Capsize => h.capsize_speed(),
        Speed::Low(i) => same.then(|| h.intervals[i].low),
        Speed::High(i) => same.then(|| h.intervals[i].high).flatten(),
    }
}

/// A small deterministic generator (SplitMix64).
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in `[-1, 1)`, 53 bits.
    fn symmetric(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// Two independent standard normals (Marsaglia's polar method: one
    /// logarithm and no sine or cosine per pair).
    fn normal_pair(&mut self) -> (f64, f64) {
        loop {
            let (u, v) = (self.symmetric(), self.symmetric());
            let s = u * u + v * v;
            if s < 1.0 && s > 0.0 {
                let f = (-2.0 * s.ln() / s).sqrt();
                return (u * f, v * f);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::SplitMix;

    #[test]
    fn the_normals_have_the_moments_and_tails_of_the_standard_normal() {
        let mut rng = SplitMix(7);
        let n = 400_000;
        let (mut s, mut s2, mut s4, mut beyond) = (0.0, 0.0, 0.0, 0usize);
        for _ in 0..n / 2 {
            let (a, b) = rng.normal_pair();
            for x in [a, b] {
                s += x;
                s2 += x * x;
                s4 += x * x * x * x;
                beyond += usize::from(x.abs() > 1.959_964);
            }
        }
        let n = n as f64;
        assert!((s / n).abs() < 0.006, "mean {}", s / n);
        assert!((s2 / n - 1.0).abs() < 0.01, "variance {}", s2 / n);
        assert!((s4 / n - 3.0).abs() < 0.06, "fourth moment {}", s4 / n);
        // 5 % beyond +-1.96, within 4 binomial standard errors.
        let p = beyond as f64 / n;
        assert!((p - 0.05).abs() < 4.0 * (0.05f64 * 0.95 / n).sqrt(), "{p}");
    }
}
