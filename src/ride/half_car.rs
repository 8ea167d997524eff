//! The 5-DOF half vehicle as matrices (spec §1) and as a continuous-time state space.
//!
//! Coordinates `q = [zb, θ, ze, zf, zr]` (m, rad; up and nose-up positive), road input `u = [qf, qr]` (m).
//! `M q̈ + C q̇ + K q = Kq u + Cq u̇ + e₃ P(t)`. State `x = [q, q̇, c, s]` where `(c, s) = (cos ωt, sin ωt)`
//! is the engine oscillator, so the engine force `P = U ω² c` is part of the linear system and is
//! integrated exactly with it, followed by the ISO 2631-1 weighting filters (Wk on the seat acceleration,
//! We on the pitch acceleration), so the weighted signals are as exact as the rest.

use nalgebra::{SMatrix, SVector};

use super::comfort::{FilterStateSpace, Weighting};
use super::params::VehicleParams;

/// Degrees of freedom.
pub const NQ: usize = 5;
/// Order of the Wk (seat, vertical) and We (pitch) weighting filters.
pub const N_WK: usize = 8;
pub const N_WE: usize = 6;
/// States: positions, velocities, engine oscillator, Wk filter, We filter.
pub const NX: usize = 2 * NQ + 2 + N_WK + N_WE;
/// First state of the Wk and We filters.
pub const WK0: usize = 2 * NQ + 2;
pub const WE0: usize = WK0 + N_WK;
/// Road inputs (front, rear).
pub const NU: usize = 2;

pub type Mat5 = SMatrix<f64, NQ, NQ>;
pub type Mat5x2 = SMatrix<f64, NQ, NU>;
pub type StateMatrix = SMatrix<f64, NX, NX>;
pub type InputMatrix = SMatrix<f64, NX, NU>;
pub type State = SVector<f64, NX>;
pub type Input = SVector<f64, NU>;
pub type OutputRow = SMatrix<f64, 1, NX>;

/// Index of each coordinate in `q`.
pub mod dof {
    pub const BODY: usize = 0;
    pub const PITCH: usize = 1;
    pub const ENGINE: usize = 2;
    pub const FRONT: usize = 3;
    pub const REAR: usize = 4;
}

/// Index of the engine oscillator states in `x`.
pub const OSC_COS: usize = 2 * NQ;
pub const OSC_SIN: usize = 2 * NQ + 1;

/// Mass, damping and stiffness matrices and the road input matrices.
#[derive(Clone, Debug, PartialEq)]
pub struct Matrices {
    pub m: Mat5,
    pub c: Mat5,
    pub k: Mat5,
    pub kq: Mat5x2,
    pub cq: Mat5x2,
}

/// Assemble `K` (or `C`) from the element values: the same pattern for stiffness and damping (spec §1).
fn assemble(front: f64, rear: f64, mount: f64, tire_front: f64, tire_rear: f64, p: &VehicleParams) -> Mat5 {
    let (a, b, e) = (p.front_axle, p.rear_axle, p.engine_mount);
    let (f, r, m) = (front, rear, mount);
    let upper = [
        [f + r + m, f * a - r * b + m * e, -m, -f, -r],
        [0.0, f * a * a + r * b * b + m * e * e, -m * e, -f * a, r * b],
        [0.0, 0.0, m, 0.0, 0.0],
        [0.0, 0.0, 0.0, f + tire_front, 0.0],
        [0.0, 0.0, 0.0, 0.0, r + tire_rear],
    ];
    Mat5::from_fn(|i, j| if i <= j { upper[i][j] } else { upper[j][i] })
}

impl Matrices {
    pub fn new(p: &VehicleParams) -> Self {
        let kt = 2.0 * p.tire.stiffness();
        let ct = p.tire.damping;
        let m = Mat5::from_diagonal(&SVector::from([
            p.body_mass,
            p.pitch_inertia,
            p.engine_mass,
            p.front_axle_mass,
            p.rear_axle_mass,
        ]));
        let k = assemble(p.front_stiffness, p.rear_stiffness, p.mount_stiffness, kt, kt, p);
        let c = assemble(p.front_damping, p.rear_damping, p.mount_damping, ct, ct, p);
        let mut kq = Mat5x2::zeros();
        kq[(dof::FRONT, 0)] = kt;
        kq[(dof::REAR, 1)] = kt;
        let mut cq = Mat5x2::zeros();
        cq[(dof::FRONT, 0)] = ct;
        cq[(dof::REAR, 1)] = ct;
        Self { m, c, k, kq, cq }
    }

    /// Static deflection under a constant road height: `q = K⁻¹ Kq u`.
    pub fn static_position(&self, u: &Input) -> SVector<f64, NQ> {
        // K is symmetric positive definite for valid parameters (every element spring > 0).
        let chol = self.k.cholesky().expect("K is positive definite for validated parameters");
        chol.solve(&(self.kq * u))
    }
}

/// `ẋ = A x + B u + Bw u̇`, with the engine oscillator inside `A`.
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace {
    pub a: StateMatrix,
    pub b: InputMatrix,
    pub bw: InputMatrix,
}

impl StateSpace {
    pub fn new(mats: &Matrices, p: &VehicleParams) -> Self {
        let minv = Mat5::from_diagonal(&mats.m.diagonal().map(|v| 1.0 / v));
        let mut a = StateMatrix::zeros();
        a.fixed_view_mut::<NQ, NQ>(0, NQ).copy_from(&Mat5::identity());
        a.fixed_view_mut::<NQ, NQ>(NQ, 0).copy_from(&(-minv * mats.k));
        a.fixed_view_mut::<NQ, NQ>(NQ, NQ).copy_from(&(-minv * mats.c));
        let omega = p.engine.omega();
        a[(NQ + dof::ENGINE, OSC_COS)] = p.engine.amplitude() / p.engine_mass;
        a[(OSC_COS, OSC_SIN)] = -omega;
        a[(OSC_SIN, OSC_COS)] = omega;
        let mut b = InputMatrix::zeros();
        b.fixed_view_mut::<NQ, NU>(NQ, 0).copy_from(&(minv * mats.kq));
        let mut bw = InputMatrix::zeros();
        bw.fixed_view_mut::<NQ, NU>(NQ, 0).copy_from(&(minv * mats.cq));
        // Body accelerations depend on the state only (the road acts on the axles), so the filters' inputs
        // are rows of A.
        let seat = seat_row(&a, p.seat);
        let pitch = a.fixed_view::<1, NX>(NQ + dof::PITCH, 0).into_owned();
        add_filter(&mut a, &Weighting::Wk.state_space(), WK0, &seat);
        add_filter(&mut a, &Weighting::We.state_space(), WE0, &pitch);
        Self { a, b, bw }
    }
}

fn seat_row(a: &StateMatrix, seat: f64) -> OutputRow {
    a.fixed_view::<1, NX>(NQ + dof::BODY, 0) + a.fixed_view::<1, NX>(NQ + dof::PITCH, 0) * seat
}

/// Filter states at `first..first + order` driven by the signal `input · x`.
fn add_filter(a: &mut StateMatrix, f: &FilterStateSpace, first: usize, input: &OutputRow) {
    let n = f.order();
    for i in 0..n {
        for j in 0..n {
            a[(first + i, first + j)] = f.a[(i, j)];
        }
        for j in 0..NX {
            a[(first + i, j)] += f.b[i] * input[j];
        }
    }
}

/// Output row of a filter: `y = cᵀ x_f + d · input`.
fn filter_output(f: &FilterStateSpace, first: usize, input: &OutputRow) -> OutputRow {
    let mut row = input * f.d;
    for i in 0..f.order() {
        row[first + i] += f.c[i];
    }
    row
}

/// Linear output maps `y = Cx·x + Du·u + Dw·u̇`, one row per output.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputMap {
    pub cx: OutputRow,
    pub du: SMatrix<f64, 1, NU>,
    pub dw: SMatrix<f64, 1, NU>,
}

impl OutputMap {
    fn from_row(cx: OutputRow) -> Self {
        Self { cx, du: SMatrix::zeros(), dw: SMatrix::zeros() }
    }

    fn state(i: usize) -> Self {
        let mut cx = OutputRow::zeros();
        cx[i] = 1.0;
        Self { cx, du: SMatrix::zeros(), dw: SMatrix::zeros() }
    }

    fn combine(terms: &[(f64, &OutputMap)]) -> Self {
        let mut out = Self { cx: OutputRow::zeros(), du: SMatrix::zeros(), dw: SMatrix::zeros() };
        for (k, m) in terms {
            out.cx += m.cx * *k;
            out.du += m.du * *k;
            out.dw += m.dw * *k;
        }
        out
    }

    pub fn eval(&self, x: &State, u: &Input, w: &Input) -> f64 {
        (self.cx * x)[0] + (self.du * u)[0] + (self.dw * w)[0]
    }
}

/// Which physical quantity an output is; [`Outputs::map`] gives its linear map.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Quantity {
    Position(usize),
    Velocity(usize),
    Acceleration(usize),
    SeatAcceleration,
    EngineForce,
    /// Compression-positive travel of the front suspension, rear suspension, engine mount.
    FrontTravel,
    RearTravel,
    MountTravel,
    /// Dynamic tyre load, compression positive.
    FrontTireLoad,
    RearTireLoad,
    /// ISO 2631-1 Wk-weighted seat acceleration, m/s².
    WeightedSeat,
    /// ISO 2631-1 We-weighted pitch acceleration, rad/s².
    WeightedPitch,
}

/// The linear output maps of a vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    accel: [OutputMap; NQ],
    seat: f64,
    a: f64,
    b: f64,
    e: f64,
    force: f64,
    tire_k: f64,
    tire_c: f64,
    weighted_seat: OutputRow,
    weighted_pitch: OutputRow,
}

impl Outputs {
    pub fn new(ss: &StateSpace, p: &VehicleParams) -> Self {
        // q̈ is the lower half of ẋ = A x + B u + Bw u̇.
        let accel = std::array::from_fn(|i| OutputMap {
            cx: ss.a.fixed_view::<1, NX>(NQ + i, 0).into_owned(),
            du: ss.b.fixed_view::<1, NU>(NQ + i, 0).into_owned(),
            dw: ss.bw.fixed_view::<1, NU>(NQ + i, 0).into_owned(),
        });
        Self {
            accel,
            seat: p.seat,
            a: p.front_axle,
            b: p.rear_axle,
            e: p.engine_mount,
            force: p.engine.amplitude(),
            tire_k: 2.0 * p.tire.stiffness(),
            tire_c: p.tire.damping,
            weighted_seat: filter_output(&Weighting::Wk.state_space(), WK0, &seat_row(&ss.a, p.seat)),
            weighted_pitch: filter_output(
                &Weighting::We.state_space(),
                WE0,
                &ss.a.fixed_view::<1, NX>(NQ + dof::PITCH, 0).into_owned(),
            ),
        }
    }

    pub fn map(&self, q: Quantity) -> OutputMap {
        use dof::*;
        let pos = |i| OutputMap::state(i);
        let vel = |i| OutputMap::state(NQ + i);
        match q {
            Quantity::Position(i) => pos(i),
            Quantity::Velocity(i) => vel(i),
            Quantity::Acceleration(i) => self.accel[i].clone(),
            Quantity::SeatAcceleration => {
                OutputMap::combine(&[(1.0, &self.accel[BODY]), (self.seat, &self.accel[PITCH])])
            }
            Quantity::EngineForce => OutputMap::combine(&[(self.force, &OutputMap::state(OSC_COS))]),
            // travel = −Δ, Δf = zb + aθ − zf, Δr = zb − bθ − zr, Δm = ze − zb − eθ
            Quantity::FrontTravel => {
                OutputMap::combine(&[(-1.0, &pos(BODY)), (-self.a, &pos(PITCH)), (1.0, &pos(FRONT))])
            }
            Quantity::RearTravel => {
                OutputMap::combine(&[(-1.0, &pos(BODY)), (self.b, &pos(PITCH)), (1.0, &pos(REAR))])
            }
            Quantity::MountTravel => {
                OutputMap::combine(&[(-1.0, &pos(ENGINE)), (1.0, &pos(BODY)), (self.e, &pos(PITCH))])
            }
            Quantity::FrontTireLoad => self.tire_load(FRONT, 0),
            Quantity::RearTireLoad => self.tire_load(REAR, 1),
            Quantity::WeightedSeat => OutputMap::from_row(self.weighted_seat),
            Quantity::WeightedPitch => OutputMap::from_row(self.weighted_pitch),
        }
    }

    /// `F = kt (q − z) + ct (q̇ − ż)`.
    fn tire_load(&self, axle: usize, wheel: usize) -> OutputMap {
        let mut m = OutputMap::combine(&[(-self.tire_k, &OutputMap::state(axle)), (-self.tire_c, &OutputMap::state(NQ + axle))]);
        m.du[wheel] = self.tire_k;
        m.dw[wheel] = self.tire_c;
        m
    }
}
