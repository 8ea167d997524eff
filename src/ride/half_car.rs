//! The 5-DOF half vehicle as matrices (docs/model/vehicle.md) and as a continuous-time state space.
//!
//! Coordinates `q = [zb, θ, ze, zf, zr]` (m, rad; up and nose-up positive), road input `u = [qf, qr]` (m).
//! `M q̈ + C q̇ + K q = Kq u + Cq u̇ + e₃ P(t)`. State `x = [q, q̇, c, s]` where `(c, s) = (cos ωt, sin ωt)`
//! is the engine oscillator, so the engine force `P = U ω² c` is part of the linear system and is
//! integrated exactly with it, followed by the ISO 2631-1 weighting filters (Wk on the seat acceleration,
//! We on the pitch acceleration), so the weighted signals are as exact as the rest.

use nalgebra::{SMatrix, SVector};

use super::comfort::{FilterStateSpace, Weighting};
use super::mode::{Mode, StopState};
pub use super::output_matrix::OutputMatrix;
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
pub type Vec5 = SVector<f64, NQ>;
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
    /// Constant generalised forces of the mode (N, N·m): minus the static load on an airborne axle, the preload
    /// of an engaged stop (docs/model/contact.md), the offset of a damper piece that does not pass through 0 (docs/model/dampers.md). Zero in the
    /// linear model.
    pub f0: Vec5,
}

/// `d` with `Δ = d·q` for the front (0) and rear (1) suspension deflection; travel is `−Δ`.
pub fn suspension_row(axle: usize, p: &VehicleParams) -> Vec5 {
    if axle == 0 {
        Vec5::from([1.0, p.front_axle, 0.0, -1.0, 0.0])
    } else {
        Vec5::from([1.0, -p.rear_axle, 0.0, 0.0, -1.0])
    }
}

/// The damper of `axle` in `mode` as the line `F = rate·v + offset` (N·s/m, N) of its piece of the curve (docs/model/dampers.md);
/// on the default curve's first piece exactly `(c, 0)`.
pub fn damper_line(p: &VehicleParams, mode: Mode, axle: usize) -> (f64, f64) {
    let curve = &p.dampers[axle];
    let (slope, offset) = mode.axles[axle].damper.line(curve.rebound_ratio, curve.high_speed_ratio);
    let c = p.damping(axle);
    let rate = if slope == 1.0 { c } else { c * slope };
    let offset = if offset == 0.0 { 0.0 } else { c * offset * curve.knee_velocity };
    (rate, offset)
}

/// Assemble `K` (or `C`) from the element values: the same pattern for stiffness and damping (docs/model/vehicle.md).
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
    /// The linear model of docs/model/vehicle.md (both tyres on the road, both suspensions free).
    pub fn new(p: &VehicleParams) -> Self {
        Self::for_mode(p, Mode::BASE)
    }

    /// The matrices of one mode of docs/model/contact.md: an airborne axle loses its tyre spring and damper and carries minus
    /// its static load; an engaged stop adds its rate to the suspension's and its preload to `f0`.
    pub fn for_mode(p: &VehicleParams, mode: Mode) -> Self {
        let kt_road = 2.0 * p.tire.stiffness();
        let ct_road = p.tire.damping;
        let tyre = |axle: usize, v: f64| if mode.axles[axle].airborne { 0.0 } else { v };
        let (ktf, ktr) = (tyre(0, kt_road), tyre(1, kt_road));
        let (ctf, ctr) = (tyre(0, ct_road), tyre(1, ct_road));
        let kstop = p.limits.stop_stiffness;
        let spring = |axle: usize, k: f64| {
            if mode.axles[axle].stop == StopState::Free {
                k
            } else {
                k + kstop
            }
        };
        let m = Mat5::from_diagonal(&SVector::from([
            p.body_mass,
            p.pitch_inertia,
            p.engine_mass,
            p.front_axle_mass,
            p.rear_axle_mass,
        ]));
        let k = assemble(spring(0, p.front_stiffness), spring(1, p.rear_stiffness), p.mount_stiffness, ktf, ktr, p);
        let damper = |axle: usize| damper_line(p, mode, axle);
        let c = assemble(damper(0).0, damper(1).0, p.mount_damping, ctf, ctr, p);
        let mut kq = Mat5x2::zeros();
        kq[(dof::FRONT, 0)] = ktf;
        kq[(dof::REAR, 1)] = ktr;
        let mut cq = Mat5x2::zeros();
        cq[(dof::FRONT, 0)] = ctf;
        cq[(dof::REAR, 1)] = ctr;
        let mut f0 = Vec5::zeros();
        let statics = p.static_axle_loads();
        for (axle, am) in mode.axles.iter().enumerate() {
            if am.airborne {
                // The road no longer carries the axle's share of the weight.
                f0[[dof::FRONT, dof::REAR][axle]] -= statics[axle];
            }
            // Stop potential ½ kstop (s ∓ travel)², s = −d·q: generalised force −kstop (d·q ± travel) dᵀ.
            let d = suspension_row(axle, p);
            match am.stop {
                StopState::Free => {}
                StopState::Bump => f0 -= d * (kstop * p.limits.bump_travel[axle]),
                StopState::Rebound => f0 += d * (kstop * p.limits.rebound_travel[axle]),
            }
            // A compression force F between body and axle is the generalised force F·d (as the stop's above).
            let offset = damper(axle).1;
            if offset != 0.0 {
                f0 += d * offset;
            }
        }
        Self { m, c, k, kq, cq, f0 }
    }

    /// Static deflection under a constant road height: `q = K⁻¹ Kq u`.
    pub fn static_position(&self, u: &Input) -> SVector<f64, NQ> {
        // K is symmetric positive definite for valid parameters (every element spring > 0).
        let chol = self.k.cholesky().expect("K is positive definite for validated parameters");
        chol.solve(&(self.kq * u))
    }
}

/// `ẋ = A x + B u + Bw u̇ + c0`, with the engine oscillator inside `A`; `c0` is the constant term of a mode of
/// docs/model/contact.md (zero in the linear model).
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace {
    pub a: StateMatrix,
    pub b: InputMatrix,
    pub bw: InputMatrix,
    pub c0: State,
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
        let mut c0 = State::zeros();
        if mats.f0 != Vec5::zeros() {
            let acc = minv * mats.f0;
            c0.fixed_rows_mut::<NQ>(NQ).copy_from(&acc);
            // The filters see the constant part of the accelerations they weight.
            let seat_c = acc[dof::BODY] + p.seat * acc[dof::PITCH];
            for (f, first, input) in
                [(Weighting::Wk.state_space(), WK0, seat_c), (Weighting::We.state_space(), WE0, acc[dof::PITCH])]
            {
                for i in 0..f.order() {
                    c0[first + i] += f.b[i] * input;
                }
            }
        }
        Self { a, b, bw, c0 }
    }

    /// Whether the mode has a constant term.
    pub fn is_affine(&self) -> bool {
        self.c0 != State::zeros()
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

/// Affine output maps `y = Cx·x + Du·u + Dw·u̇ + d0`, one row per output (`d0` is zero in the linear model).
#[derive(Clone, Debug, PartialEq)]
pub struct OutputMap {
    pub cx: OutputRow,
    pub du: SMatrix<f64, 1, NU>,
    pub dw: SMatrix<f64, 1, NU>,
    pub d0: f64,
}

impl OutputMap {
    fn from_row(cx: OutputRow) -> Self {
        Self { cx, du: SMatrix::zeros(), dw: SMatrix::zeros(), d0: 0.0 }
    }

    pub(super) fn constant(d0: f64) -> Self {
        Self { cx: OutputRow::zeros(), du: SMatrix::zeros(), dw: SMatrix::zeros(), d0 }
    }

    fn state(i: usize) -> Self {
        let mut cx = OutputRow::zeros();
        cx[i] = 1.0;
        Self::from_row(cx)
    }

    fn combine(terms: &[(f64, &OutputMap)]) -> Self {
        let mut out = Self::constant(0.0);
        for (k, m) in terms {
            out.cx += m.cx * *k;
            out.du += m.du * *k;
            out.dw += m.dw * *k;
            out.d0 += m.d0 * *k;
        }
        out
    }

    #[inline]
    pub fn eval(&self, x: &State, u: &Input, w: &Input) -> f64 {
        let y = self.eval_linear(x, u, w);
        // Added only when there is one, so the linear model's values stay bit for bit (−0 + 0 would be +0).
        if self.d0 != 0.0 {
            y + self.d0
        } else {
            y
        }
    }

    /// The linear part alone (the map's rate: applied to `(ẋ, u̇, 0)` it gives the output's time derivative).
    #[inline]
    pub fn eval_linear(&self, x: &State, u: &Input, w: &Input) -> f64 {
        // `du·u` and `dw·w` spelt out as nalgebra's 1×2 product forms them (its terms are exact products, summed once),
        // without its general-product call.
        let cx: &[f64; NX] = self.cx.as_slice().try_into().expect("a row of NX");
        dot(cx, &x.data.0[0]) + (self.du[0] * u[0] + self.du[1] * u[1]) + (self.dw[0] * w[0] + self.dw[1] * w[1])
    }
}

/// `a · b` with four running sums, which the compiler keeps in vector registers (a 1×26 by 26×1 `Mul` goes through
/// nalgebra's general product and cost 14 % of a run's profile): lane `k` sums the products `4j + k`, the lanes are
/// added pairwise, then the two products past the last group of four, as one sum.
#[inline(always)]
fn dot(a: &[f64; NX], b: &[f64; NX]) -> f64 {
    const GROUPS: usize = NX / 4;
    const _: () = assert!(NX - 4 * GROUPS == 2, "the tail below is two products");
    let mut s = [0.0; 4];
    for j in 0..GROUPS {
        for k in 0..4 {
            s[k] += a[4 * j + k] * b[4 * j + k];
        }
    }
    let tail = a[4 * GROUPS] * b[4 * GROUPS] + a[4 * GROUPS + 1] * b[4 * GROUPS + 1];
    (s[0] + s[1]) + (s[2] + s[3]) + tail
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
    /// Force of the front / rear bump (+) or rebound (−) stop, N.
    FrontStopForce,
    RearStopForce,
    /// Force of the front / rear damper, compression +, N (docs/model/dampers.md).
    FrontDamperForce,
    RearDamperForce,
}

/// The output maps of a vehicle in one mode.
#[derive(Clone, Debug, PartialEq)]
pub struct Outputs {
    accel: [OutputMap; NQ],
    mode: Mode,
    static_loads: [f64; 2],
    stop_stiffness: f64,
    bump_travel: [f64; 2],
    rebound_travel: [f64; 2],
    /// The damper line `(rate, offset)` of each axle in this mode.
    damper_lines: [(f64, f64); 2],
    seat: f64,
    a: f64,
    b: f64,
    e: f64,
    force: f64,
    tire_k: f64,
    tire_c: f64,
    weighted_seat: OutputMap,
    weighted_pitch: OutputMap,
}

impl Outputs {
    /// The linear model's outputs.
    pub fn new(ss: &StateSpace, p: &VehicleParams) -> Self {
        Self::for_mode(ss, p, Mode::BASE)
    }

    /// The outputs of `mode`, whose state space is `ss`.
    pub fn for_mode(ss: &StateSpace, p: &VehicleParams, mode: Mode) -> Self {
        // q̈ is the lower half of ẋ = A x + B u + Bw u̇ + c0.
        let accel = std::array::from_fn(|i| OutputMap {
            cx: ss.a.fixed_view::<1, NX>(NQ + i, 0).into_owned(),
            du: ss.b.fixed_view::<1, NU>(NQ + i, 0).into_owned(),
            dw: ss.bw.fixed_view::<1, NU>(NQ + i, 0).into_owned(),
            d0: ss.c0[NQ + i],
        });
        let seat_c = ss.c0[NQ + dof::BODY] + p.seat * ss.c0[NQ + dof::PITCH];
        let mut weighted_seat =
            OutputMap::from_row(filter_output(&Weighting::Wk.state_space(), WK0, &seat_row(&ss.a, p.seat)));
        weighted_seat.d0 = Weighting::Wk.state_space().d * seat_c;
        let mut weighted_pitch = OutputMap::from_row(filter_output(
            &Weighting::We.state_space(),
            WE0,
            &ss.a.fixed_view::<1, NX>(NQ + dof::PITCH, 0).into_owned(),
        ));
        weighted_pitch.d0 = Weighting::We.state_space().d * ss.c0[NQ + dof::PITCH];
        Self {
            accel,
            mode,
            static_loads: p.static_axle_loads(),
            stop_stiffness: p.limits.stop_stiffness,
            bump_travel: p.limits.bump_travel,
            rebound_travel: p.limits.rebound_travel,
            damper_lines: [0, 1].map(|axle| damper_line(p, mode, axle)),
            seat: p.seat,
            a: p.front_axle,
            b: p.rear_axle,
            e: p.engine_mount,
            force: p.engine.amplitude(),
            tire_k: 2.0 * p.tire.stiffness(),
            tire_c: p.tire.damping,
            weighted_seat,
            weighted_pitch,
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
            Quantity::RearTravel => OutputMap::combine(&[(-1.0, &pos(BODY)), (self.b, &pos(PITCH)), (1.0, &pos(REAR))]),
            Quantity::MountTravel => {
                OutputMap::combine(&[(-1.0, &pos(ENGINE)), (1.0, &pos(BODY)), (self.e, &pos(PITCH))])
            }
            Quantity::FrontTireLoad => self.tire_load(FRONT, 0),
            Quantity::RearTireLoad => self.tire_load(REAR, 1),
            Quantity::WeightedSeat => self.weighted_seat.clone(),
            Quantity::WeightedPitch => self.weighted_pitch.clone(),
            Quantity::FrontStopForce => self.stop_force(0, self.map(Quantity::FrontTravel)),
            Quantity::RearStopForce => self.stop_force(1, self.map(Quantity::RearTravel)),
            // The travel's rate: the same combination of the velocities.
            Quantity::FrontDamperForce => self
                .damper_force(0, OutputMap::combine(&[(-1.0, &vel(BODY)), (-self.a, &vel(PITCH)), (1.0, &vel(FRONT))])),
            Quantity::RearDamperForce => self
                .damper_force(1, OutputMap::combine(&[(-1.0, &vel(BODY)), (self.b, &vel(PITCH)), (1.0, &vel(REAR))])),
        }
    }

    /// `rate·v + offset` of the damper's piece, `v` the travel's rate.
    fn damper_force(&self, axle: usize, velocity: OutputMap) -> OutputMap {
        let (rate, offset) = self.damper_lines[axle];
        OutputMap::combine(&[(rate, &velocity), (offset, &OutputMap::constant(1.0))])
    }

    /// `kstop (s − bump travel)` on the bump stop, `kstop (s + rebound travel)` on the rebound stop, else 0.
    fn stop_force(&self, axle: usize, travel: OutputMap) -> OutputMap {
        let k = self.stop_stiffness;
        match self.mode.axles[axle].stop {
            StopState::Free => OutputMap::constant(0.0),
            StopState::Bump => {
                OutputMap::combine(&[(k, &travel), (-k * self.bump_travel[axle], &OutputMap::constant(1.0))])
            }
            StopState::Rebound => {
                OutputMap::combine(&[(k, &travel), (k * self.rebound_travel[axle], &OutputMap::constant(1.0))])
            }
        }
    }

    /// `F = kt (q − z) + ct (q̇ − ż)` on the road; minus the static load in the air.
    fn tire_load(&self, axle: usize, wheel: usize) -> OutputMap {
        if self.mode.axles[wheel].airborne {
            return OutputMap::constant(-self.static_loads[wheel]);
        }
        let mut m = OutputMap::combine(&[
            (-self.tire_k, &OutputMap::state(axle)),
            (-self.tire_c, &OutputMap::state(NQ + axle)),
        ]);
        m.du[wheel] = self.tire_k;
        m.dw[wheel] = self.tire_c;
        m
    }
}
