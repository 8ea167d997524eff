//! Exact discretisation of `ẋ = A x + B u + Bw u̇` for an input that is linear in time over the step
//! (first-order hold), by the matrix exponential of the Van Loan block matrix (docs/model/discretisation.md).

use super::half_car::{Input, InputMatrix, State, StateMatrix, StateSpace, NU, NX, N_WE, N_WK, WE0, WK0};
use nalgebra::SMatrix;
use std::sync::LazyLock;

use super::shared_lru::{SharedLru, StoreStats};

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
    /// The same step by blocks for [`Discrete::step`], where the structure allows.
    kernel: Kernel,
}

/// Bound of the process-wide store of discretisations, bytes: some 950 of them (a key and its value: 17 KiB).
pub const SHARED_DISCRETE_LIMIT: usize = 16 << 20;

/// Discretisations by the exact bits of `(A, B, Bw, c0, h)`, shared by the instances of the process: a second
/// instance with the same parameters (or a parameter set back to a value it had) pays no matrix exponential.
static SHARED: LazyLock<SharedLru<Vec<u64>, Discrete>> = LazyLock::new(|| SharedLru::new(SHARED_DISCRETE_LIMIT));

/// The store's key: every entry of the state space and the step, as bits (so −0 ≠ +0 and each NaN is its own).
fn shared_key(ss: &StateSpace, h: f64) -> Vec<u64> {
    let entries = ss.a.iter().chain(ss.b.iter()).chain(ss.bw.iter()).chain(ss.c0.iter());
    entries.chain(std::iter::once(&h)).map(|v| v.to_bits()).collect()
}

/// What the store holds and has answered in this process.
pub fn shared_discretizations() -> StoreStats {
    SHARED.stats()
}

/// Sets the store's bound in bytes for the rest of the process (0: every discretisation computed afresh).
pub fn set_shared_discretization_limit(bytes: usize) {
    SHARED.set_limit(bytes);
}

/// Empties the store (for benchmarks of a first instance).
pub fn clear_shared_discretizations() {
    SHARED.clear();
}

/// Gives the store's memory back (see `SharedLru::release`); `false` if another thread held it.
pub(crate) fn release_shared_discretizations() -> bool {
    SHARED.release()
}

impl Discrete {
    /// The exact step of `h` for `ss`: from the process's store if an instance computed it already (the same bits:
    /// the value is a pure function of the key), else computed and kept there.
    pub fn new(ss: &StateSpace, h: f64) -> Self {
        let key = shared_key(ss, h);
        let key_bytes = std::mem::size_of_val(&key[..]);
        let bytes = |d: &Discrete| key_bytes + std::mem::size_of::<Discrete>() + d.kernel.heap_bytes();
        (*SHARED.get_or_insert_with(key, || Self::compute(ss, h), bytes)).clone()
    }

    /// [`Discrete::new`] without the store.
    pub fn compute(ss: &StateSpace, h: f64) -> Self {
        let (phi, gamma_u, gamma_w, gamma_c) = if ss.is_affine() {
            let e = augmented_affine(ss, h).exp();
            (
                e.fixed_view::<NX, NX>(0, 0).into_owned(),
                e.fixed_view::<NX, NU>(0, NX).into_owned(),
                e.fixed_view::<NX, NU>(0, NX + NU).into_owned(),
                Some(e.fixed_view::<NX, 1>(0, NA).into_owned()),
            )
        } else {
            let e = augmented(ss, h).exp();
            (
                e.fixed_view::<NX, NX>(0, 0).into_owned(),
                e.fixed_view::<NX, NU>(0, NX).into_owned(),
                e.fixed_view::<NX, NU>(0, NX + NU).into_owned(),
                None,
            )
        };
        let reach = Reach::of(ss);
        let mut d = Self { h, phi, gamma_u, gamma_w, gamma_c, kernel: Kernel::Dense };
        d.clear_unreachable(&reach);
        d.kernel = Kernel::new(&d, &reach);
        d
    }

    /// Entries a state or input cannot reach through `A` are exactly zero in `e^{Ah}` and its integrals; the
    /// matrix exponential leaves rounding there (the Padé solve mixes the blocks), which is set to its exact 0.
    fn clear_unreachable(&mut self, reach: &Reach) {
        for j in 0..NX {
            for i in (0..NX).filter(|&i| !reach.state[j][i]) {
                self.phi[(i, j)] = 0.0;
            }
        }
        for i in (0..NX).filter(|&i| !reach.input[i]) {
            self.gamma_u.row_mut(i).fill(0.0);
            self.gamma_w.row_mut(i).fill(0.0);
        }
        if let Some(c) = &mut self.gamma_c {
            for i in (0..NX).filter(|&i| !reach.constant[i]) {
                c[i] = 0.0;
            }
        }
    }

    /// `u` is the input at the start of the step, `w` its (constant) rate over the step.
    #[inline]
    pub fn step(&self, x: &State, u: &Input, w: &Input) -> State {
        match &self.kernel {
            Kernel::Blocked(b) => b.step(x, u, w),
            Kernel::Dense => self.step_dense(x, u, w),
        }
    }

    /// Whether [`Discrete::step`] runs by blocks (the structure of docs/model/vehicle.md confirmed) rather than densely.
    pub fn is_blocked(&self) -> bool {
        matches!(self.kernel, Kernel::Blocked(_))
    }

    /// The step as three dense products (the form before [`Kernel`]; kept for the benchmarks and tests).
    #[allow(clippy::op_ref)] // by reference: `self.phi * x` copies the 26×26 matrix on every step
    pub fn step_dense(&self, x: &State, u: &Input, w: &Input) -> State {
        let y = &self.phi * x + &self.gamma_u * u + &self.gamma_w * w;
        match &self.gamma_c {
            Some(c) => y + c,
            None => y,
        }
    }
}

/// Which states each state, the inputs and the constant term can reach through the graph of `A`
/// (`A[i][k] ≠ 0`: state k drives state i): the structural nonzeros of `e^{Ah}` and of the input responses.
struct Reach {
    /// `state[j][i]`: state j reaches state i (every state reaches itself).
    state: [[bool; NX]; NX],
    /// Some input (road height or its rate) reaches state i.
    input: [bool; NX],
    constant: [bool; NX],
}

impl Reach {
    /// By bit sets (one `u32` of reached states per state) and Warshall's closure: a few thousand operations, so
    /// a parameter change, which discretises again, does not pay for the structure.
    fn of(ss: &StateSpace) -> Self {
        const { assert!(NX <= 32) };
        // drives[k]: the states state k drives directly, and itself.
        let mut reach: [u32; NX] =
            std::array::from_fn(|k| (0..NX).filter(|&i| ss.a[(i, k)] != 0.0).fold(1 << k, |m, i| m | 1 << i));
        for k in 0..NX {
            for j in 0..NX {
                if reach[j] & 1 << k != 0 {
                    reach[j] |= reach[k];
                }
            }
        }
        let from = |seed: u32| (0..NX).filter(|&k| seed & 1 << k != 0).fold(0, |m, k| m | reach[k]);
        let bits = |m: u32| -> [bool; NX] { std::array::from_fn(|i| m & 1 << i != 0) };
        let input_seed = (0..NX)
            .filter(|&i| (0..NU).any(|k| ss.b[(i, k)] != 0.0 || ss.bw[(i, k)] != 0.0))
            .fold(0, |m, i| m | 1 << i);
        let constant_seed = (0..NX).filter(|&i| ss.c0[i] != 0.0).fold(0, |m, i| m | 1 << i);
        Self { state: reach.map(bits), input: bits(from(input_seed)), constant: bits(from(constant_seed)) }
    }
}

/// The vehicle (with the engine oscillator), the Wk filter and the We filter: the blocks of the state.
const NV: usize = WK0;
/// The vehicle block's states and the inputs with their rates: what every row of the step reads.
const NDRIVE: usize = NV + 2 * NU;

/// The step by blocks. The vehicle drives the two ISO filters and nothing drives back, and each filter is driven
/// only by its own signal, so three of `Φ`'s nine blocks are zero: each row block reads the vehicle, the inputs and
/// its own states only (516 products instead of 780), with sizes known to the compiler, which unrolls and
/// vectorises them. Used only where [`Reach`] confirms the structure; otherwise the dense step.
#[derive(Clone, Debug, PartialEq)]
enum Kernel {
    Blocked(Box<Blocked>),
    Dense,
}

#[derive(Clone, Debug, PartialEq)]
struct Blocked {
    vehicle: SMatrix<f64, NV, NDRIVE>,
    wk_drive: SMatrix<f64, N_WK, NDRIVE>,
    wk_own: SMatrix<f64, N_WK, N_WK>,
    we_drive: SMatrix<f64, N_WE, NDRIVE>,
    we_own: SMatrix<f64, N_WE, N_WE>,
    constant: Option<State>,
}

impl Kernel {
    fn heap_bytes(&self) -> usize {
        match self {
            Kernel::Blocked(_) => std::mem::size_of::<Blocked>(),
            Kernel::Dense => 0,
        }
    }

    fn new(d: &Discrete, reach: &Reach) -> Self {
        let blocks = [0..NV, WK0..WE0, WE0..NX];
        let block_of = |i: usize| blocks.iter().position(|b| b.contains(&i)).expect("the blocks cover the state");
        // State j may reach state i only within its own block, or from the vehicle into a filter.
        let structured = (0..NX).all(|j| (0..NX).all(|i| !reach.state[j][i] || block_of(j) == block_of(i) || j < NV));
        if !structured {
            return Kernel::Dense;
        }
        let drive = |rows: std::ops::Range<usize>| {
            let n = rows.len();
            nalgebra::DMatrix::from_fn(n, NDRIVE, |r, c| {
                let i = rows.start + r;
                match c {
                    c if c < NV => d.phi[(i, c)],
                    c if c < NV + NU => d.gamma_u[(i, c - NV)],
                    c => d.gamma_w[(i, c - NV - NU)],
                }
            })
        };
        Kernel::Blocked(Box::new(Blocked {
            vehicle: SMatrix::from_iterator(drive(0..NV).iter().copied()),
            wk_drive: SMatrix::from_iterator(drive(WK0..WE0).iter().copied()),
            wk_own: d.phi.fixed_view::<N_WK, N_WK>(WK0, WK0).into_owned(),
            we_drive: SMatrix::from_iterator(drive(WE0..NX).iter().copied()),
            we_own: d.phi.fixed_view::<N_WE, N_WE>(WE0, WE0).into_owned(),
            constant: d.gamma_c,
        }))
    }
}

impl Blocked {
    #[inline]
    fn step(&self, x: &State, u: &Input, w: &Input) -> State {
        blocked_step(self, x, u, w)
    }
}

/// [`Blocked::step`], compiled also for AVX-512 and AVX2 and chosen at run time by what the CPU has: four or two
/// times the lanes of the portable SSE2 path. No FMA: each row's products are summed in the same order at any
/// vector width, so every path gives the same bits (and the same as aarch64), which a fused multiply-add would not.
#[multiversion::multiversion(targets("x86_64+avx512f+avx2", "x86_64+avx2"))]
fn blocked_step(b: &Blocked, x: &State, u: &Input, w: &Input) -> State {
    let mut v = [0.0; NDRIVE];
    v[..NV].copy_from_slice(&x.as_slice()[..NV]);
    v[NV..NV + NU].copy_from_slice(u.as_slice());
    v[NV + NU..].copy_from_slice(w.as_slice());
    let mut y = b.constant.unwrap_or_else(State::zeros);
    let (vehicle, filters) = y.as_mut_slice().split_at_mut(NV);
    let (wk, we) = filters.split_at_mut(N_WK);
    let (vehicle, wk, we) = (as_array(vehicle), as_array(wk), as_array(we));
    accumulate(vehicle, &b.vehicle, &v);
    accumulate(wk, &b.wk_drive, &v);
    accumulate(wk, &b.wk_own, &x.as_slice()[WK0..WE0]);
    accumulate(we, &b.we_drive, &v);
    accumulate(we, &b.we_own, &x.as_slice()[WE0..]);
    y
}

#[inline(always)]
fn as_array<const R: usize>(s: &mut [f64]) -> &mut [f64; R] {
    s.try_into().expect("the blocks add up to the state")
}

/// `y += m v`, column by column, with the sizes known so that the caller's target features vectorise it.
#[inline(always)]
fn accumulate<const R: usize, const C: usize>(y: &mut [f64; R], m: &SMatrix<f64, R, C>, v: &[f64]) {
    for (column, &vj) in m.as_slice().chunks_exact(R).zip(v) {
        let column: &[f64; R] = column.try_into().expect("a column has R rows");
        for i in 0..R {
            y[i] += column[i] * vj;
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
