//! Vehicle, engine and solver parameters with their defaults (docs/model/vehicle.md#default-vehicle) and rules.
//!
//! All values in SI units. Every field has one rule; [`VehicleParams::validate`] checks them all, and
//! [`VehicleParams::check_one`] checks the one a caller has just changed.

use serde::{Deserialize, Serialize};

use super::mode::DamperRegion;
use super::tyre::{self, EnvelopeParams, Enveloping};
use super::InvalidParameter;

/// Standard gravity (m/s²), for static loads and the tyre law's kgf.
pub const GRAVITY: f64 = 9.80665;

/// The rule a scalar parameter must satisfy.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Rule {
    /// finite and > 0
    Positive,
    /// finite and ≥ 0
    NonNegative,
    /// finite
    Finite,
    /// finite and in [min, max]
    Within(f64, f64),
    /// finite and > the bound
    Above(f64),
}

impl Rule {
    pub fn check(self, name: &'static str, value: f64) -> Result<(), InvalidParameter> {
        let ok = value.is_finite()
            && match self {
                Rule::Positive => value > 0.0,
                Rule::NonNegative => value >= 0.0,
                Rule::Finite => true,
                Rule::Within(lo, hi) => (lo..=hi).contains(&value),
                Rule::Above(lo) => value > lo,
            };
        if ok {
            Ok(())
        } else {
            Err(InvalidParameter::new(name, value, self.describe()))
        }
    }

    pub fn describe(self) -> String {
        match self {
            Rule::Positive => "must be a finite number greater than 0".into(),
            Rule::NonNegative => "must be a finite number greater than or equal to 0".into(),
            Rule::Finite => "must be a finite number".into(),
            Rule::Within(lo, hi) => format!("must be a finite number between {lo} and {hi}"),
            Rule::Above(lo) => format!("must be a finite number greater than {lo}"),
        }
    }

    /// The inclusive lower bound this rule implies (the description's `min`). `Positive` has none: FMI 2.0's `min`
    /// is inclusive and has no exclusive form, and 0 is refused.
    pub const fn min(self) -> Option<f64> {
        match self {
            Rule::NonNegative => Some(0.0),
            Rule::Positive | Rule::Finite | Rule::Above(_) => None,
            Rule::Within(lo, _) => Some(lo),
        }
    }

    /// The inclusive upper bound this rule implies (the description's `max`).
    pub const fn max(self) -> Option<f64> {
        match self {
            Rule::Within(_, hi) => Some(hi),
            _ => None,
        }
    }
}

/// The rule of each vehicle parameter by its interface name, in the order of [`VehicleParams::rules`]: the one
/// place the rules are stated (the setters check them; the variable table reads its `min` and `max` from them).
pub const RULES: [(&str, Rule); 37] = [
    ("body.mass", Rule::Positive),
    ("body.pitchInertia", Rule::Positive),
    ("engine.mass", Rule::Positive),
    ("axle.front.mass", Rule::Positive),
    ("axle.rear.mass", Rule::Positive),
    ("geometry.frontAxle", Rule::Positive),
    ("geometry.rearAxle", Rule::Positive),
    ("geometry.engineMount", Rule::Finite),
    ("geometry.seat", Rule::Finite),
    ("suspension.front.stiffness", Rule::Positive),
    ("suspension.rear.stiffness", Rule::Positive),
    ("suspension.front.damping", Rule::NonNegative),
    ("suspension.rear.damping", Rule::NonNegative),
    ("engine.mountStiffness", Rule::Positive),
    ("engine.mountDamping", Rule::NonNegative),
    ("tire.pressure", Rule::Positive),
    ("tire.width", Rule::Positive),
    ("tire.rimDiameter", Rule::Positive),
    ("tire.damping", Rule::NonNegative),
    // aspectRatio > 0: the tyre's radius exceeds the rim's
    ("tire.aspectRatio", Rule::Positive),
    ("tire.cam.lengthRatio", Rule::Positive),
    ("tire.cam.heightRatio", Rule::Positive),
    ("tire.cam.exponent", Rule::Above(1.0)),
    ("tire.cam.spacingRatio", Rule::Positive),
    ("engine.unbalance", Rule::NonNegative),
    ("engine.speed", Rule::NonNegative),
    ("suspension.front.bumpTravel", Rule::Positive),
    ("suspension.rear.bumpTravel", Rule::Positive),
    ("suspension.front.reboundTravel", Rule::Positive),
    ("suspension.rear.reboundTravel", Rule::Positive),
    ("suspension.stopStiffness", Rule::Positive),
    ("suspension.front.reboundRatio", Rule::Positive),
    ("suspension.rear.reboundRatio", Rule::Positive),
    ("suspension.front.kneeVelocity", Rule::Positive),
    ("suspension.rear.kneeVelocity", Rule::Positive),
    ("suspension.front.highSpeedRatio", Rule::NonNegative),
    ("suspension.rear.highSpeedRatio", Rule::NonNegative),
];

/// The rule of the vehicle parameter called `name` (a `const fn`, so the variable table can read it).
pub const fn rule_named(name: &str) -> Option<Rule> {
    let mut i = 0;
    while i < RULES.len() {
        if same_str(RULES[i].0, name) {
            return Some(RULES[i].1);
        }
        i += 1;
    }
    None
}

const fn same_str(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

/// Tyre of one wheel; the stiffness follows from the inflation pressure by Rhyne's law (docs/model/tyre.md).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TireParams {
    /// Inflation pressure, Pa (default 0.25 MPa).
    pub pressure: f64,
    /// Section width, m (default 0.195, a 195/65R15).
    pub width: f64,
    /// Rim diameter, m (default 0.381 = 15 in).
    pub rim_diameter: f64,
    /// Tyre damping per axle, N·s/m (default 0: with a white road velocity, tyre damping makes the axle
    /// acceleration variance unbounded; docs/model/verification.md#exact-answers).
    pub damping: f64,
    /// How the tyre sees the road (default TandemCam, docs/model/tyre.md).
    pub enveloping: Enveloping,
    /// Sidewall height over width (default 0.65): r0 = rim diameter / 2 + aspect ratio · width.
    pub aspect_ratio: f64,
    /// Cam half-length a_e over r0, half-height b_e over r0, exponent c_e, and cam spacing l_s over the static
    /// contact length 2a.
    pub cam_length_ratio: f64,
    pub cam_height_ratio: f64,
    pub cam_exponent: f64,
    pub cam_spacing_ratio: f64,
}

impl Default for TireParams {
    fn default() -> Self {
        Self {
            pressure: 250_000.0,
            width: 0.195,
            rim_diameter: 0.381,
            damping: 0.0,
            enveloping: Enveloping::TandemCam,
            aspect_ratio: 0.65,
            cam_length_ratio: tyre::CAM_LENGTH_RATIO,
            cam_height_ratio: tyre::CAM_HEIGHT_RATIO,
            cam_exponent: tyre::CAM_EXPONENT,
            cam_spacing_ratio: tyre::CAM_SPACING_RATIO,
        }
    }
}

impl TireParams {
    /// Vertical stiffness of one tyre, N/m: `k [kgf/mm] = 0.00028 · p[kPa] · √(W[mm] · D[mm]) + 3.45`
    /// (Rhyne 2005). 220.9 kN/m for the defaults.
    pub fn stiffness(&self) -> f64 {
        let p_kpa = self.pressure / 1000.0;
        let root = (self.width * 1000.0 * self.rim_diameter * 1000.0).sqrt();
        let kgf_per_mm = 0.00028 * p_kpa * root + 3.45;
        kgf_per_mm * GRAVITY * 1000.0
    }

    /// Unloaded radius r0 = rim diameter / 2 + aspect ratio · width, m (0.317 m for the defaults).
    pub fn radius(&self) -> f64 {
        tyre::unloaded_radius(self.rim_diameter, self.aspect_ratio, self.width)
    }
}

/// The engine's shaking force `P = U ω² cos ωt`, `ω = 2π · order · n / 60`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EngineParams {
    /// Crank speed, rpm (default 750, idle).
    pub speed: f64,
    /// Excitation order of the crank speed (default 2: an inline-4's second-order shaking force).
    pub order: u32,
    /// Unbalance U, kg·m (default 0.00645, about 159 N at 25 Hz); 0 switches the excitation off.
    pub unbalance: f64,
}

impl Default for EngineParams {
    fn default() -> Self {
        Self { speed: 750.0, order: 2, unbalance: 0.00645 }
    }
}

impl EngineParams {
    /// Excitation circular frequency ω, rad/s.
    pub fn omega(&self) -> f64 {
        2.0 * std::f64::consts::PI * f64::from(self.order) * self.speed / 60.0
    }

    /// Force amplitude U ω², N.
    pub fn amplitude(&self) -> f64 {
        self.unbalance * self.omega().powi(2)
    }
}

/// The 5-DOF half vehicle (docs/model/vehicle.md, docs/model/vehicle.md#default-vehicle). Axle values lump both wheels of that axle.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    /// Sprung mass without the engine, kg (1013).
    pub body_mass: f64,
    /// Body pitch inertia about its CG, kg·m² (1670).
    pub pitch_inertia: f64,
    /// Engine (powertrain) mass, kg (160).
    pub engine_mass: f64,
    /// Front unsprung mass, kg (85).
    pub front_axle_mass: f64,
    /// Rear unsprung mass, kg (75).
    pub rear_axle_mass: f64,
    /// CG to front axle, m, ahead (1.19).
    pub front_axle: f64,
    /// CG to rear axle, m, behind (1.41).
    pub rear_axle: f64,
    /// CG to the engine-mount resultant, m, ahead + (1.29).
    pub engine_mount: f64,
    /// CG to the driver-seat base, m, ahead + (−0.15).
    pub seat: f64,
    /// Front suspension wheel rate per axle, N/m (45 000).
    pub front_stiffness: f64,
    /// Rear suspension wheel rate per axle, N/m (36 000).
    pub rear_stiffness: f64,
    /// Front damping per axle, N·s/m (3400).
    pub front_damping: f64,
    /// Rear damping per axle, N·s/m (2500).
    pub rear_damping: f64,
    /// Engine mount stiffness, N/m (510 000).
    pub mount_stiffness: f64,
    /// Engine mount damping, N·s/m (1500).
    pub mount_damping: f64,
    pub tire: TireParams,
    pub engine: EngineParams,
    /// Unilateral tyre contact and suspension stops (docs/model/contact.md).
    pub limits: LimitParams,
    /// Damper curves [front, rear] (docs/model/dampers.md); the defaults are the linear damper.
    pub dampers: [DamperCurve; 2],
}

/// The force–velocity curve of one axle's damper (docs/model/dampers.md), relative to its low-speed compression rate `c`:
/// compression `c·v` up to the knee, rebound `r·c·v`, and `h` times those slopes beyond `±vk`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DamperCurve {
    /// r: rebound rate / compression rate below the knee (default 1).
    pub rebound_ratio: f64,
    /// vk: knee velocity, m/s (default 0.1).
    pub knee_velocity: f64,
    /// h: slope above the knee / slope below it (default 1).
    pub high_speed_ratio: f64,
}

impl Default for DamperCurve {
    fn default() -> Self {
        Self { rebound_ratio: 1.0, knee_velocity: 0.1, high_speed_ratio: 1.0 }
    }
}

impl DamperCurve {
    /// The curve bends at v = 0 (r ≠ 1).
    pub fn bends_at_zero(&self) -> bool {
        self.rebound_ratio != 1.0
    }

    /// The curve bends at v = ±vk (h ≠ 1).
    pub fn bends_at_knee(&self) -> bool {
        self.high_speed_ratio != 1.0
    }

    /// Whether the curve is anything but one straight line.
    pub fn is_curved(&self) -> bool {
        self.bends_at_zero() || self.bends_at_knee()
    }

    /// Whether `piece` is a piece of its own on this curve (where the curve does not bend, neighbouring pieces are
    /// one line, run as the first of them).
    pub fn has_piece(&self, piece: DamperRegion) -> bool {
        match piece {
            DamperRegion::CompressionLow => true,
            DamperRegion::ReboundLow => self.bends_at_zero(),
            DamperRegion::CompressionHigh | DamperRegion::ReboundHigh => self.bends_at_knee(),
        }
    }

    /// Damper force (compression +), N, at compression velocity `v` (m/s) for the low-speed rate `c` (N·s/m).
    pub fn force(&self, c: f64, v: f64) -> f64 {
        let (r, vk, h) = (self.rebound_ratio, self.knee_velocity, self.high_speed_ratio);
        if v >= 0.0 {
            if v <= vk {
                c * v
            } else {
                c * vk + c * h * (v - vk)
            }
        } else if v >= -vk {
            c * r * v
        } else {
            -c * r * vk + c * r * h * (v + vk)
        }
    }
}

/// Unilateral tyre contact and bump/rebound stops (docs/model/contact.md); both off is the linear model of docs/model/vehicle.md.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LimitParams {
    /// The tyre pushes but cannot pull: off the road the wheel flies (default true).
    pub unilateral_contact: bool,
    /// Bump and rebound stops act beyond the free travel (default true).
    pub stops: bool,
    /// Free compression travel from static to the bump stop [front, rear], m (0.080).
    pub bump_travel: [f64; 2],
    /// Free extension travel from static to the rebound stop [front, rear], m (0.100).
    pub rebound_travel: [f64; 2],
    /// Stop spring rate, whole axle, bump and rebound, N/m (250 000).
    pub stop_stiffness: f64,
}

impl Default for LimitParams {
    fn default() -> Self {
        Self {
            unilateral_contact: true,
            stops: true,
            bump_travel: [0.080, 0.080],
            rebound_travel: [0.100, 0.100],
            stop_stiffness: 250_000.0,
        }
    }
}

impl LimitParams {
    /// Neither contact nor stops: the linear model of docs/model/vehicle.md.
    pub fn linear() -> Self {
        Self { unilateral_contact: false, stops: false, ..Self::default() }
    }

    /// Whether any switch between linear modes can happen.
    pub fn any(&self) -> bool {
        self.unilateral_contact || self.stops
    }
}

impl Default for VehicleParams {
    fn default() -> Self {
        Self {
            body_mass: 1013.0,
            pitch_inertia: 1670.0,
            engine_mass: 160.0,
            front_axle_mass: 85.0,
            rear_axle_mass: 75.0,
            front_axle: 1.19,
            rear_axle: 1.41,
            engine_mount: 1.29,
            seat: -0.15,
            front_stiffness: 45_000.0,
            rear_stiffness: 36_000.0,
            front_damping: 3400.0,
            rear_damping: 2500.0,
            mount_stiffness: 510_000.0,
            mount_damping: 1500.0,
            tire: TireParams::default(),
            engine: EngineParams::default(),
            limits: LimitParams::default(),
            dampers: [DamperCurve::default(); 2],
        }
    }
}

/// Highest engine excitation frequency accepted, Hz: far above anything a 1 ms grid should see, low
/// enough that a typo (rpm entered as rad/s·1000) is caught.
pub const MAX_ENGINE_FREQUENCY_HZ: f64 = 500.0;

impl VehicleParams {
    /// Every scalar with its interface name and rule.
    pub fn rules(&self) -> [(&'static str, f64, Rule); 37] {
        let t = &self.tire;
        let e = &self.engine;
        let l = &self.limits;
        let [df, dr] = &self.dampers;
        // the values in the order of RULES
        let values = [
            self.body_mass,
            self.pitch_inertia,
            self.engine_mass,
            self.front_axle_mass,
            self.rear_axle_mass,
            self.front_axle,
            self.rear_axle,
            self.engine_mount,
            self.seat,
            self.front_stiffness,
            self.rear_stiffness,
            self.front_damping,
            self.rear_damping,
            self.mount_stiffness,
            self.mount_damping,
            t.pressure,
            t.width,
            t.rim_diameter,
            t.damping,
            t.aspect_ratio,
            t.cam_length_ratio,
            t.cam_height_ratio,
            t.cam_exponent,
            t.cam_spacing_ratio,
            e.unbalance,
            e.speed,
            l.bump_travel[0],
            l.bump_travel[1],
            l.rebound_travel[0],
            l.rebound_travel[1],
            l.stop_stiffness,
            df.rebound_ratio,
            dr.rebound_ratio,
            df.knee_velocity,
            dr.knee_velocity,
            df.high_speed_ratio,
            dr.high_speed_ratio,
        ];
        std::array::from_fn(|i| (RULES[i].0, values[i], RULES[i].1))
    }

    /// The rule of the parameter called `name` (interface name), if it is one of [`Self::rules`].
    pub fn rule_of(name: &str) -> Option<Rule> {
        rule_named(name)
    }

    /// Check the parameter called `name` alone (after a setter changed it).
    pub fn check_one(&self, name: &str) -> Result<(), InvalidParameter> {
        for (n, v, r) in self.rules() {
            if n == name {
                r.check(n, v)?;
            }
        }
        if name == "engine.speed" || name == "engine.order" {
            self.check_engine()?;
        }
        Ok(())
    }

    fn check_engine(&self) -> Result<(), InvalidParameter> {
        let e = &self.engine;
        Rule::NonNegative.check("engine.speed", e.speed)?;
        if e.order == 0 || e.order > 16 {
            return Err(InvalidParameter::new("engine.order", e.order, "must be an integer from 1 to 16"));
        }
        let f = e.omega() / (2.0 * std::f64::consts::PI);
        if f > MAX_ENGINE_FREQUENCY_HZ {
            return Err(InvalidParameter::new(
                "engine.speed",
                e.speed,
                format!("engine.order × engine.speed / 60 must not exceed {MAX_ENGINE_FREQUENCY_HZ} Hz (it is {f} Hz)"),
            ));
        }
        Ok(())
    }

    /// All rules, including those between parameters.
    pub fn validate(&self) -> Result<(), InvalidParameter> {
        for (n, v, r) in self.rules() {
            r.check(n, v)?;
        }
        self.check_engine()
    }

    /// Whether the run switches between linear modes at all: contact, stops or a curved damper.
    pub fn switches(&self) -> bool {
        self.limits.any() || self.dampers.iter().any(DamperCurve::is_curved)
    }

    /// Low-speed compression damping rate of axle 0 (front) or 1 (rear), N·s/m.
    pub fn damping(&self, axle: usize) -> f64 {
        [self.front_damping, self.rear_damping][axle]
    }

    /// Wheelbase L = a + b, m.
    pub fn wheelbase(&self) -> f64 {
        self.front_axle + self.rear_axle
    }

    /// Static axle loads [front, rear], kg (800.5 / 532.5 for the defaults).
    pub fn static_axle_masses(&self) -> [f64; 2] {
        let sprung = self.body_mass + self.engine_mass;
        // Moments about the body CG: a·Ff − b·Fr − e·me·g = 0, Ff + Fr = (mb + me)·g.
        let front = (self.rear_axle * sprung + self.engine_mount * self.engine_mass) / self.wheelbase();
        [front + self.front_axle_mass, sprung - front + self.rear_axle_mass]
    }

    /// Static axle loads [front, rear], N.
    pub fn static_axle_loads(&self) -> [f64; 2] {
        self.static_axle_masses().map(|m| m * GRAVITY)
    }

    /// The tandem cam of each axle's tyres (docs/model/tyre.md), from the tyre's size and each tyre's static load
    /// (half its axle's) at the set pressure; `None` with point contact.
    pub fn envelope(&self) -> Option<EnvelopeParams> {
        let t = &self.tire;
        (t.enveloping == Enveloping::TandemCam).then(|| self.tandem_cam())
    }

    /// The tandem cam the tyres would have with `tire.enveloping = TandemCam`.
    pub fn tandem_cam(&self) -> EnvelopeParams {
        let t = &self.tire;
        let ratios = [t.cam_length_ratio, t.cam_height_ratio, t.cam_exponent, t.cam_spacing_ratio];
        EnvelopeParams::new(t.radius(), ratios, self.static_axle_loads().map(|f| f / 2.0), t.stiffness())
    }

    /// Static front-axle share of the total weight, 0…1 (0.6005 for the defaults).
    pub fn front_axle_load_share(&self) -> f64 {
        let [f, r] = self.static_axle_masses();
        f / (f + r)
    }
}
