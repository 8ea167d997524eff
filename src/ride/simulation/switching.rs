//! The switching functions of the model's boundaries (tyre contact, bump and rebound stops, damper curve bends):
//! what of the parameters they read ([`Limits`]), the quantities of one axle they are made of ([`AxleSignals`]),
//! which boundaries a mode can cross, and the [`Screen`] that decides without a match per boundary whether a
//! piece is far from all of them.

use crate::ride::half_car::{dof, Input, NQ};
use crate::ride::mode::{Boundary, DamperRegion, Mode, StopState, Watch};
use crate::ride::params::VehicleParams;

/// The switching quantities of one axle (docs/model/contact.md) at one instant.
#[derive(Clone, Copy, Debug)]
pub(super) struct AxleSignals {
    /// Tyre force kt·δ + ct·δ̇ (total, N) and its rate.
    pub(super) g: f64,
    pub(super) dg: f64,
    /// kt·δ (N) and its rate.
    pub(super) ktd: f64,
    pub(super) dktd: f64,
    /// Suspension travel, compression + (m), its rate (the damper's velocity v, m/s) and v's rate (m/s²).
    pub(super) s: f64,
    pub(super) ds: f64,
    pub(super) dds: f64,
}

/// Where the damper curve of one axle bends (docs/model/dampers.md), for the switch search.
#[derive(Clone, Copy, Debug)]
pub(super) struct CurveBends {
    /// At v = 0 (r ≠ 1).
    pub(super) zero: bool,
    /// At v = ±vk (h ≠ 1).
    pub(super) knee: bool,
    /// vk, m/s.
    pub(super) vk: f64,
}

/// Half-width of the band around v = 0 inside which the damper keeps its piece, m/s: a run at rest (v ≡ 0) does
/// not sit on its switching surface. Both pieces give 0 N there, so the force is the curve's to this velocity.
pub(super) const DAMPER_ZERO_BAND: f64 = 1e-15;

/// What the switch search needs of the parameters.
#[derive(Clone, Copy, Debug)]
pub(super) struct Limits {
    pub(super) contact: bool,
    pub(super) stops: bool,
    pub(super) kt: f64,
    pub(super) ct: f64,
    pub(super) static_loads: [f64; 2],
    pub(super) bump: [f64; 2],
    pub(super) rebound: [f64; 2],
    pub(super) a: f64,
    pub(super) b: f64,
    pub(super) curves: [CurveBends; 2],
    /// Some damper curve bends: the switch search needs the suspension accelerations.
    pub(super) curved: bool,
}

impl Limits {
    pub(super) fn new(p: &VehicleParams) -> Self {
        Self {
            contact: p.limits.unilateral_contact,
            stops: p.limits.stops,
            kt: 2.0 * p.tire.stiffness(),
            ct: p.tire.damping,
            static_loads: p.static_axle_loads(),
            bump: p.limits.bump_travel,
            rebound: p.limits.rebound_travel,
            a: p.front_axle,
            b: p.rear_axle,
            curves: p.dampers.map(|c| CurveBends {
                zero: c.bends_at_zero(),
                knee: c.bends_at_knee(),
                vk: c.knee_velocity,
            }),
            curved: p.dampers.iter().any(|c| c.is_curved()),
        }
    }

    /// Whether the switching functions' rates need the accelerations.
    pub(super) fn needs_accelerations(&self) -> bool {
        self.ct != 0.0 || self.curved
    }

    /// From positions/velocities `y` (block state), the accelerations `acc` of the coordinates (only used with tyre
    /// damping or a curved damper), road `u` and its rate `w`.
    #[inline(always)]
    pub(super) fn axle(&self, axle: usize, y: &[f64], acc: &[f64; NQ], u: &Input, w: &Input) -> AxleSignals {
        let i = [dof::FRONT, dof::REAR][axle];
        let (z, zd) = (y[i], y[NQ + i]);
        let ktd = self.static_loads[axle] + self.kt * (u[axle] - z);
        let dktd = self.kt * (w[axle] - zd);
        let (zb, th, zbd, thd) = (y[dof::BODY], y[dof::PITCH], y[NQ + dof::BODY], y[NQ + dof::PITCH]);
        // travel = −Δ: front −zb − aθ + zf, rear −zb + bθ + zr
        let arm = if axle == 0 { -self.a } else { self.b };
        AxleSignals {
            g: ktd + self.ct * (w[axle] - zd),
            dg: dktd - self.ct * acc[i],
            ktd,
            dktd,
            s: -zb + arm * th + z,
            ds: -zbd + arm * thd + zd,
            dds: -acc[dof::BODY] + arm * acc[dof::PITCH] + acc[i],
        }
    }

    /// The boundaries `mode` can cross.
    #[inline]
    pub(super) fn watches(&self, mode: Mode) -> impl Iterator<Item = Watch> + '_ {
        (0..2).flat_map(move |axle| {
            let am = mode.axles[axle];
            let tyre = self.contact.then_some(Boundary::Tyre);
            let bump = (self.stops && am.stop != StopState::Rebound).then_some(Boundary::Bump);
            let rebound = (self.stops && am.stop != StopState::Bump).then_some(Boundary::Rebound);
            let c = self.curves[axle];
            // The bends next to the piece the damper is on (docs/model/dampers.md: only where the curve really bends).
            let (zero, comp_knee, reb_knee) = match am.damper {
                DamperRegion::CompressionLow => (c.zero, c.knee, c.knee && !c.zero),
                DamperRegion::CompressionHigh => (false, true, false),
                DamperRegion::ReboundLow => (true, false, c.knee),
                DamperRegion::ReboundHigh => (false, false, true),
            };
            let damper = [
                zero.then_some(Boundary::DamperZero),
                comp_knee.then_some(Boundary::CompressionKnee),
                reb_knee.then_some(Boundary::ReboundKnee),
            ];
            [tyre, bump, rebound].into_iter().chain(damper).flatten().map(move |boundary| Watch { axle, boundary })
        })
    }

    /// Switching function φ of `watch` in `mode` and its rate: the switch happens where φ falls to 0 or below.
    #[inline(always)]
    pub(super) fn phi(&self, watch: Watch, mode: Mode, s: &AxleSignals) -> (f64, f64) {
        let am = mode.axles[watch.axle];
        let (bump, rebound) = (self.bump[watch.axle], self.rebound[watch.axle]);
        match watch.boundary {
            // On the road: the tyre force falls through 0. In the air: back on the road once both δ > 0 and
            // kt·δ + ct·δ̇ > 0, i.e. when min(kt·δ, kt·δ + ct·δ̇) rises through 0.
            Boundary::Tyre if !am.airborne => (s.g, s.dg),
            Boundary::Tyre if s.ktd <= s.g => (-s.ktd, -s.dktd),
            Boundary::Tyre => (-s.g, -s.dg),
            Boundary::Bump if am.stop == StopState::Bump => (s.s - bump, s.ds),
            Boundary::Bump => (bump - s.s, -s.ds),
            Boundary::Rebound if am.stop == StopState::Rebound => (-rebound - s.s, -s.ds),
            Boundary::Rebound => (s.s + rebound, s.ds),
            // Damper: φ is the velocity's distance to the bend, positive on the piece's own side.
            Boundary::DamperZero if am.damper == DamperRegion::ReboundLow => (DAMPER_ZERO_BAND - s.ds, -s.dds),
            Boundary::DamperZero => (s.ds + DAMPER_ZERO_BAND, s.dds),
            Boundary::CompressionKnee if am.damper == DamperRegion::CompressionHigh => {
                (s.ds - self.curves[watch.axle].vk, s.dds)
            }
            Boundary::CompressionKnee => (self.curves[watch.axle].vk - s.ds, -s.dds),
            Boundary::ReboundKnee if am.damper == DamperRegion::ReboundHigh => {
                (-self.curves[watch.axle].vk - s.ds, -s.dds)
            }
            Boundary::ReboundKnee => (s.ds + self.curves[watch.axle].vk, s.dds),
        }
    }
}

/// [`AxleSignals`] as the array the [`Screen`] indexes, in the field order (and a zero: eight, so that an index
/// masked to 0…7 needs no bounds check).
pub(super) type SignalArray = [f64; 8];
pub(super) const G: usize = 0;
pub(super) const DG: usize = 1;
pub(super) const KTD: usize = 2;
pub(super) const DKTD: usize = 3;
pub(super) const S: usize = 4;
pub(super) const DS: usize = 5;
pub(super) const DDS: usize = 6;

impl AxleSignals {
    #[inline(always)]
    pub(super) fn values(&self) -> SignalArray {
        [self.g, self.dg, self.ktd, self.dktd, self.s, self.ds, self.dds, 0.0]
    }
}

/// Where each switching function an axle can have sits in the screen's lanes: a fixed place per boundary (two for
/// the tyre, whose φ in the air is the larger of two functions), so that a mode's screen is its signs and offsets,
/// and the lanes' values are the same shuffle of the axles' signals in every mode.
const SLOTS: usize = 8;
const TYRE: usize = 0;
const TYRE_IN_AIR_KTD: usize = 1;
const BUMP: usize = 2;
const REBOUND: usize = 3;
const DAMPER_ZERO: usize = 4;
const COMPRESSION_KNEE: usize = 5;
const REBOUND_KNEE: usize = 6;
/// The signal whose value (and whose rate) each slot's φ reads; the last slot reads the zero and is never used.
const VALUE_OF: [usize; SLOTS] = [G, KTD, S, S, DS, DS, DS, 7];
const RATE_OF: [usize; SLOTS] = [DG, DKTD, DS, DS, DDS, DDS, DDS, 7];
/// Both axles' slots side by side.
const SCREEN_LANES: usize = 2 * SLOTS;

/// The screen of one mode: per slot of both axles the switching function φ = sign·S[value] + offset,
/// φ' = sign·S[rate] (S an axle's [`SignalArray`], sign ±1: [`Limits::phi`]'s arithmetic, a − b being a + (−b) in
/// IEEE, so the same values, decided without a match per boundary). A slot the mode does not watch has offset NaN,
/// so its φ is NaN and it is never near.
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Screen {
    sign: [f64; SCREEN_LANES],
    offset: [f64; SCREEN_LANES],
}

impl Screen {
    pub(super) fn new(limits: &Limits, mode: Mode, watches: &[Watch]) -> Self {
        let mut screen = Self { sign: [0.0; SCREEN_LANES], offset: [f64::NAN; SCREEN_LANES] };
        for &w in watches {
            for (slot, sign, offset) in Self::rows_of(limits, mode, w) {
                let lane = SLOTS * w.axle + slot;
                (screen.sign[lane], screen.offset[lane]) = (sign, offset);
            }
        }
        screen
    }

    /// [`Limits::phi`] of `watch` in `mode` as `(slot, sign, offset)`: one function, two for a tyre in the air.
    fn rows_of(limits: &Limits, mode: Mode, watch: Watch) -> Vec<(usize, f64, f64)> {
        let axle = watch.axle;
        let am = mode.axles[axle];
        let (bump, rebound, vk) = (limits.bump[axle], limits.rebound[axle], limits.curves[axle].vk);
        match watch.boundary {
            Boundary::Tyre if !am.airborne => vec![(TYRE, 1.0, 0.0)],
            Boundary::Tyre => vec![(TYRE_IN_AIR_KTD, -1.0, 0.0), (TYRE, -1.0, 0.0)],
            Boundary::Bump if am.stop == StopState::Bump => vec![(BUMP, 1.0, -bump)],
            Boundary::Bump => vec![(BUMP, -1.0, bump)],
            Boundary::Rebound if am.stop == StopState::Rebound => vec![(REBOUND, -1.0, -rebound)],
            Boundary::Rebound => vec![(REBOUND, 1.0, rebound)],
            Boundary::DamperZero if am.damper == DamperRegion::ReboundLow => {
                vec![(DAMPER_ZERO, -1.0, DAMPER_ZERO_BAND)]
            }
            Boundary::DamperZero => vec![(DAMPER_ZERO, 1.0, DAMPER_ZERO_BAND)],
            Boundary::CompressionKnee if am.damper == DamperRegion::CompressionHigh => {
                vec![(COMPRESSION_KNEE, 1.0, -vk)]
            }
            Boundary::CompressionKnee => vec![(COMPRESSION_KNEE, -1.0, vk)],
            Boundary::ReboundKnee if am.damper == DamperRegion::ReboundHigh => vec![(REBOUND_KNEE, -1.0, -vk)],
            Boundary::ReboundKnee => vec![(REBOUND_KNEE, 1.0, vk)],
        }
    }

    /// Whether the piece of length `t` with signals `s0` at its start and `s1` at its end is far from every
    /// boundary: for each function, min φ > 2·max|φ'|·t, [`find_switch`]'s test. A tyre in the air is near here
    /// whenever it is near by its φ (for each end the larger value and that value's rate; if the rate with the larger
    /// magnitude is one function's, that function's test holds), so the search is entered at least as often as the
    /// test on φ itself asks (for finite signals).
    ///
    /// The test is spelt as four comparisons, which is the same answer for every input, NaN included (`min` and
    /// `max` pass over a NaN; a comparison with one is false; and max(2|d0|t, 2|d1|t) = 2·max(|d0|, |d1|)·t, rounding
    /// being monotone), without `min`'s and `max`'s NaN handling; 2·|sign·S|·t is 2·|S|·t for sign ±1. Every lane is
    /// tested, without a branch.
    #[inline(always)]
    pub(super) fn clear(&self, s0: &[SignalArray; 2], s1: &[SignalArray; 2], t: f64) -> bool {
        let lanes = |s: &[SignalArray; 2], of: &[usize; SLOTS]| -> [f64; SCREEN_LANES] {
            std::array::from_fn(|i| s[i / SLOTS][of[i % SLOTS]])
        };
        let (v0, v1) = (lanes(s0, &VALUE_OF), lanes(s1, &VALUE_OF));
        let (r0, r1) = (lanes(s0, &RATE_OF), lanes(s1, &RATE_OF));
        !any_near(&self.sign, &self.offset, [&v0, &v1, &r0, &r1], t)
    }
}

/// Whether some lane's φ is within its bound at either end: [`Screen::clear`]'s test over all lanes at once.
#[inline(always)]
fn any_near(
    sign: &[f64; SCREEN_LANES],
    offset: &[f64; SCREEN_LANES],
    [v0, v1, r0, r1]: [&[f64; SCREEN_LANES]; 4],
    t: f64,
) -> bool {
    // One bit per lane: the comparisons' masks OR-ed, not bytes reduced.
    let mut near = 0u32;
    for i in 0..SCREEN_LANES {
        let (f0, f1) = (sign[i] * v0[i] + offset[i], sign[i] * v1[i] + offset[i]);
        let (b0, b1) = (2.0 * r0[i].abs() * t, 2.0 * r1[i].abs() * t);
        near |= u32::from((f0 <= b0) | (f0 <= b1) | (f1 <= b0) | (f1 <= b1)) << i;
    }
    near != 0
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ride::params::DamperCurve;
    use crate::ride::AxleMode;

    /// Every mode of both axles (each axle's tyre, stop and damper states).
    fn all_modes() -> impl Iterator<Item = Mode> {
        let axle_modes: Vec<AxleMode> =
            [false, true]
                .into_iter()
                .flat_map(|airborne| {
                    [StopState::Free, StopState::Bump, StopState::Rebound].into_iter().flat_map(move |stop| {
                        use DamperRegion::*;
                        [CompressionLow, CompressionHigh, ReboundLow, ReboundHigh]
                            .into_iter()
                            .map(move |damper| AxleMode { airborne, stop, damper })
                    })
                })
                .collect();
        let pairs: Vec<Mode> =
            axle_modes.iter().flat_map(|&f| axle_modes.iter().map(move |&r| Mode { axles: [f, r] })).collect();
        pairs.into_iter()
    }

    /// Signals of every sign and magnitude, with exact ties (ktd = g, zeros) and NaNs among them.
    fn random_signals(seed: &mut u64) -> AxleSignals {
        let mut next = || {
            *seed ^= *seed << 13;
            *seed ^= *seed >> 7;
            *seed ^= *seed << 17;
            let r = (*seed >> 11) as f64 / (1u64 << 53) as f64;
            match *seed % 11 {
                0 => 0.0,
                1 => 0.08,
                2 => f64::NAN,
                _ => (r - 0.5) * 10f64.powi((*seed % 9) as i32 - 4),
            }
        };
        let (ktd, other, tie) = (next(), next(), next());
        let g = if tie > 0.0 { ktd } else { other };
        AxleSignals { g, dg: next(), ktd, dktd: next(), s: next(), ds: next(), dds: next() }
    }

    /// The screen asks for the search on every piece [`Limits::phi`]'s near test asks for it (and, but for a tyre in
    /// the air, on no other), in every mode and for contact, stops, tyre damping and curved dampers alike.
    #[test]
    fn screen_decides_as_the_switching_functions() {
        let curved = DamperCurve { rebound_ratio: 2.5, knee_velocity: 0.1, high_speed_ratio: 0.4 };
        let mut damped = VehicleParams::default();
        damped.tire.damping = 300.0;
        let settings = [
            VehicleParams::default(),
            VehicleParams { dampers: [curved; 2], ..VehicleParams::default() },
            VehicleParams { dampers: [curved; 2], ..damped.clone() },
            damped,
        ];
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let (mut near_seen, mut far_seen) = (0, 0);
        for p in &settings {
            let limits = Limits::new(p);
            for mode in all_modes() {
                let watches: Vec<Watch> = limits.watches(mode).collect();
                for &watch in &watches {
                    let screen = Screen::new(&limits, mode, &[watch]);
                    let airborne_tyre = watch.boundary == Boundary::Tyre && mode.axles[watch.axle].airborne;
                    for _ in 0..40 {
                        let s0 = [random_signals(&mut seed), random_signals(&mut seed)];
                        let s1 = [random_signals(&mut seed), random_signals(&mut seed)];
                        let t = 1e-3 * (seed % 5) as f64;
                        let (f0, d0) = limits.phi(watch, mode, &s0[watch.axle]);
                        let (f1, d1) = limits.phi(watch, mode, &s1[watch.axle]);
                        let near = f0.min(f1) <= 2.0 * d0.abs().max(d1.abs()) * t;
                        let clear = screen.clear(&s0.map(|s| s.values()), &s1.map(|s| s.values()), t);
                        let finite =
                            [s0[watch.axle], s1[watch.axle]].iter().all(|s| s.values().iter().all(|v| v.is_finite()));
                        if airborne_tyre {
                            // Which of its two functions is φ is decided by comparing them: a NaN leaves it undecided.
                            assert!(!(near && clear && finite), "{mode:?} {watch:?}: near by φ but screened out");
                        } else {
                            assert_eq!(near, !clear, "{mode:?} {watch:?}: φ ({f0}, {d0}) → ({f1}, {d1}) over {t}");
                        }
                        if near {
                            near_seen += 1;
                        } else {
                            far_seen += 1;
                        }
                    }
                }
            }
        }
        assert!(near_seen > 1000 && far_seen > 1000, "both answers tested: {near_seen} near, {far_seen} far");
    }

    /// A mode's whole screen is clear exactly when the screen of each of its boundaries alone is: its functions are
    /// tested together, without a branch, and read both axles' signals side by side.
    #[test]
    fn a_modes_screen_is_clear_when_each_boundary_is() {
        let curved = DamperCurve { rebound_ratio: 2.5, knee_velocity: 0.1, high_speed_ratio: 0.4 };
        let mut every = VehicleParams { dampers: [curved; 2], ..VehicleParams::default() };
        every.tire.damping = 300.0;
        // Tyres only: two to four functions a mode, so that many pieces are clear of all of them.
        let mut tyres = VehicleParams::default();
        tyres.limits.stops = false;
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let (mut clear_seen, mut near_seen) = (0, 0);
        for p in [every, tyres] {
            let limits = Limits::new(&p);
            for mode in all_modes().filter(|m| limits.watches(*m).count() > 0) {
                let watches: Vec<Watch> = limits.watches(mode).collect();
                let whole = Screen::new(&limits, mode, &watches);
                let each: Vec<Screen> = watches.iter().map(|&w| Screen::new(&limits, mode, &[w])).collect();
                for _ in 0..60 {
                    let s0 = [0, 1].map(|_| random_signals(&mut seed).values());
                    let s1 = [0, 1].map(|_| random_signals(&mut seed).values());
                    let t = 1e-3 * (seed % 3) as f64;
                    let clear = whole.clear(&s0, &s1, t);
                    assert_eq!(clear, each.iter().all(|e| e.clear(&s0, &s1, t)), "{mode:?} over {t}");
                    if clear {
                        clear_seen += 1;
                    } else {
                        near_seen += 1;
                    }
                }
            }
        }
        assert!(clear_seen > 50 && near_seen > 50, "both answers tested: {clear_seen} clear, {near_seen} near");
    }
}
