//! The modes at each speed: eigenvalues with their names, frequencies,
//! damping and time constants, and eigenvectors in the benchmark's state
//! `[lean, steer, lean rate, steer rate]`.
//!
//! An eigenvector of the first-order system for the eigenvalue `lambda` is
//! `[v, lambda v]` with `(M lambda^2 + C lambda + K) v = 0`; `v` is taken
//! from the larger row of that 2×2 matrix (the null vector of a rank-one
//! matrix is orthogonal to either nonzero row), then scaled so that its lean
//! entry is 1 at phase 0 (its steer entry where the lean entry vanishes).

use crate::naming;
use crate::plant::Plant;
use crate::DynamicsError;
use std::f64::consts::{LN_2, PI};
use whipple_model::system::{Complex, SpeedModel};

/// A mode's name (Meijaard et al. 2007), see [`crate::naming`].
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug, Hash)]
pub enum ModeName {
    /// The oscillatory pair whose stabilization is the weave speed (two
    /// real roots at low speed).
    Weave,
    /// The slow real mode whose destabilization is the capsize speed.
    Capsize,
    /// The fast, strongly damped real mode.
    Castor,
    /// Continuity through speed cannot decide.
    Unnamed,
}

impl ModeName {
    /// The name as printed.
    pub fn name(self) -> &'static str {
        match self {
            ModeName::Weave => "weave",
            ModeName::Capsize => "capsize",
            ModeName::Castor => "castor",
            ModeName::Unnamed => "unnamed",
        }
    }
}

/// Whether an eigenvalue is part of an oscillatory pair.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Kind {
    /// A complex pair.
    Oscillatory,
    /// A real root.
    Real,
}

impl Kind {
    /// The kind as printed.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Oscillatory => "oscillatory",
            Kind::Real => "real",
        }
    }
}

/// A complex number as magnitude and phase.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Phasor {
    /// `|z|`.
    pub magnitude: f64,
    /// `arg z` in degrees, in (-180, 180].
    pub phase_deg: f64,
}

impl Phasor {
    /// The phasor of `z`.
    pub fn of(z: Complex) -> Phasor {
        Phasor {
            magnitude: z.norm(),
            phase_deg: z.arg().to_degrees() + 0.0,
        }
    }
}

/// One eigenvalue and what it says of the motion.
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Mode {
    /// The eigenvalue, 1/s.
    pub eigenvalue: Complex,
    /// Its name.
    pub name: ModeName,
    /// Oscillatory or real.
    pub kind: Kind,
    /// The damped frequency `|Im lambda| / 2 pi`, Hz (0 for a real root).
    pub frequency_hz: f64,
    /// `-Re lambda / |lambda|` (1 for a decaying real root, -1 for a growing
    /// one); `None` for a zero eigenvalue.
    pub damping_ratio: Option<f64>,
    /// `ln 2 / -Re lambda` for a decaying mode, seconds.
    pub time_to_half: Option<f64>,
    /// `ln 2 / Re lambda` for a growing mode, seconds.
    pub time_to_double: Option<f64>,
    /// `[lean, steer, lean rate, steer rate]`, lean (or steer) entry 1.
    pub eigenvector: [Complex; 4],
}

impl Mode {
    /// The eigenvector's entries as magnitude and phase.
    pub fn phasors(&self) -> [Phasor; 4] {
        self.eigenvector.map(Phasor::of)
    }
}

/// The four modes at one speed, named ones first (weave with positive
/// imaginary part first, then capsize, castor, unnamed).
#[derive(Clone, Copy, PartialEq, Debug)]
pub struct Modes {
    /// The speed, base units.
    pub speed: f64,
    /// The modes.
    pub modes: [Mode; 4],
}

/// The null vector of `M lambda^2 + C lambda + K`, extended by its rate
/// and scaled so that the lean entry is 1 (the steer entry where the lean
/// entry is zero to rounding).
#[inline(always)]
pub fn eigenvector(plant: &Plant, lambda: Complex) -> [Complex; 4] {
    let p = plant.laplace(lambda);
    let norm = |r: &[Complex; 2]| r[0].norm_sqr() + r[1].norm_sqr();
    let row = if norm(&p[0]) >= norm(&p[1]) { p[0] } else { p[1] };
    let mut v = if norm(&row) == 0.0 {
        [Complex::new(1.0, 0.0), Complex::new(0.0, 0.0)]
    } else {
        [-row[1], row[0]]
    };
    let scale = if lean_is_larger(v[0], v[1]) { v[0] } else { v[1] };
    v = v.map(|x| x / scale);
    [v[0], v[1], lambda * v[0], lambda * v[1]]
}

/// Whether `|lean| > 1e-12 |steer|`. Each modulus lies between the larger
/// of its parts and `sqrt 2` times it, which decides all but a sliver of
/// cases without the square roots (this runs for every mode at every
/// speed).
fn lean_is_larger(lean: Complex, steer: Complex) -> bool {
    let size = |z: Complex| z.re.abs().max(z.im.abs());
    let (l, s) = (size(lean), size(steer));
    if l > 1.5e-12 * s {
        true
    } else if 1.5 * l <= 1e-12 * s {
        false
    } else {
        lean.norm() > 1e-12 * steer.norm()
    }
}

/// `|z|`, exact without a square root for a real `z`.
fn modulus(z: Complex) -> f64 {
    if z.im == 0.0 {
        z.re.abs()
    } else {
        z.norm()
    }
}

/// What one eigenvalue says, with its name. Always inlined, as is
/// [`eigenvector`], so that [`modes`] writes each field in place.
#[inline(always)]
pub fn mode(plant: &Plant, lambda: Complex, name: ModeName) -> Mode {
    let kind = if naming::is_real(lambda) {
        Kind::Real
    } else {
        Kind::Oscillatory
    };
    let lambda = if kind == Kind::Real {
        Complex::new(lambda.re, 0.0)
    } else {
        lambda
    };
    let re = lambda.re;
    Mode {
        eigenvalue: lambda,
        name,
        kind,
        frequency_hz: lambda.im.abs() / (2.0 * PI),
        damping_ratio: (modulus(lambda) > 0.0).then(|| -re / modulus(lambda)),
        time_to_half: (re < 0.0).then(|| LN_2 / -re),
        time_to_double: (re > 0.0).then(|| LN_2 / re),
        eigenvector: eigenvector(plant, lambda),
    }
}

/// What a slot of [`modes`]' output holds until it is written.
const BLANK: Mode = Mode {
    eigenvalue: Complex::new(0.0, 0.0),
    name: ModeName::Unnamed,
    kind: Kind::Real,
    frequency_hz: 0.0,
    damping_ratio: None,
    time_to_half: None,
    time_to_double: None,
    eigenvector: [Complex::new(0.0, 0.0); 4],
};

/// The order in which [`Modes`] lists four named eigenvalues: by name,
/// then by decreasing imaginary part (as [`mode`] leaves it: zero for a
/// real root), stable; an insertion sort of indices, so the modes are
/// built in place rather than moved.
fn listing_order(z: &[Complex; 4], names: &[ModeName; 4]) -> [usize; 4] {
    let im = |k: usize| if naming::is_real(z[k]) { 0.0 } else { z[k].im };
    let before = |a: usize, b: usize| names[a].cmp(&names[b]).then(im(b).total_cmp(&im(a))).is_le();
    let mut order = [0, 1, 2, 3];
    for i in 1..4 {
        let mut j = i;
        while j > 0 && !before(order[j - 1], order[j]) {
            order.swap(j - 1, j);
            j -= 1;
        }
    }
    order
}

/// The modes at each speed (base units), named by continuity through speed.
pub fn modes(model: &SpeedModel, speeds: &[f64]) -> Result<Vec<Modes>, DynamicsError> {
    if let Some(&v) = speeds.iter().find(|v| !v.is_finite()) {
        return Err(DynamicsError::Speed(v));
    }
    let named = naming::named_eigenvalues(model, speeds)?;
    // Each speed's modes are written into their slot (`mode` inlined
    // there): a `Modes` built aside and copied in makes the copy wait for
    // every division behind it, which serialised the speeds.
    let blank = Modes {
        speed: 0.0,
        modes: [BLANK; 4],
    };
    let mut out = vec![blank; speeds.len()];
    for ((slot, &v), (z, n)) in out.iter_mut().zip(speeds).zip(&named) {
        let plant = Plant::at(model, v)?;
        slot.speed = v;
        for (m, k) in slot.modes.iter_mut().zip(listing_order(z, n)) {
            *m = mode(&plant, z[k], n[k]);
        }
    }
    Ok(out)
}
