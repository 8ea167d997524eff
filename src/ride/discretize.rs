//! Exact discretisation of `ẋ = A x + B u + Bw u̇` for an input that is linear in time over the step
//! (first-order hold), by the matrix exponential of the Van Loan block matrix (spec §5).

use super::half_car::{Input, InputMatrix, State, StateMatrix, StateSpace, NU, NX};
use nalgebra::SMatrix;

/// Size of the Van Loan block matrix `[[A, B, Bw], [0, 0, I], [0, 0, 0]]` acting on `[x; u; u̇]`.
pub const NA: usize = NX + 2 * NU;
pub type Augmented = SMatrix<f64, NA, NA>;

/// The Van Loan block matrix times `h`.
pub fn augmented(ss: &StateSpace, h: f64) -> Augmented {
    let mut z = Augmented::zeros();
    z.fixed_view_mut::<NX, NX>(0, 0).copy_from(&(ss.a * h));
    z.fixed_view_mut::<NX, NU>(0, NX).copy_from(&(ss.b * h));
    z.fixed_view_mut::<NX, NU>(0, NX + NU).copy_from(&(ss.bw * h));
    z.fixed_view_mut::<NU, NU>(NX, NX + NU).copy_from(&(SMatrix::<f64, NU, NU>::identity() * h));
    z
}

/// The Van Loan block matrix with the constant term as one more input (held at 1), times `h`:
/// `[[A, B, Bw, c0], [0, 0, I, 0], [0, 0, 0, 0], [0, 0, 0, 0]]` acting on `[x; u; u̇; 1]`.
pub const NA1: usize = NA + 1;
pub type AugmentedAffine = SMatrix<f64, NA1, NA1>;

pub fn augmented_affine(ss: &StateSpace, h: f64) -> AugmentedAffine {
    let mut z = AugmentedAffine::zeros();
    z.fixed_view_mut::<NA, NA>(0, 0).copy_from(&augmented(ss, h));
    z.fixed_view_mut::<NX, 1>(0, NA).copy_from(&(ss.c0 * h));
    z
}

/// One step of length `h`: `x(t+h) = Φ x(t) + Γu u(t) + Γw u̇ (+ Γc)`, exact when `u` is linear on the step.
#[derive(Clone, Debug, PartialEq)]
pub struct Discrete {
    pub h: f64,
    pub phi: StateMatrix,
    pub gamma_u: InputMatrix,
    pub gamma_w: InputMatrix,
    /// Response to the mode's constant term over the step, `∫₀ʰ e^{Aσ} dσ · c0`; `None` in a mode without one
    /// (the linear model, discretised exactly as before contact and stops existed).
    pub gamma_c: Option<State>,
}

impl Discrete {
    pub fn new(ss: &StateSpace, h: f64) -> Self {
        if ss.is_affine() {
            let e = augmented_affine(ss, h).exp();
            return Self {
                h,
                phi: e.fixed_view::<NX, NX>(0, 0).into_owned(),
                gamma_u: e.fixed_view::<NX, NU>(0, NX).into_owned(),
                gamma_w: e.fixed_view::<NX, NU>(0, NX + NU).into_owned(),
                gamma_c: Some(e.fixed_view::<NX, 1>(0, NA).into_owned()),
            };
        }
        let e = augmented(ss, h).exp();
        Self {
            h,
            phi: e.fixed_view::<NX, NX>(0, 0).into_owned(),
            gamma_u: e.fixed_view::<NX, NU>(0, NX).into_owned(),
            gamma_w: e.fixed_view::<NX, NU>(0, NX + NU).into_owned(),
            gamma_c: None,
        }
    }

    /// `u` is the input at the start of the step, `w` its (constant) rate over the step.
    #[inline]
    #[allow(clippy::op_ref)] // by reference: `self.phi * x` copies the 26×26 matrix on every step
    pub fn step(&self, x: &State, u: &Input, w: &Input) -> State {
        let y = &self.phi * x + &self.gamma_u * u + &self.gamma_w * w;
        match &self.gamma_c {
            Some(c) => y + c,
            None => y,
        }
    }
}

/// The discretisation for the internal step plus a few recent partial steps (communication points between
/// grid points), so a repeating pattern of communication steps costs no matrix exponential per step.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscreteCache {
    pub full: Discrete,
    partial: Vec<Discrete>,
    next_slot: usize,
}

/// Partial-step discretisations kept.
const PARTIAL_SLOTS: usize = 16;

impl DiscreteCache {
    pub fn new(ss: &StateSpace, h: f64) -> Self {
        Self { full: Discrete::new(ss, h), partial: Vec::with_capacity(PARTIAL_SLOTS), next_slot: 0 }
    }

    /// The discretisation for a step of exactly `h` (bitwise key).
    pub fn partial(&mut self, ss: &StateSpace, h: f64) -> &Discrete {
        if let Some(i) = self.partial.iter().position(|d| d.h.to_bits() == h.to_bits()) {
            return &self.partial[i];
        }
        let d = Discrete::new(ss, h);
        let i = if self.partial.len() < PARTIAL_SLOTS {
            self.partial.push(d);
            self.partial.len() - 1
        } else {
            let i = self.next_slot;
            self.partial[i] = d;
            self.next_slot = (i + 1) % PARTIAL_SLOTS;
            i
        };
        &self.partial[i]
    }
}
