//! Oscillator: a damped mass on a spring, `m x'' + c x' + k x = F`, as an FMI 2.0 Co-Simulation FMU built
//! with fmi-cs. It is the example to copy: the physics ([`Oscillator::advance`]), one variable table
//! ([`VARIABLES`]), `impl Model`, and one macro call that exports the 34 `fmi2*` functions.
//!
//! Each step is the exact solution for the force held over the step (zero-order hold), so a run through any
//! importer matches the closed form to rounding: with `F` constant from the start,
//! `x(t) = F/k + e^(-σt) (A cos ω_d t + B sin ω_d t)`, `σ = c/(2m)`, `ω_d = sqrt(k/m - σ²)`,
//! `A = x0 - F/k`, `B = (v0 + σ A)/ω_d`. The model is underdamped by rule (`c² < 4 k m`).

use std::sync::OnceLock;

use fmi_cs::fmi2::{
    Capabilities, Causality, DefaultExperiment, Experiment, Initial, Log, Model, ModelError, ModelInfo, ModelResult,
    Unit, Variability, Variable,
};
use serde::{Deserialize, Serialize};

/// The FMU's whole state: parameters, the input and the motion. `Default` gives the start values.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Oscillator {
    /// Mass, kg.
    pub mass: f64,
    /// Spring stiffness, N/m.
    pub stiffness: f64,
    /// Viscous damping, N·s/m.
    pub damping: f64,
    /// Position and velocity at the start time, m and m/s.
    pub x0: f64,
    pub v0: f64,
    /// Applied force, N, held over each step.
    pub force: f64,
    /// Position, m; velocity, m/s; time, s.
    pub x: f64,
    pub v: f64,
    pub t: f64,
}

impl Default for Oscillator {
    fn default() -> Self {
        Self { mass: 1.0, stiffness: 100.0, damping: 2.0, x0: 0.1, v0: 0.0, force: 0.0, x: 0.1, v: 0.0, t: 0.0 }
    }
}

impl Oscillator {
    /// Decay rate σ = c/(2m), 1/s, and damped angular frequency ω_d, rad/s.
    pub fn rates(&self) -> (f64, f64) {
        let sigma = self.damping / (2.0 * self.mass);
        (sigma, (self.stiffness / self.mass - sigma * sigma).sqrt())
    }

    /// Advances position and velocity by `h` seconds, exactly, with the force constant.
    pub fn advance(&mut self, h: f64) {
        let (sigma, wd) = self.rates();
        let w2 = self.stiffness / self.mass;
        let y0 = self.x - self.force / self.stiffness;
        let (s, c) = (wd * h).sin_cos();
        let e = (-sigma * h).exp();
        let y = e * (y0 * c + (self.v + sigma * y0) / wd * s);
        self.v = e * (self.v * c - (w2 * y0 + sigma * self.v) / wd * s);
        self.x = y + self.force / self.stiffness;
    }

    /// Acceleration from Newton's law, m/s².
    pub fn acceleration(&self) -> f64 {
        (self.force - self.damping * self.v - self.stiffness * self.x) / self.mass
    }

    /// The rules the parameters keep together (checked when the run starts).
    pub fn check(&self) -> ModelResult {
        let critical = 2.0 * (self.stiffness * self.mass).sqrt();
        if self.damping >= critical {
            return Err(ModelError::invalid(
                "damping",
                self.damping,
                &format!("must be below the critical damping 2 sqrt(k m) = {critical} N.s/m (underdamped model)"),
            ));
        }
        Ok(())
    }
}

/// `v` if it is finite and greater than `min` (or equal to it, when `inclusive`); otherwise the rule.
fn checked(name: &str, v: f64, min: f64, inclusive: bool) -> ModelResult<f64> {
    let ok = v.is_finite() && (v > min || (inclusive && v == min));
    let rule = match (min == f64::MIN, inclusive) {
        (true, _) => "must be a finite number".to_owned(),
        (false, true) => format!("must be a finite number, {min} or greater"),
        (false, false) => format!("must be a finite number greater than {min}"),
    };
    if ok {
        Ok(v)
    } else {
        Err(ModelError::invalid(name, v, &rule))
    }
}

/// Stores a checked value.
fn assign(slot: &mut f64, v: ModelResult<f64>) -> ModelResult {
    *slot = v?;
    Ok(())
}

/// Stores a checked start value in the parameter and in the state, so the output reads it before the run
/// starts (initialisation mode).
fn set_start(start: &mut f64, state: &mut f64, v: ModelResult<f64>) -> ModelResult {
    *start = v?;
    *state = *start;
    Ok(())
}

#[allow(clippy::too_many_arguments)]
const fn real(
    name: &'static str,
    value_reference: u32,
    description: &'static str,
    causality: Causality,
    unit: &'static str,
    get: fn(&Oscillator) -> f64,
    set: Option<fn(&mut Oscillator, f64) -> ModelResult>,
    dependencies: &'static [&'static str],
) -> Variable<Oscillator> {
    let (variability, initial) = match causality {
        Causality::Parameter => (Variability::Fixed, Some(Initial::Exact)),
        _ => (Variability::Continuous, None),
    };
    let v = Variable::real(name, value_reference, description, causality, variability, get, set)
        .with_unit(unit, None)
        .depending_on(dependencies);
    match initial {
        Some(i) => v.with_initial(i),
        None => v,
    }
}

/// The one table of variables: get/set, modelDescription.xml and the documentation all read it.
pub static VARIABLES: &[Variable<Oscillator>] = &[
    real(
        "mass",
        0,
        "Mass",
        Causality::Parameter,
        "kg",
        |m| m.mass,
        Some(|m, v| assign(&mut m.mass, checked("mass", v, 0.0, false))),
        &[],
    ),
    real(
        "stiffness",
        1,
        "Spring stiffness",
        Causality::Parameter,
        "N/m",
        |m| m.stiffness,
        Some(|m, v| assign(&mut m.stiffness, checked("stiffness", v, 0.0, false))),
        &[],
    ),
    real(
        "damping",
        2,
        "Viscous damping, below critical",
        Causality::Parameter,
        "N.s/m",
        |m| m.damping,
        Some(|m, v| assign(&mut m.damping, checked("damping", v, 0.0, true))),
        &[],
    ),
    real(
        "x0",
        3,
        "Position at the start time",
        Causality::Parameter,
        "m",
        |m| m.x0,
        Some(|m, v| set_start(&mut m.x0, &mut m.x, checked("x0", v, f64::MIN, true))),
        &[],
    ),
    real(
        "v0",
        4,
        "Velocity at the start time",
        Causality::Parameter,
        "m/s",
        |m| m.v0,
        Some(|m, v| set_start(&mut m.v0, &mut m.v, checked("v0", v, f64::MIN, true))),
        &[],
    ),
    real(
        "force",
        5,
        "Applied force, held over each communication step",
        Causality::Input,
        "N",
        |m| m.force,
        Some(|m, v| assign(&mut m.force, checked("force", v, f64::MIN, true))),
        &[],
    ),
    real("x", 6, "Position", Causality::Output, "m", |m| m.x, None, &[]),
    real("v", 7, "Velocity", Causality::Output, "m/s", |m| m.v, None, &[]),
    real("a", 8, "Acceleration", Causality::Output, "m/s2", Oscillator::acceleration, None, &["force"]),
];

const NO_DISPLAY: &[fmi_cs::fmi2::DisplayUnit] = &[];
/// Exponents of kg, m, s, A, K, mol, cd, rad.
const fn unit(name: &'static str, kg: i8, m: i8, s: i8) -> Unit {
    Unit { name, base: [kg, m, s, 0, 0, 0, 0, 0], factor: 1.0, display_units: NO_DISPLAY }
}

pub static INFO: ModelInfo = ModelInfo {
    model_name: "Oscillator",
    model_identifier: "Oscillator",
    description: "Damped mass-spring oscillator m x'' + c x' + k x = F, stepped by its exact solution",
    author: "VehicleRide developers",
    version: env!("CARGO_PKG_VERSION"),
    license: "MIT OR Apache-2.0",
    generation_tool: concat!(env!("CARGO_PKG_NAME"), " ", env!("CARGO_PKG_VERSION")),
    capabilities: Capabilities::LAYER,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 5.0, step_size: 0.01 },
    units: &[
        unit("N", 1, 1, -2),
        unit("N.s/m", 1, 0, -1),
        unit("N/m", 1, 0, -2),
        unit("kg", 1, 0, 0),
        unit("m", 0, 1, 0),
        unit("m/s", 0, 1, -1),
        unit("m/s2", 0, 1, -2),
    ],
    enum_types: &[],
    log_categories: &[],
};

impl Model for Oscillator {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn guid() -> &'static str {
        // Inline, not a String: nothing of it is left on the heap when the library is unloaded.
        static GUID: OnceLock<fmi_cs::description::BracedGuid> = OnceLock::new();
        GUID.get_or_init(fmi_cs::description::braced_guid::<Oscillator>).as_str()
    }

    fn variables() -> &'static [Variable<Self>] {
        VARIABLES
    }

    fn exit_initialization(&mut self, experiment: &Experiment, _log: &mut dyn Log) -> ModelResult {
        self.check()?;
        (self.x, self.v, self.t) = (self.x0, self.v0, experiment.start_time);
        Ok(())
    }

    fn do_step(&mut self, current_time: f64, step: f64, _log: &mut dyn Log) -> ModelResult {
        self.advance(step);
        self.t = current_time + step;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn after_deserialize(&mut self) -> ModelResult {
        // Bytes with the right framing and checksum can still hold values no setter would have accepted.
        for (name, v) in [("mass", self.mass), ("stiffness", self.stiffness)] {
            checked(name, v, 0.0, false)?;
        }
        checked("damping", self.damping, 0.0, true)?;
        self.check()
    }
}

/// The FMI 2.0 and FMI 3.0 C APIs of `Oscillator`, exported from the cdylib.
pub mod exports {
    fmi_cs::export_fmi2!(crate::Oscillator);
    fmi_cs::export_fmi3!(crate::Oscillator);
}
