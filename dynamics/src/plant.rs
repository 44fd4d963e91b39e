//! The linear system at one speed in the benchmark's coordinates: roll
//! `phi = chi_r` and steer `delta = -psi` (right positive), driven by the
//! lean torque `T_phi` and the steer torque `T_delta = -M_psi`:
//! `M q'' + C q' + K q = [T_phi, T_delta]`. Hand's matrices with the
//! roll–steer couplings negated, as `canonical` prints them, whatever the
//! units of the parameter set.

use crate::DynamicsError;
use nalgebra::SMatrix;
use whipple_model::system::{
    first_order, mass_determinant, mass_inverse, Complex, Matrix, SpeedModel, StateMatrix, SystemError,
};

/// `x' = A x + B u` has inputs `u = [T_phi, T_delta]`.
pub type InputMatrix = SMatrix<f64, 4, 2>;

/// The benchmark's state order, used by every output.
pub const STATE: [&str; 4] = ["lean", "steer", "lean_rate", "steer_rate"];

/// What every JSON output says of its coordinates.
pub const COORDINATES: &str = "roll phi = chi_r and steer delta = -psi (right positive), \
     lean torque T_phi, steer torque T_delta = -M_psi; state [lean, steer, lean_rate, steer_rate]";

/// Negates the roll–steer couplings (`delta = -psi`); adding zero turns a
/// negated zero into a plain one.
pub fn flip(a: Matrix) -> Matrix {
    [[a[0][0] + 0.0, -a[0][1] + 0.0], [-a[1][0] + 0.0, a[1][1] + 0.0]]
}

/// One bicycle at one speed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plant {
    /// The speed, base units (m/s or in/s).
    pub speed: f64,
    /// Mass matrix.
    pub m: Matrix,
    /// Damping matrix at this speed.
    pub c: Matrix,
    /// Stiffness matrix at this speed.
    pub k: Matrix,
}

impl Plant {
    /// The model at speed `v` (base units).
    pub fn at(model: &SpeedModel, v: f64) -> Result<Plant, DynamicsError> {
        if !v.is_finite() {
            return Err(DynamicsError::Speed(v));
        }
        let [m, c, k] = model.matrices_at(v).map(flip);
        let plant = Plant { speed: v, m, c, k };
        if let Err(SystemError::SingularMass(det)) = mass_determinant(m) {
            return Err(DynamicsError::SingularMass(det));
        }
        if [m, c, k]
            .as_flattened()
            .as_flattened()
            .iter()
            .any(|x| !x.is_finite())
        {
            return Err(DynamicsError::NotFinite(v));
        }
        Ok(plant)
    }

    /// `M s^2 + C s + K` at a complex `s`.
    pub fn laplace(&self, s: Complex) -> [[Complex; 2]; 2] {
        std::array::from_fn(|i| {
            std::array::from_fn(|j| s * s * self.m[i][j] + s * self.c[i][j] + self.k[i][j])
        })
    }

    /// `A = [[0, I], [-M^-1 K, -M^-1 C]]` ([`first_order`]).
    pub fn state_matrix(&self) -> StateMatrix {
        first_order(self.m, self.c, self.k).expect("Plant::at checked that M is invertible")
    }

    /// `B = [0; M^-1]`.
    pub fn input_matrix(&self) -> InputMatrix {
        let inv = mass_inverse(self.m).expect("Plant::at checked that M is invertible");
        let mut b = InputMatrix::zeros();
        for i in 0..2 {
            for j in 0..2 {
                b[(2 + i, j)] = inv[(i, j)];
            }
        }
        b
    }
}
